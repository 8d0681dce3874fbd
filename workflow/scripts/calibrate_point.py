from incline.calibration import stage

stage.run_point_to_file(snakemake.params.point, snakemake.input.bed, snakemake.output[0], snakemake.log[0])
