from incline.stages import cube

cube.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
