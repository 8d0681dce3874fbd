from incline.stages import calibration_result

calibration_result.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
