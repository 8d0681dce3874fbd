from incline.stages import scorecard

scorecard.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
