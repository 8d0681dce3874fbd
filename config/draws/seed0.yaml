# The default pipeline on another draw of the sand bed (its seed is 1): docs/calibration.md, "The scorecard across draws".
#   snakemake --cores 2 --configfile config/draws/seed0.yaml   (in a checkout of its own: results/ is shared)
beds:
  sand:
    seed: 0
