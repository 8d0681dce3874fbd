# The screening of issue 19: the sensitivity stage's machinery at a second, larger strength of each
# candidate mechanism, one-sided toward more dissipation (the map's steps, config.yaml `sensitivity`, are
# the first strength). Run: snakemake --cores 2 sensitivity --configfile config/screening.yaml
# Outputs go to results/screening/ (the map's stay in results/sensitivity/). Same conditions, ball counts
# and seeds as the map (common random numbers), so both strengths compare with one default point. The
# radius spread is left at the map's step: its down arm narrows to monodisperse grains already.
sensitivity:
  output_dir: results/screening
  parameters:
    e_n: {paths: [beds.sand.contact.e_n], kind: log, step: 2, bounds: [null, 0.3]}             # 0.3 -> 0.15
    mu: {paths: [beds.sand.contact.mu], kind: log, step: 3, default: engines.dem3d.mu,         # 0.13 -> 0.39,
         bounds: [0.13, null]}                                                                 # steel on quartz
    mu_roll: {paths: [beds.sand.contact.mu_roll], kind: relative, step: 0.5, bounds: [0.04, null]}   # -> 0.06
    roll_stiffness: {paths: [beds.sand.contact.roll_stiffness], kind: log, step: 79, default: 1.0,   # epsd2's k_r
                     bounds: [1.0, null]}
    t_c_s: {paths: [beds.sand.contact.t_c_s], kind: log, step: 2, default: engines.dem3d.t_c_s,
            bounds: [null, 1.0e-4]}                                                              # stiffer only
    height_jitter: {paths: [beds.sand.height_jitter_mm], kind: absolute, step: 0.1, bounds: [0, null]}
    holes:
      paths: [beds.sand.holes_per_cm2]
      kind: absolute
      step: 5
      default: 0.0
      bounds: [0, null]
      set: {beds.sand.hole_radius_mm: 0.8}
