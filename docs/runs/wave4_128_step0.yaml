iteration: 0
centre: 0
damping: 1.0
map: results/calibration/gauss_newton/iter0/jacobian.nc
map_commit: 2ab2b79a45a050ec077861278bb66c7c4ccec069
at:
  beds.sand.contact.mu_roll: 0.040000744501712954
  beds.sand.holes_per_cm2: 1.828345788952289
  beds.sand.r_min_mm: 0.1951890077103067
  beds.sand.r_max_mm: 0.2548109922896933
  beds.sand.height_jitter_mm: 0.05
loss_at_point: 3.6455347014597255
loss_predicted: 1.078641116777131
loss_predicted_full: 1.078641116777131
converged: true
draw_spread:
  fig02.theta_T.D2: 0.22765103465308492
  fig04.theta_AB.D10.3: 0.0046372585778027085
  table1.K.D10.3: 0.005524683688428725
  fig04.moving.D10.3.theta2.75: 0.0
  fig04.theta_AB.D3: 0.003247707371993673
  fig01.alpha.theta5: 0.07049279238595214
step_in_map_steps:
  mu_roll:
    delta: -0.03397294255887729
    full: -0.03397294255887729
    sigma: 0.11714520714580805
    bounds:
    - -2.0
    - 2.0
  holes:
    delta: 0.3116473510310147
    full: 0.3116473510310147
    sigma: 1.2865706690744467
    bounds:
    - -0.9141728944761445
    - 3.0
  radius_spread:
    delta: -0.4545563584754128
    full: -0.4545563584754128
    sigma: 0.5816413611574233
    bounds:
    - -1.0
    - 3.0
  height_jitter:
    delta: 2.0
    full: 2.0
    sigma: 4.20529279241292
    bounds:
    - -1.0
    - 2.0
values:
  beds.sand.contact.mu_roll: 0.03983087662730433
  beds.sand.holes_per_cm2: 2.4516404910143184
  beds.sand.hole_radius_mm: 0.8
  beds.sand.r_min_mm: 0.20428013487981495
  beds.sand.r_max_mm: 0.24571986512018504
  beds.sand.height_jitter_mm: 0.15000000000000002
sigma_values:
  beds.sand.contact.mu_roll: 0.000585736937579965
  beds.sand.holes_per_cm2: 2.5731413381488935
  beds.sand.hole_radius_mm: 0.0
  beds.sand.r_min_mm: 0.01163282722314847
  beds.sand.r_max_mm: 0.011632827223148456
  beds.sand.height_jitter_mm: 0.210264639620646
config_fragment:
  beds:
    sand:
      contact:
        mu_roll: 0.03983087662730433
      holes_per_cm2: 2.4516404910143184
      hole_radius_mm: 0.8
      r_min_mm: 0.20428013487981495
      r_max_mm: 0.24571986512018504
      height_jitter_mm: 0.15000000000000002
predicted:
  fig02.theta_T.D2:
    value: 4.631799592933014
    band: 0.43793925552245666
    at_point: 4.216506690601266
    paper: 4.6
    tolerance: 0.5
  fig04.theta_AB.D10.3:
    value: 2.6481236380088977
    band: 0.14034809784384353
    at_point: 2.5986113964030593
    paper: 2.5
    tolerance: 0.5
  table1.K.D10.3:
    value: 0.46949995942424533
    band: 0.10658005789147934
    at_point: 0.4200366121370374
    paper: 0.5
    tolerance: 0.15
  fig04.moving.D10.3.theta2.75:
    value: -0.004912692830027807
    band: 0.04971698760925766
    at_point: 0.0
    paper: 0.0
    tolerance: 0.05
  fig04.theta_AB.D3:
    value: 4.805175132248093
    band: 0.30138169555589794
    at_point: 5.044468658454962
    paper: 4.4
    tolerance: 0.5
  fig01.alpha.theta5:
    value: 0.47375542333837134
    band: 0.1769946281227893
    at_point: 0.5148390356669202
    paper: 0.5
    tolerance: 0.15
  table1.K.D2:
    value: 1.1199842268663625
    band: 0.04921997419631842
    at_point: 1.0809140586021013
    paper: 4.9
    tolerance: 1.47
  table1.K.D3:
    value: 0.9742850209912453
    band: 0.1238346546626225
    at_point: 0.9169646907866389
    paper: 2.6
    tolerance: 0.78
  table1.K.D4.7:
    value: 0.7120588038730128
    band: 0.034597692853422374
    at_point: 0.6855043463782028
    paper: 1.2
    tolerance: 0.36
  table1.K.D6.3:
    value: 0.6209855946963138
    band: 0.07022005195884957
    at_point: 0.5849072761797757
    paper: 0.8
    tolerance: 0.24
  table1.K.D7.1:
    value: 0.5935222783133303
    band: 0.10749929827617205
    at_point: 0.5510539064694119
    paper: 0.7
    tolerance: 0.21
  fig05.theta_T.Xi0.3:
    value: 4.53770398754086
    band: 0.9180703357513739
    at_point: 4.0886425368089085
    paper: 4.4
    tolerance: 0.5
  fig01.alpha.theta3.5:
    value: 5.070063430650381
    band: 1.7438407277308055
    at_point: 4.880814983574772
    paper: 2.9
    tolerance: 0.87
  fig01.peak.theta3.5:
    value: 3.5384541995404204
    band: 0.6613137471297692
    at_point: 3.4341858671961454
    paper: 1.0
    tolerance: 0.75
  energy.travel_before_trapping:
    value: 6.895774673591908
    band: 0.8766666858942027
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
  n_balls:
    fig02.theta_T.D2: 128
    fig04.theta_AB.D10.3: 128
    table1.K.D10.3: 128
    fig04.moving.D10.3.theta2.75: 128
    fig04.theta_AB.D3: 128
    table1.K.D6.3: 128
    table1.K.D7.1: 128
    fig05.theta_T.Xi0.3: 128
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
