from incline.stages import table1

table1.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
