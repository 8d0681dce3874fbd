from incline.stages import simulate

simulate.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log, snakemake.threads)
