from incline.stages import sensitivity_point

sensitivity_point.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log, snakemake.threads)
