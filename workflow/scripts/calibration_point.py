from incline.stages import calibration_point

calibration_point.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log, snakemake.threads)
