from incline.stages import kernels

kernels.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
