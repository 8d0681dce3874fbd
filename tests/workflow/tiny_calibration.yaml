# A calibration section for tiny.yaml: two points, a few balls per condition, seconds of simulation.
# It edits the dem3d-only bed (tiny's sand bed also serves bds2d, which has no rolling resistance).
calibration:
  bed: md
  seed: 5
  n_boot: 20
  missing_penalty: 100
  roughness:
    smooth: {length_cm: 3, r_min_mm: 0.20, r_max_mm: 0.25, height_jitter_mm: 0.0}
  searches:
    rolling:
      roughness: [smooth]
      grid:
        beds.md.contact.mu_roll: [0.03, 0.05]
  metrics:
    theta_T: {target_deg: 4.6, sigma_deg: 0.3, D_mm: 2, theta_deg: [2, 3, 4], Xi_cm: 0.2, n_balls: 12}
    theta_AB: {target_deg: 2.5, sigma_deg: 0.25, D_mm: 5, theta_deg: [1, 2.5, 4], Xi_cm: 0.5, n_balls: 4}
    K: {target_m_s2: 0.5, sigma_factor: 1.5, D_mm: 5, theta_deg: 1, Xi_cm: [0.5, 2], n_balls: 4}
