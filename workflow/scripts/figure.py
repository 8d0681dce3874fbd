from incline.stages import figure

figure.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
