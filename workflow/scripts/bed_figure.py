from incline import figurefile

figurefile.bed_figure(snakemake.input.bed, snakemake.output.png, snakemake.output.pdf)
