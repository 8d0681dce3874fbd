# The paper's statistics: 700 balls per point where the paper released 20 balls x 35 times,
# 100 balls for Fig. 5, 60 per speed for the MD of Fig. 9; denser angle grids near theta_T.
# Beds and engines as config/config.yaml (see its comments for the calibrated roughness).
# snakemake --cores N --configfile config/paper.yaml
seed: 19980501
batch_size: 50
beds:
  sand: {length_cm: 50, width_cm: 2, r_min_mm: 0.125, r_max_mm: 0.325, fraction: 0.8, height_jitter_mm: 0.125, seed: 1}
  sand_spheres: {length_cm: 50, width_cm: 2, r_min_mm: 0.2, r_max_mm: 0.25, fraction: 0.8, height_jitter_mm: 0.0, seed: 3}
  md: {length_cm: 50, width_cm: 2, r_min_mm: 0.5, r_max_mm: 0.5, fraction: 0.8, height_jitter_mm: 0.2, seed: 2}
engines:
  dem3d: {e_n: 0.6, mu: 0.13, t_c_s: 5.0e-05, dt_per_t_c: 0.02, contact_law: linear, clip_normal_force: false, v_stop_cm_s: 0.1,
    t_rest_s: 0.1, t_max_s: 20}
  bds2d: {e_n: 0.6, mu: 0.13, batch_size: 500}
campaigns:
  histograms:
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [3.5, 5]
    Xi_cm: [0.2]
    n_balls: 700
  alpha_sweep:
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [1.5, 2, 2.5, 3, 3.5, 4, 4.25, 4.5, 4.75, 5, 5.5, 6, 7, 8]
    Xi_cm: [0.2]
    n_balls: 700
  stochastic:
    engine: bds2d
    bed: sand_spheres
    D_mm: [2]
    theta_deg: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
    Xi_cm: [0.2]
    n_balls: 2000
  median_sweep:
    engine: dem3d
    bed: sand
    D_mm: [1.6, 3, 10.3]
    theta_deg: [1.5, 2, 2.25, 2.5, 2.75, 3, 3.5, 4, 4.25, 4.5, 5, 5.5]
    Xi_cm: [0.2]
    n_balls: 700
  two_speeds:
    engine: dem3d
    bed: sand
    D_mm: [3]
    theta_deg: [2.7, 3.1, 3.4, 3.8, 4.1, 4.5, 4.9, 5.2, 5.6, 6]
    Xi_cm: [0.3, 20]
    n_balls: 100
  runup_distributions:
    engine: dem3d
    bed: sand
    D_mm: [10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 4.5, 10.5, 16.5]
    n_balls: 700
  runup_means:
    engine: dem3d
    bed: sand
    D_mm: [10.3, 4.7]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 700
  speed_means:
    engine: dem3d
    bed: sand
    D_mm: [2, 3, 4.7, 6.3, 7.1, 10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 700
  md_energy:
    engine: dem3d
    bed: md
    D_mm: [5]
    theta_deg: [1]
    V_i_cm_s: [5, 10, 15, 20, 25, 30, 35, 40]
    n_balls: 60
traces:
  md_runs:
    engine: dem3d
    bed: md
    D_mm: 5
    theta_deg: 1
    V_i_cm_s: [20, 30, 40]
    t_max_s: 10
    sample_dt_s: 0.001
fit: {L0_mm: auto, n_boot: 1000, seed: 7}
figures:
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
