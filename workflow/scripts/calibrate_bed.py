from incline import bedfile

bedfile.build_to_file(snakemake.params.bed, snakemake.wildcards.calbed, snakemake.output[0], snakemake.log[0])
