from incline import fitfile

fitfile.table1_to_files(snakemake.input.fit, snakemake.input.paper, dict(snakemake.output))
