from incline.stages import bed_figure

bed_figure.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
