from incline import figurefile

figurefile.regime_map(dict(zip(snakemake.params.campaigns, snakemake.input.fits)),
                      snakemake.output.png, snakemake.output.pdf)
