# Default config: every figure of the paper at reduced statistics (minutes on 2 cores).
# Paper units, with the unit in each key's name. config/paper.yaml holds the paper's statistics.
seed: 19980501
batch_size: 50

beds:
  sand:            # the experiments' surface: glued sand grains (paper: r 0.20-0.25 mm), compacity 0.8
    length_cm: 50
    width_cm: 2
    # Calibrated roughness (benchmarks/roughness_calibration.md): spheres of the paper's sizes all resting
    # on the base are far smoother than glued sand; a wider radius range about the same mean (0.225 mm)
    # and a height jitter stand in for irregular grains and glue depth, and match alpha(3.5, 5 deg).
    r_min_mm: 0.125
    r_max_mm: 0.325
    fraction: 0.80
    height_jitter_mm: 0.125
    seed: 1
  sand_spheres:    # the paper's grain sizes as they are: the 2D model's line (Fig. 3) and a smooth-bed reference
    length_cm: 50
    width_cm: 2
    r_min_mm: 0.20
    r_max_mm: 0.25
    fraction: 0.80
    height_jitter_mm: 0.0
    seed: 3
  md:              # the paper's MD surface: 1 mm grains
    length_cm: 50
    width_cm: 2
    r_min_mm: 0.5
    r_max_mm: 0.5
    fraction: 0.80
    height_jitter_mm: 0.2   # calibrated: traps every 5 mm ball at 1 deg, L linear in V_i^2
    seed: 2

engines:
  dem3d:
    e_n: 0.6
    mu: 0.13
    t_c_s: 5.0e-5
    dt_per_t_c: 0.02
    contact_law: linear
    clip_normal_force: false   # F_n may pull at the end of a contact, so the restitution is exactly e_n
    v_stop_cm_s: 0.1
    t_rest_s: 0.1
    t_max_s: 20
  bds2d:
    e_n: 0.6
    mu: 0.13
    batch_size: 500   # ~1 ms per ball: big batches keep the job count (and Snakemake's overhead) small

campaigns:
  histograms:        # Fig. 1
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [3.5, 5]
    Xi_cm: [0.2]
    n_balls: 200
  alpha_sweep:       # Fig. 2
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 6, 7, 8]
    Xi_cm: [0.2]
    n_balls: 100
  stochastic:        # Fig. 3
    engine: bds2d
    bed: sand_spheres
    D_mm: [2]
    theta_deg: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
    Xi_cm: [0.2]
    n_balls: 1000
  median_sweep:      # Fig. 4
    engine: dem3d
    bed: sand
    D_mm: [1.6, 3, 10.3]
    theta_deg: [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]
    Xi_cm: [0.2]
    n_balls: 100
  two_speeds:        # Fig. 5
    engine: dem3d
    bed: sand
    D_mm: [3]
    theta_deg: [2.7, 3.1, 3.4, 3.8, 4.1, 4.5, 4.9, 5.2, 5.6, 6]
    Xi_cm: [0.3, 20]
    n_balls: 100
  runup_distributions:   # Fig. 6
    engine: dem3d
    bed: sand
    D_mm: [10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 4.5, 10.5, 16.5]
    n_balls: 100
  runup_means:       # Fig. 7
    engine: dem3d
    bed: sand
    D_mm: [10.3, 4.7]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 50
  speed_means:       # Fig. 8 and Table I
    engine: dem3d
    bed: sand
    D_mm: [2, 3, 4.7, 6.3, 7.1, 10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 50
  md_energy:         # Fig. 9
    engine: dem3d
    bed: md
    D_mm: [5]
    theta_deg: [1]
    V_i_cm_s: [5, 10, 15, 20, 25, 30, 35, 40]
    n_balls: 50

traces:
  md_runs:           # Figs. 10-12
    engine: dem3d
    bed: md
    D_mm: 5
    theta_deg: 1
    V_i_cm_s: [20, 30, 40]
    t_max_s: 10
    sample_dt_s: 0.001

fit:
  L0_mm: auto
  n_boot: 200
  seed: 7

figures:   # options (e.g. bins) override the figure module's defaults
  fig01: {campaign: histograms}
  fig02: {campaign: alpha_sweep}
  fig03: {campaign: stochastic}
  fig04: {campaign: median_sweep}
  fig05: {campaign: two_speeds}
  fig06: {campaign: runup_distributions}
  fig07: {campaign: runup_means}
  fig08: {campaign: speed_means}
  fig09: {campaign: md_energy}
  fig10: {traces: md_runs}
  fig11: {traces: md_runs}
  fig12: {traces: md_runs}
  table1: {campaign: speed_means}
