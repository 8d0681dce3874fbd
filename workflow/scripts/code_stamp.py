from pathlib import Path

from incline.stages import deps

deps.write_stamp(snakemake.input, snakemake.output[0])
Path(snakemake.log[0]).write_text(f"{len(snakemake.input)} source files digested into {snakemake.output[0]}\n")
