# A sensitivity section for tiny.yaml: two parameters (one one-sided), a few balls per condition, seconds.
# It edits the dem3d-only bed (tiny's sand bed also serves bds2d).
sensitivity:
  bed: md
  seed: 5
  n_boot: 10
  n_resample: 20
  draws: [3]             # one other draw of the md bed (seed 2)
  parameters:
    e_n: {paths: [beds.md.contact.e_n], kind: relative, step: 0.2, default: engines.dem3d.e_n}
    height_jitter: {paths: [beds.md.height_jitter_mm], kind: absolute, step: 0.1, bounds: [0, null]}
  metrics:
    table1.K.D3: {kind: K, D_mm: 3, theta_deg: 1, Xi_cm: [0.5, 2], n_balls: 4, min_trapped_fraction: 0.5}
    fig02.theta_T.D2: {kind: theta_T, D_mm: 2, theta_deg: [2, 3, 4], Xi_cm: 0.2, n_balls: 6}
    fig01.alpha.theta3.5: {kind: alpha, D_mm: 2, theta_deg: 3.5, Xi_cm: 0.2, n_balls: 6}
    fig04.theta_AB.D3: {kind: theta_AB, D_mm: 3, theta_deg: [1, 2.5, 4], Xi_cm: 0.5, n_balls: 4}
    energy.travel_before_trapping: {kind: travel, D_mm: 5, theta_deg: 1, Xi_cm: [0.5, 2], n_balls: 4}
  not_covered:
    traces.*: "the md bed's traces"
