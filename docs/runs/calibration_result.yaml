converged: true
steps: 3
adopted_iteration: 2
adopted:
  beds.sand.contact.mu_roll: 0.040000744501712954
  beds.sand.holes_per_cm2: 1.828345788952289
  beds.sand.hole_radius_mm: 0.8
  beds.sand.r_min_mm: 0.1951890077103067
  beds.sand.r_max_mm: 0.2548109922896933
  beds.sand.height_jitter_mm: 0.05
loss_adopted: 2.700922293213034
sigma:
  beds.sand.contact.mu_roll: 0.0005574960239864875
  beds.sand.holes_per_cm2: 2.7780104411324653
  beds.sand.hole_radius_mm: 0.0
  beds.sand.r_min_mm: 0.024707674251256043
  beds.sand.r_max_mm: 0.024707674251256057
  beds.sand.height_jitter_mm: 0.06497120291383529
path:
- iteration: 0
  loss_simulated: 3.4601664010974282
  accepted: true
  damping: 1.0
  loss_predicted_next: 0.6857442280780092
  step_from: 0
  at:
    beds.sand.contact.mu_roll: 0.04
    beds.sand.holes_per_cm2: 0.794
    beds.sand.r_min_mm: 0.1905
    beds.sand.r_max_mm: 0.2595
    beds.sand.height_jitter_mm: 0.0
- iteration: 1
  loss_simulated: 13.532353520606012
  accepted: false
  damping: 0.5
  loss_predicted_next: 1.4181787901046137
  step_from: 0
  at:
    beds.sand.contact.mu_roll: 0.0400014890034259
    beds.sand.holes_per_cm2: 2.862691577904578
    beds.sand.hole_radius_mm: 0.8
    beds.sand.r_min_mm: 0.1998780154206134
    beds.sand.r_max_mm: 0.2501219845793866
    beds.sand.height_jitter_mm: 0.1
- iteration: 2
  loss_simulated: 2.700922293213034
  accepted: true
  damping: 1.0
  loss_predicted_next: 0.5308388325533034
  step_from: 2
  at:
    beds.sand.contact.mu_roll: 0.040000744501712954
    beds.sand.holes_per_cm2: 1.828345788952289
    beds.sand.hole_radius_mm: 0.8
    beds.sand.r_min_mm: 0.1951890077103067
    beds.sand.r_max_mm: 0.2548109922896933
    beds.sand.height_jitter_mm: 0.05
- iteration: 3
  loss_simulated: 18.90946996867187
  accepted: false
  damping: null
  loss_predicted_next: null
  step_from: null
  at:
    beds.sand.contact.mu_roll: 0.03973030533134182
    beds.sand.holes_per_cm2: 0.7237627164664115
    beds.sand.hole_radius_mm: 0.8
    beds.sand.r_min_mm: 0.18991905805089063
    beds.sand.r_max_mm: 0.26008094194910936
    beds.sand.height_jitter_mm: 0.1105664182851294
rows:
  fig02.theta_T.D2:
    simulated: 4.895611243753428
    band: 0.29811126345897737
    paper: 4.6
    tolerance: 0.5
    role: calibration
  fig04.theta_AB.D10.3:
    simulated: 2.625
    band: 0.14164806507771124
    paper: 2.5
    tolerance: 0.5
    role: calibration
  table1.K.D10.3:
    simulated: 0.4124035607947432
    band: 0.049341668959914986
    paper: 0.5
    tolerance: 0.15
    role: calibration
  fig04.moving.D10.3.theta2.75:
    simulated: 0.0
    band: 0.049922309694552296
    paper: 0.0
    tolerance: 0.05
    role: calibration
  fig04.theta_AB.D3:
    simulated: 4.101347602296268
    band: 0.39296072029628726
    paper: 4.4
    tolerance: 0.5
    role: calibration
  fig01.alpha.theta5:
    simulated: 0.35789166655356913
    band: 0.14923954986648139
    paper: 0.5
    tolerance: 0.15
    role: calibration
  table1.K.D2:
    simulated: 1.0916205748089658
    band: 0.05403266186643785
    paper: 4.9
    tolerance: 1.47
    role: validation
  table1.K.D3:
    simulated: 0.939289042539749
    band: 0.07422040488317766
    paper: 2.6
    tolerance: 0.78
    role: validation
  table1.K.D4.7:
    simulated: 0.6796271031422326
    band: 0.07024909195265022
    paper: 1.2
    tolerance: 0.36
    role: validation
  table1.K.D6.3:
    simulated: 0.5845180493085788
    band: 0.05984542251739895
    paper: 0.8
    tolerance: 0.24
    role: validation
  table1.K.D7.1:
    simulated: 0.5217044525552186
    band: 0.03921271490234101
    paper: 0.7
    tolerance: 0.21
    role: validation
  fig05.theta_T.Xi0.3:
    simulated: 4.047513469267629
    band: 0.9404394565184118
    paper: 4.4
    tolerance: 0.5
    role: validation
  fig01.alpha.theta3.5:
    simulated: 3.731005174970494
    band: 5.060186788648646
    paper: 2.9
    tolerance: 0.87
    role: validation
  fig01.peak.theta3.5:
    simulated: 3.482183761113078
    band: 1.187362727473235
    paper: 1.0
    tolerance: 0.75
    role: validation
  energy.travel_before_trapping:
    simulated: 7.350553726958056
    band: 0.8350486397330308
    paper: 15.0
    tolerance: 7.5
    role: validation
protocol:
  output_dir: results/calibration/gauss_newton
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
