from incline.stages import calibration_check

calibration_check.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
