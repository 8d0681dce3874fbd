from incline.stages import regime_map

regime_map.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
