from incline.stages import fit

fit.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
