from incline.stages import trace

trace.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
