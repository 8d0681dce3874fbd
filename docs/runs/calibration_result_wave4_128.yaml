converged: true
steps: 1
adopted_iteration: 0
adopted:
  beds.sand.contact.mu_roll: 0.040000744501712954
  beds.sand.holes_per_cm2: 1.828345788952289
  beds.sand.r_min_mm: 0.1951890077103067
  beds.sand.r_max_mm: 0.2548109922896933
  beds.sand.height_jitter_mm: 0.05
loss_adopted: 3.6455347014597255
sigma:
  beds.sand.contact.mu_roll: 0.000585736937579965
  beds.sand.holes_per_cm2: 2.5731413381488935
  beds.sand.hole_radius_mm: 0.0
  beds.sand.r_min_mm: 0.01163282722314847
  beds.sand.r_max_mm: 0.011632827223148456
  beds.sand.height_jitter_mm: 0.210264639620646
path:
- iteration: 0
  loss_simulated: 3.6455347014597255
  accepted: true
  damping: 1.0
  loss_predicted_next: 1.078641116777131
  step_from: 0
  at:
    beds.sand.contact.mu_roll: 0.040000744501712954
    beds.sand.holes_per_cm2: 1.828345788952289
    beds.sand.r_min_mm: 0.1951890077103067
    beds.sand.r_max_mm: 0.2548109922896933
    beds.sand.height_jitter_mm: 0.05
- iteration: 1
  loss_simulated: 26.316787380189247
  accepted: false
  damping: null
  loss_predicted_next: null
  step_from: null
  at:
    beds.sand.contact.mu_roll: 0.03983087662730433
    beds.sand.holes_per_cm2: 2.4516404910143184
    beds.sand.hole_radius_mm: 0.8
    beds.sand.r_min_mm: 0.20428013487981495
    beds.sand.r_max_mm: 0.24571986512018504
    beds.sand.height_jitter_mm: 0.15000000000000002
rows:
  fig02.theta_T.D2:
    simulated: 4.216506690601266
    band: 0.43793925552245666
    paper: 4.6
    tolerance: 0.5
    role: calibration
  fig04.theta_AB.D10.3:
    simulated: 2.5986113964030593
    band: 0.14034809784384353
    paper: 2.5
    tolerance: 0.5
    role: calibration
  table1.K.D10.3:
    simulated: 0.4200366121370374
    band: 0.10658005789147934
    paper: 0.5
    tolerance: 0.15
    role: calibration
  fig04.moving.D10.3.theta2.75:
    simulated: 0.0
    band: 0.04971698760925766
    paper: 0.0
    tolerance: 0.05
    role: calibration
  fig04.theta_AB.D3:
    simulated: 5.044468658454962
    band: 0.30138169555589794
    paper: 4.4
    tolerance: 0.5
    role: calibration
  fig01.alpha.theta5:
    simulated: 0.5148390356669202
    band: 0.1769946281227893
    paper: 0.5
    tolerance: 0.15
    role: calibration
  table1.K.D2:
    simulated: 1.0809140586021013
    band: 0.04921997419631842
    paper: 4.9
    tolerance: 1.47
    role: validation
  table1.K.D3:
    simulated: 0.9169646907866389
    band: 0.1238346546626225
    paper: 2.6
    tolerance: 0.78
    role: validation
  table1.K.D4.7:
    simulated: 0.6855043463782028
    band: 0.034597692853422374
    paper: 1.2
    tolerance: 0.36
    role: validation
  table1.K.D6.3:
    simulated: 0.5849072761797757
    band: 0.07022005195884957
    paper: 0.8
    tolerance: 0.24
    role: validation
  table1.K.D7.1:
    simulated: 0.5510539064694119
    band: 0.10749929827617205
    paper: 0.7
    tolerance: 0.21
    role: validation
  fig05.theta_T.Xi0.3:
    simulated: 4.0886425368089085
    band: 0.9180703357513739
    paper: 4.4
    tolerance: 0.5
    role: validation
  fig01.alpha.theta3.5:
    simulated: 4.880814983574772
    band: 1.7438407277308055
    paper: 2.9
    tolerance: 0.87
    role: validation
  fig01.peak.theta3.5:
    simulated: 3.4341858671961454
    band: 0.6613137471297692
    paper: 1.0
    tolerance: 0.75
    role: validation
  energy.travel_before_trapping:
    simulated: 7.217966656470239
    band: 0.8766666858942027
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
