map: results/sensitivity/jacobian.nc (a worktree of 1b0630c)
map_commit: 1b0630cf8e24a1e980da4c96d701692151090af4
protocol:
  map: results/sensitivity/jacobian.nc
  targets:
    fig02.theta_T.D2:
      target: 4.6
      sigma: 0.3
    fig04.theta_AB.D10.3:
      target: 2.5
      sigma: 0.25
    table1.K.D10.3:
      target: 0.5
      sigma: 1.5
      log: true
    fig04.moving.D10.3.theta2.75:
      target: 0.0
      sigma: 0.05
    fig04.theta_AB.D3:
      target: 4.4
      sigma: 0.5
    fig01.alpha.theta5:
      target: 0.5
      sigma: 0.15
  parameters:
    mu_roll:
    - -2
    - 2
    holes:
    - 0
    - 3
    radius_spread:
    - -1
    - 3
    height_jitter:
    - 0
    - 2
loss_at_default: 15.525738484281808
loss_predicted: 0.5811522510008167
step_in_map_steps:
  mu_roll:
    delta: -0.004963005120183497
    sigma: 0.09936352026518475
  holes:
    delta: 0.3972369200687016
    sigma: 0.5270316089930572
  radius_spread:
    delta: 0.47484500210068575
    sigma: 0.3135623086184285
  height_jitter:
    delta: 0.0
    sigma: 2.028318943152741
values:
  beds.sand.contact.mu_roll: 0.039975184974399086
  beds.sand.holes_per_cm2: 0.7944738401374032
  beds.sand.hole_radius_mm: 0.8
  beds.sand.r_min_mm: 0.1905030999579863
  beds.sand.r_max_mm: 0.2594969000420137
  beds.sand.height_jitter_mm: 0.0
predicted:
  table1.K.D2:
    value: 1.0791248223590941
    band: 0.10870534299555301
    paper: 4.9
    tolerance: 1.47
  table1.K.D3:
    value: 0.9049732555126113
    band: 0.046250297517674586
    paper: 2.6
    tolerance: 0.78
  table1.K.D4.7:
    value: 0.7100611901608744
    band: 0.03878665830156261
    paper: 1.2
    tolerance: 0.36
  table1.K.D6.3:
    value: 0.5874394283891835
    band: 0.07028537822953755
    paper: 0.8
    tolerance: 0.24
  table1.K.D7.1:
    value: 0.5498557921085854
    band: 0.05700933266722335
    paper: 0.7
    tolerance: 0.21
  table1.K.D10.3:
    value: 0.41811188794712184
    band: 0.040635399476022176
    paper: 0.5
    tolerance: 0.15
  table1.V_l.D2:
    value: 5.870739797742787
    band: 1.0163554875485463
    paper: 1.2
    tolerance: 0.36
  table1.V_l.D3:
    value: 9.60714516021404
    band: 4.586526301322724
    paper: 2.8
    tolerance: 0.84
  table1.V_l.D4.7:
    value: 10.666515794064
    band: 0.7859505169448958
    paper: 7.3
    tolerance: 2.19
  energy.travel_before_trapping:
    value: 6.95293024016711
    band: 0.5780125101054944
    paper: 15.0
    tolerance: 7.5
  fig02.theta_T.D2:
    value: 4.692662325064945
    band: 0.25888396753658904
    paper: 4.6
    tolerance: 0.5
  fig01.alpha.theta3.5:
    value: 5.206665307281445
    band: 2.0083504486664734
    paper: 2.9
    tolerance: 0.87
  fig01.alpha.theta5:
    value: 0.4593024464529133
    band: 0.13940870758283017
    paper: 0.5
    tolerance: 0.15
  fig01.peak.theta3.5:
    value: 1.8877450424952578
    band: 1.6488266838441508
    paper: 1.0
    tolerance: 0.75
  fig04.theta_AB.D3:
    value: 4.469902185894806
    band: 0.4750946450819334
    paper: 4.4
    tolerance: 0.5
  fig05.theta_T.Xi0.3:
    value: null
    band: null
    paper: 4.4
    tolerance: 0.5
  fig04.theta_AB.D10.3:
    value: 2.6139348625534033
    band: 0.1640401969211428
    paper: 2.5
    tolerance: 0.5
  fig04.trapped.D10.3.theta2:
    value: 1.0
    band: 0.0
    paper: 1.0
    tolerance: 0.050000000000000044
  fig04.moving.D10.3.theta2.75:
    value: -0.0024815025600917486
    band: 0.04968176013259237
    paper: 0.0
    tolerance: 0.05
overlay:
  sensitivity:
    output_dir: results/calibration/proposal
  beds:
    sand:
      contact:
        mu_roll: 0.039975184974399086
      holes_per_cm2: 0.7944738401374032
      hole_radius_mm: 0.8
      r_min_mm: 0.1905030999579863
      r_max_mm: 0.2594969000420137
      height_jitter_mm: 0.0
