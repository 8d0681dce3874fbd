# A calibration section for tiny.yaml: two points, a few balls per condition, seconds of simulation.
calibration:
  bed: sand
  seed: 5
  n_boot: 20
  missing_penalty: 100
  roughness:
    smooth: {r_min_mm: 0.20, r_max_mm: 0.25, height_jitter_mm: 0.0}
  searches:
    restitution:
      roughness: [smooth]
      grid:
        engines.dem3d.e_n: [0.6, 0.3]
  metrics:
    theta_T: {target_deg: 4.6, sigma_deg: 0.3, D_mm: 2, theta_deg: [3.5, 5, 6], Xi_cm: 0.2, n_balls: 3}
    theta_AB: {target_deg: 2.5, sigma_deg: 0.25, D_mm: 5, theta_deg: [1, 3], Xi_cm: 0.5, n_balls: 2}
    K: {target_m_s2: 0.5, sigma_factor: 1.5, D_mm: 5, theta_deg: 1, Xi_cm: [0.5, 2], n_balls: 2}
