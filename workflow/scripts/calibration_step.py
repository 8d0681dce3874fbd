from incline.stages import calibration_step

calibration_step.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
