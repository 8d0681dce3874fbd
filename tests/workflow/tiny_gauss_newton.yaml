# A Gauss-Newton protocol for tiny.yaml + tiny_sensitivity.yaml: two rows every point measures (all the
# 2 mm balls trapped at 2 deg, their peak; the 5 mm ball's trapped fraction), one map parameter, two steps.
sensitivity:
  metrics:
    tiny.peak.D2: {kind: peak, D_mm: 2, theta_deg: 2, Xi_cm: 0.2, n_balls: 8}
    tiny.trapped.D5: {kind: trapped_fraction, expect: trapped, D_mm: 5, theta_deg: 1, Xi_cm: 0.5, n_balls: 6}
calibration:
  gauss_newton:
    output_dir: results/calibration/gauss_newton
    iterations: 2
    min_gain: 0.0
    targets:
      tiny.peak.D2: {target: 2.0, sigma: 0.5}
    parameters:
      e_n: [-1, 1]
    band_rows: [tiny.trapped.D5]
