from incline import fitfile

fitfile.fit_to_file(snakemake.input.cube, snakemake.output[0], snakemake.params.fit, snakemake.log[0])
