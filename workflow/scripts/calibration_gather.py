from incline.stages import calibration_gather

calibration_gather.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
