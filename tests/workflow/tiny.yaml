# A tiny config for the workflow tests: every stage, both engines, both beds, seconds of simulation.
seed: 11
batch_size: 3

beds:   # test strips: barrier_balls below the experiment's 20 keeps them small
  sand: {length_cm: 3, width_cm: 1, barrier_balls: 4, r_min_mm: 0.20, r_max_mm: 0.25, fraction: 0.80, height_jitter_mm: 0.0, seed: 1}
  md: {length_cm: 4, width_cm: 1, barrier_balls: 1, r_min_mm: 0.5, r_max_mm: 0.5, fraction: 0.80, height_jitter_mm: 0.0, seed: 2}

engines:
  dem3d: {e_n: 0.6, mu: 0.13, t_c_s: 5.0e-5, dt_per_t_c: 0.02, contact_law: linear, clip_normal_force: true,
          v_stop_cm_s: 0.5, t_rest_s: 0.02, t_max_s: 1.0, ledger_every: 2}
  bds2d: {e_n: 0.6, mu: 0.13}

campaigns:
  sweep: {engine: dem3d, bed: sand, D_mm: [2], theta_deg: [3.5, 5], Xi_cm: [0.2], n_balls: 3}
  stoch: {engine: bds2d, bed: sand, D_mm: [2], theta_deg: [2, 6], Xi_cm: [0.2], n_balls: 3}
  md: {engine: dem3d, bed: md, D_mm: [5], theta_deg: [1], V_i_cm_s: [20], n_balls: 3}

traces:
  runs: {engine: dem3d, bed: md, D_mm: 5, theta_deg: 1, V_i_cm_s: [20], t_max_s: 0.3, sample_dt_s: 0.002}

fit: {L0_mm: auto, n_boot: 20, seed: 3}

figures:
  fig01: {campaign: sweep, bins: 10}
  fig03: {campaign: stoch}
  fig04: {campaign: sweep}
  fig05: {campaign: sweep}
  fig07: {campaign: sweep}
  fig09: {campaign: md}
  fig10: {traces: runs}
  table1: {campaign: sweep}
