converged: true
steps: 1
adopted_iteration: 0
adopted:
  beds.sand.contact.mu_roll: 0.040000744501712954
  beds.sand.holes_per_cm2: 1.828345788952289
  beds.sand.r_min_mm: 0.1951890077103067
  beds.sand.r_max_mm: 0.2548109922896933
  beds.sand.height_jitter_mm: 0.05
loss_adopted: 7.786364766902815
sigma:
  beds.sand.contact.mu_roll: 0.0006640247546556635
  beds.sand.holes_per_cm2: 5.921329867529497
  beds.sand.hole_radius_mm: 0.0
  beds.sand.r_min_mm: 0.03090996124281227
  beds.sand.r_max_mm: 0.030909961242812284
  beds.sand.height_jitter_mm: 0.2786739324920211
path:
- iteration: 0
  loss_simulated: 7.786364766902815
  accepted: true
  damping: 1.0
  loss_predicted_next: 1.0206240239827433
  step_from: 0
  at:
    beds.sand.contact.mu_roll: 0.040000744501712954
    beds.sand.holes_per_cm2: 1.828345788952289
    beds.sand.r_min_mm: 0.1951890077103067
    beds.sand.r_max_mm: 0.2548109922896933
    beds.sand.height_jitter_mm: 0.05
- iteration: 1
  loss_simulated: 52.82584659472142
  accepted: false
  damping: null
  loss_predicted_next: null
  step_from: null
  at:
    beds.sand.contact.mu_roll: 0.03979810439593972
    beds.sand.holes_per_cm2: 6.402215910726245
    beds.sand.hole_radius_mm: 0.8
    beds.sand.r_min_mm: 0.21148024793604034
    beds.sand.r_max_mm: 0.23851975206395964
    beds.sand.height_jitter_mm: 0.15000000000000002
rows:
  fig02.theta_T.D2:
    simulated: 5.322519400497967
    band: 0.6671856959467548
    paper: 4.6
    tolerance: 0.5
    role: calibration
  fig04.theta_AB.D10.3:
    simulated: 2.5983215555816184
    band: 0.09572642224116307
    paper: 2.5
    tolerance: 0.5
    role: calibration
  table1.K.D10.3:
    simulated: 0.42246545325621315
    band: 0.11428872172725825
    paper: 0.5
    tolerance: 0.15
    role: calibration
  fig04.moving.D10.3.theta2.75:
    simulated: 0.0
    band: 0.04962971127134661
    paper: 0.0
    tolerance: 0.05
    role: calibration
  fig04.theta_AB.D3:
    simulated: 5.042032355777952
    band: 0.3326940577397403
    paper: 4.4
    tolerance: 0.5
    role: calibration
  fig01.alpha.theta5:
    simulated: 0.5148390356669202
    band: 0.17969547013816348
    paper: 0.5
    tolerance: 0.15
    role: calibration
  table1.K.D2:
    simulated: 1.0809140586021013
    band: 0.20707845044598344
    paper: 4.9
    tolerance: 1.47
    role: validation
  table1.K.D3:
    simulated: 0.9169646907866389
    band: 0.19103715267472574
    paper: 2.6
    tolerance: 0.78
    role: validation
  table1.K.D4.7:
    simulated: 0.6855043463782028
    band: 0.13424746896196832
    paper: 1.2
    tolerance: 0.36
    role: validation
  table1.K.D6.3:
    simulated: 0.5920640371195646
    band: 0.14553511096985125
    paper: 0.8
    tolerance: 0.24
    role: validation
  table1.K.D7.1:
    simulated: 0.5478374870835112
    band: 0.15251979743521987
    paper: 0.7
    tolerance: 0.21
    role: validation
  fig05.theta_T.Xi0.3:
    simulated: 4.089090355310551
    band: 1.3099827470186323
    paper: 4.4
    tolerance: 0.5
    role: validation
  fig01.alpha.theta3.5:
    simulated: 4.880814983574772
    band: 1.716459904787959
    paper: 2.9
    tolerance: 0.87
    role: validation
  fig01.peak.theta3.5:
    simulated: 3.4341858671961454
    band: 0.6982860236929721
    paper: 1.0
    tolerance: 0.75
    role: validation
  energy.travel_before_trapping:
    simulated: 7.217966656470239
    band: 1.0500365615011504
    paper: 15.0
    tolerance: 7.5
    role: validation
protocol:
  output_dir: results/calibration/gauss_newton
  draws:
  - 0
  - 2
  - 3
  - 4
  iterations: 4
  min_gain: 1.0
  missing_penalty: 100
  targets:
    fig02.theta_T.D2:
      target: 4.6
      sigma: 0.3
      log: false
    fig04.theta_AB.D10.3:
      target: 2.5
      sigma: 0.25
      log: false
    table1.K.D10.3:
      target: 0.5
      sigma: 1.5
      log: true
    fig04.moving.D10.3.theta2.75:
      target: 0.0
      sigma: 0.05
      log: false
    fig04.theta_AB.D3:
      target: 4.4
      sigma: 0.5
      log: false
    fig01.alpha.theta5:
      target: 0.5
      sigma: 0.15
      log: false
  parameters:
    mu_roll:
    - -2
    - 2
    holes:
    - -3
    - 3
    radius_spread:
    - -1
    - 3
    height_jitter:
    - -2
    - 2
  band_rows:
  - table1.K.D2
  - table1.K.D3
  - table1.K.D4.7
  - table1.K.D6.3
  - table1.K.D7.1
  - fig05.theta_T.Xi0.3
  - fig01.alpha.theta3.5
  - fig01.peak.theta3.5
  - energy.travel_before_trapping
