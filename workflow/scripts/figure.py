from incline import figurefile

figurefile.paper_figure(snakemake.params.fig, dict(snakemake.input), snakemake.params.options,
                        snakemake.output.png, snakemake.output.pdf)
