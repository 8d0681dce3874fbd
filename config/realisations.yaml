# Other draws of the same bed, through the sensitivity stage: the calibrated default point with only
# beds.sand.seed changed (the config's seed is 1), the map's conditions, balls and ball seeds (common
# random numbers), so each point differs from the map's base by the bed's realisation alone.
# Run only these points (the overlay keeps the map's parameters, which are not wanted here):
#   snakemake --cores 2 --configfile config/realisations.yaml \
#       results/realisations/points/seed_1__down.nc results/realisations/points/seed_1__up.nc \
#       results/realisations/points/seed_2__up.nc results/realisations/points/seed_3__up.nc
sensitivity:
  output_dir: results/realisations
  parameters:
    seed_1: {paths: [beds.sand.seed], kind: absolute, step: 1, bounds: [0, null]}   # seeds 0 and 2
    seed_2: {paths: [beds.sand.seed], kind: absolute, step: 2, bounds: [0, null]}   # seed 3
    seed_3: {paths: [beds.sand.seed], kind: absolute, step: 3, bounds: [0, null]}   # seed 4
