iteration: 0
centre: 0
damping: 1.0
map: results/calibration/gauss_newton/iter0/jacobian.nc
map_commit: d35579a3036d5a8d1567893be569732c9fd16b34
at:
  beds.sand.contact.mu_roll: 0.040000744501712954
  beds.sand.holes_per_cm2: 1.828345788952289
  beds.sand.r_min_mm: 0.1951890077103067
  beds.sand.r_max_mm: 0.2548109922896933
  beds.sand.height_jitter_mm: 0.05
loss_at_point: 7.786364766902815
loss_predicted: 1.0206240239827433
loss_predicted_full: 1.0206240239827433
converged: true
draw_spread:
  fig02.theta_T.D2: 0.4225224943104855
  fig04.theta_AB.D10.3: 0.005034267810891367
  table1.K.D10.3: 0.003913174146044452
  fig04.moving.D10.3.theta2.75: 0.0
  fig04.theta_AB.D3: 0.006281412685118113
  fig01.alpha.theta5: 0.07049279238595214
step_in_map_steps:
  mu_roll:
    delta: -0.0405272668391581
    full: -0.0405272668391581
    sigma: 0.1328024791393026
    bounds:
    - -2.0
    - 2.0
  holes:
    delta: 2.286935060886978
    full: 2.286935060886978
    sigma: 2.9606649337647486
    bounds:
    - -0.9141728944761445
    - 3.0
  radius_spread:
    delta: -0.8145620112866814
    full: -0.8145620112866814
    sigma: 1.545498062140614
    bounds:
    - -1.0
    - 3.0
  height_jitter:
    delta: 2.0
    full: 2.0
    sigma: 5.573478649840422
    bounds:
    - -1.0
    - 2.0
values:
  beds.sand.contact.mu_roll: 0.03979810439593972
  beds.sand.holes_per_cm2: 6.402215910726245
  beds.sand.hole_radius_mm: 0.8
  beds.sand.r_min_mm: 0.21148024793604034
  beds.sand.r_max_mm: 0.23851975206395964
  beds.sand.height_jitter_mm: 0.15000000000000002
sigma_values:
  beds.sand.contact.mu_roll: 0.0006640247546556635
  beds.sand.holes_per_cm2: 5.921329867529497
  beds.sand.hole_radius_mm: 0.0
  beds.sand.r_min_mm: 0.03090996124281227
  beds.sand.r_max_mm: 0.030909961242812284
  beds.sand.height_jitter_mm: 0.2786739324920211
config_fragment:
  beds:
    sand:
      contact:
        mu_roll: 0.03979810439593972
      holes_per_cm2: 6.402215910726245
      hole_radius_mm: 0.8
      r_min_mm: 0.21148024793604034
      r_max_mm: 0.23851975206395964
      height_jitter_mm: 0.15000000000000002
predicted:
  fig02.theta_T.D2:
    value: 4.579761883015446
    band: 0.6671856959467548
    at_point: 5.322519400497967
    paper: 4.6
    tolerance: 0.5
  fig04.theta_AB.D10.3:
    value: 2.6033267934698117
    band: 0.09572642224116307
    at_point: 2.5983215555816184
    paper: 2.5
    tolerance: 0.5
  table1.K.D10.3:
    value: 0.4601526224238321
    band: 0.11428872172725825
    at_point: 0.42246545325621315
    paper: 0.5
    tolerance: 0.15
  fig04.moving.D10.3.theta2.75:
    value: -0.004638633419579052
    band: 0.04962971127134661
    at_point: 0.0
    paper: 0.0
    tolerance: 0.05
  fig04.theta_AB.D3:
    value: 4.846483500557943
    band: 0.3326940577397403
    at_point: 5.042032355777952
    paper: 4.4
    tolerance: 0.5
  fig01.alpha.theta5:
    value: 0.4952334425084737
    band: 0.17969547013816348
    at_point: 0.5148390356669202
    paper: 0.5
    tolerance: 0.15
  table1.K.D2:
    value: 1.1974350075471758
    band: 0.20707845044598344
    at_point: 1.0809140586021013
    paper: 4.9
    tolerance: 1.47
  table1.K.D3:
    value: 0.9913086809035642
    band: 0.19103715267472574
    at_point: 0.9169646907866389
    paper: 2.6
    tolerance: 0.78
  table1.K.D4.7:
    value: 0.7588780691398005
    band: 0.13424746896196832
    at_point: 0.6855043463782028
    paper: 1.2
    tolerance: 0.36
  table1.K.D6.3:
    value: 0.6437682933455424
    band: 0.14553511096985125
    at_point: 0.5920640371195646
    paper: 0.8
    tolerance: 0.24
  table1.K.D7.1:
    value: 0.5937501463984663
    band: 0.15251979743521987
    at_point: 0.5478374870835112
    paper: 0.7
    tolerance: 0.21
  fig05.theta_T.Xi0.3:
    value: 4.59215012582086
    band: 1.3099827470186323
    at_point: 4.089090355310551
    paper: 4.4
    tolerance: 0.5
  fig01.alpha.theta3.5:
    value: 4.981644156797593
    band: 1.716459904787959
    at_point: 4.880814983574772
    paper: 2.9
    tolerance: 0.87
  fig01.peak.theta3.5:
    value: 3.9719525282832517
    band: 0.6982860236929721
    at_point: 3.4341858671961454
    paper: 1.0
    tolerance: 0.75
  energy.travel_before_trapping:
    value: 6.904124613849129
    band: 1.0500365615011504
    at_point: 7.217966656470239
    paper: 15.0
    tolerance: 7.5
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
