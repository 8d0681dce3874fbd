from incline.stages import bed

bed.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
