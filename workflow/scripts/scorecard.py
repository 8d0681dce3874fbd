from incline import fitfile

fitfile.scorecard_to_files(snakemake.params.fits, list(snakemake.input.traces), snakemake.input.paper,
                           snakemake.output.md, snakemake.output.json, snakemake.params.setup)
