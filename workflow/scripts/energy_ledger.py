from incline.stages import energy_ledger

energy_ledger.run(snakemake.input, snakemake.output, snakemake.params, snakemake.log)
