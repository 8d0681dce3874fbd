from incline import cubes

cubes.build_to_file(snakemake.input.batches, snakemake.output[0], snakemake.wildcards.campaign,
                    snakemake.params.campaign, snakemake.log[0])
