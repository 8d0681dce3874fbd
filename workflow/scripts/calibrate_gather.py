from incline.calibration import stage

stage.gather_to_files(snakemake.input.points, snakemake.params.calibration, snakemake.output.points,
                      snakemake.output.loss, snakemake.output.best, snakemake.log[0])
