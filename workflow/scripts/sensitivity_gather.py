from incline.stages import sensitivity_gather

sensitivity_gather.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
