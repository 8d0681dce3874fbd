# Default config: every figure of the paper at reduced statistics (minutes on 2 cores).
# Paper units, with the unit in each key's name. config/paper.yaml holds the paper's statistics.
seed: 19980501
batch_size: 50           # balls per batch, each batch one seed: another size draws other launch positions
batches_per_job: 4       # a job runs up to 4 consecutive batches of a point into one file: each keeps its own
                         # seed, so this sets only the job count (every default point is one job; a job
                         # costs ~1.5 s before its first ball). Raising n_balls reruns a point's last file.

beds:
  sand:            # the experiments' surface: glued sand grains (paper: r 0.20-0.25 mm), compacity 0.8
    length_cm: 50
    width_cm: 24     # the experiment's surface: wider than its barrier of 20 balls of 10.3 mm (docs/physics.md)
    barrier_balls: 20
    # Wave 4 (the 24 cm bed: `snakemake --cores 2 calibrate`, 2026-12-21 12:38-14:35 UTC, worktree of d35579a):
    # loss 7.79 here; step 0 converged by the stop rule (every parameter within its 1 sigma) and its proposal
    # was rejected (52.8), so these values stay, adopted again (docs/calibration.md, docs/runs/calibration_result_wave4.yaml).
    # Its second search (128 balls where the first map's CI spans zero; fresh clone of 2ab2b79, 2026-12-21
    # 17:55-19:33 UTC): loss 3.65 here, converged at step 0 again, proposal rejected (26.3): adopted again
    # (docs/runs/calibration_result_wave4_128.yaml).
    # Calibrated in two waves before it (docs/calibration.md). Wave 2 (`snakemake --cores 2 calibrate_grid`, 2026-12-16 08:21
    # UTC, commit de3d225, 26 points, best loss 0.50): the glue layer as EPSD rolling resistance (mu_roll 0.04, the
    # ball's lever) and a low restitution (e_n 0.3). Wave 3 (`snakemake --cores 2 calibrate`, damped Gauss-Newton on
    # sensitivity maps, six targets fixed in calibration.gauss_newton; run 2026-12-17 14:39-15:04 UTC at commit
    # a197130, from the first step's point (holes 0.794/cm2, r 0.1905-0.2595 mm): losses 3.46 -> 13.5 (rejected)
    # -> 2.70 -> 18.9 (rejected), converged (the last full step within 1 sigma); adopted iteration 2, its simulated
    # values verbatim: theta_T(2 mm) 4.90, theta_AB(10.3 mm) 2.63 deg, K(10.3 mm) 0.41 m/s2, theta_AB(3 mm) 4.10 deg,
    # alpha(5 deg) 0.36 /cm. 1 sigma: holes +-2.8/cm2, r +-0.025 mm, jitter +-0.065 mm, mu_roll +-0.0006):
    # the paper's radius spread within 0.005 mm, glue depth varying by 0.05 mm, and sparse holes (1.83 per cm2 of
    # radius 0.8 mm, ~3.6% of the grains: the paper's "occasional big defect").
    r_min_mm: 0.1951890077103067
    r_max_mm: 0.2548109922896933
    fraction: 0.80
    height_jitter_mm: 0.05
    seed: 1
    # holes: base grains whose centres lie in random disks (Poisson centres at this density) are removed
    holes_per_cm2: 1.828345788952289
    hole_radius_mm: 0.8
    contact:
      roll_lever: ball
      mu_roll: 0.040000744501712954
      e_n: 0.3
  sand_spheres:    # the paper's grain sizes as they are: the 2D model's line (Fig. 3) and a smooth-bed reference
    length_cm: 50
    width_cm: 2
    r_min_mm: 0.20
    r_max_mm: 0.25
    fraction: 0.80
    height_jitter_mm: 0.0
    seed: 3
  md:              # the paper's MD surface: 1 mm grains
    length_cm: 50
    width_cm: 12     # 20 balls of 5 mm side by side, as on the experiment's barrier (docs/physics.md)
    barrier_balls: 20
    r_min_mm: 0.5
    r_max_mm: 0.5
    fraction: 0.80
    height_jitter_mm: 0.2   # calibrated: traps every 5 mm ball at 1 deg, L linear in V_i^2
    seed: 2

engines:
  dem3d:
    e_n: 0.6
    mu: 0.13
    t_c_s: 1.0e-4        # the calibration's; t_c/2 shifts L by <1% (10.3 mm) to 6% (2 mm): benchmarks/README.md
    dt_per_t_c: 0.02
    contact_law: linear
    clip_normal_force: false   # F_n may pull at the end of a contact, so the restitution is exactly e_n
    v_stop_cm_s: 0.1
    t_rest_s: 0.1
    t_hold_s: 0.005      # with rolling resistance: held this long on unmobilised springs is trapped (docs/dissipation.md)
    t_max_s: 20
    ledger_every: 4      # balls 0, 4, 8, ... of every batch keep the energy ledger (+8% a batch; every ball: +30%,
                         # benchmarks/README.md), so every cube carries its channels for a quarter of its balls
  bds2d:
    e_n: 0.6
    mu: 0.13
    batch_size: 500   # ~1 ms per ball: big batches keep the job count (and Snakemake's overhead) small

campaigns:
  histograms:        # Fig. 1
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [3.5, 5]
    Xi_cm: [0.2]
    n_balls: 200
  alpha_sweep:       # Fig. 2
    engine: dem3d
    bed: sand
    D_mm: [2]
    theta_deg: [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 6, 7, 8]
    Xi_cm: [0.2]
    n_balls: 100
  stochastic:        # Fig. 3
    engine: bds2d
    bed: sand_spheres
    D_mm: [2]
    theta_deg: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
    Xi_cm: [0.2]
    n_balls: 1000
  median_sweep:      # Fig. 4 (2.75 deg: the 10.3 mm ball's "moving" calibration row); theta_AB is where L*
    engine: dem3d    # diverges, so the angles are close below both paper values (2.5 and 4.4 deg)
    bed: sand
    D_mm: [1.6, 3, 10.3]
    theta_deg: [1.5, 1.75, 2, 2.25, 2.5, 2.75, 3, 3.5, 4, 4.25, 4.5, 5]
    Xi_cm: [0.2]
    n_balls: 100
  two_speeds:        # Fig. 5
    engine: dem3d
    bed: sand
    D_mm: [3]
    theta_deg: [2.7, 3.1, 3.4, 3.8, 4.1, 4.5, 4.9, 5.2, 5.6, 6]
    Xi_cm: [0.3, 20]
    n_balls: 100
  runup_distributions:   # Fig. 6
    engine: dem3d
    bed: sand
    D_mm: [10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 4.5, 10.5, 16.5]
    n_balls: 100
  runup_means:       # Fig. 7
    engine: dem3d
    bed: sand
    D_mm: [10.3, 4.7]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 50
  speed_means:       # Fig. 8 and Table I
    engine: dem3d
    bed: sand
    D_mm: [2, 3, 4.7, 6.3, 7.1, 10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 1, 2, 4.5, 7.5, 10.5, 13.5, 16.5, 18.5]
    n_balls: 50
  energy_ledger:     # the energy ledger (beyond the paper) for every ball, not a quarter: where a ball's energy
    engine: dem3d    # goes, by channel, at 2 deg; its points are Fig. 8's, whose batches then carry it for both
    bed: sand
    D_mm: [2, 3, 4.7, 6.3, 7.1, 10.3]
    theta_deg: [2]
    Xi_cm: [0.5, 4.5, 16.5]
    n_balls: 50
    ledger: true
  md_energy:         # Fig. 9
    engine: dem3d
    bed: md
    D_mm: [5]
    theta_deg: [1]
    V_i_cm_s: [5, 10, 15, 20, 25, 30, 35, 40]
    n_balls: 50

traces:
  md_runs:           # Figs. 10-12
    engine: dem3d
    bed: md
    D_mm: 5
    theta_deg: 1
    V_i_cm_s: [20, 30, 40]
    t_max_s: 10
    sample_dt_s: 0.001
  # The single runs (figure single_runs): the sand bed at Fig. 6's X_i = 4.5 cm (V_i = 15 cm/s at 2 deg), the same
  # launch speed at 3.5 deg; one ball each, seconds of CPU.
  sand_D2_theta2: {engine: dem3d, bed: sand, D_mm: 2, theta_deg: 2, V_i_cm_s: [15], t_max_s: 10, sample_dt_s: 0.0005}
  sand_D10_theta2: {engine: dem3d, bed: sand, D_mm: 10.3, theta_deg: 2, V_i_cm_s: [15], t_max_s: 10, sample_dt_s: 0.0005}
  sand_D2_theta3p5: {engine: dem3d, bed: sand, D_mm: 2, theta_deg: 3.5, V_i_cm_s: [15], t_max_s: 10, sample_dt_s: 0.0005}

fit:
  L0_mm: auto
  n_boot: 200
  seed: 7

figures:   # options (e.g. bins) override the figure module's defaults
  fig01: {campaign: histograms}
  fig02: {campaign: alpha_sweep}
  fig03: {campaign: stochastic}
  fig04: {campaign: median_sweep}
  fig05: {campaign: two_speeds}
  fig06: {campaign: runup_distributions}
  fig07: {campaign: runup_means}
  fig08: {campaign: speed_means}
  fig09: {campaign: md_energy}
  fig10: {traces: md_runs}
  fig11: {traces: md_runs}
  fig12: {traces: md_runs}
  table1: {campaign: speed_means}
  energy_ledger: {campaign: energy_ledger}   # (beyond the paper) energy lost per cm by channel vs D; any dem3d
                                             # campaign (a quarter of its balls keep the ledger), here one whose every ball does
  # (beyond the paper) single runs on the sand bed, from above and from the side: where small balls are caught
  single_runs: {traces: sand_D2_theta2, extra_traces: [sand_D10_theta2, sand_D2_theta3p5], bed: sand}

# The calibration: `snakemake --cores 2 calibrate` (a separate target, not part of the default run) scores
# every candidate below by one protocol and writes results/calibration/ (points.nc, loss.png, best.yaml).
# Everything here is fixed before the search runs (docs/calibration.md); the chosen values are copied into
# beds/engines above by hand, with a comment naming the run.
calibration:
  bed: sand              # every condition runs on this bed, edited by each candidate
  seed: 19980502         # the balls' draws: the same for every candidate (common random numbers)
  n_boot: 100            # bootstrap replicates of alpha per condition (theta_T's CI; not in the loss)
  missing_penalty: 100   # the term of a metric that cannot be measured (a 10-sigma miss); such a point
                         # also ranks below every point that measures all three
  roughness:             # named overrides of the bed's geometry
    wave1: {r_min_mm: 0.125, r_max_mm: 0.325, height_jitter_mm: 0.125}   # the bed calibrated without rolling resistance
    paper: {r_min_mm: 0.20, r_max_mm: 0.25, height_jitter_mm: 0.0}      # the paper's grain radii
    paper_jitter: {r_min_mm: 0.20, r_max_mm: 0.25, height_jitter_mm: 0.05}   # the same, glue depth varying by 0.05 mm
  searches:              # each a factorial grid: roughness variant x every combination of the paths' values
    ball_lever:          # EPSD rolling resistance with the ball's radius as lever: holds iff tan(theta) < mu_roll
      roughness: [paper, paper_jitter]
      grid:
        beds.sand.contact.roll_lever: [ball]
        beds.sand.contact.mu_roll: [0.03, 0.035, 0.04, 0.045, 0.05]
        beds.sand.contact.e_n: [0.6, 0.3]
    wave1_bed:           # the wave-1 roughness with rolling resistance: 16-ball probes traps 2 mm balls up to 6 deg
      roughness: [wave1]
      grid:
        beds.sand.contact.roll_lever: [ball]
        beds.sand.contact.mu_roll: [0.03, 0.035, 0.04]
        beds.sand.contact.e_n: [0.6]
    reduced_lever:       # LIGGGHTS's lever R r/(R + r): mu_roll scaled by (R + r)/r = 23.9 (10.3 mm ball, r 0.225 mm),
      roughness: [paper] # so the big ball feels 0.03-0.04 as above; a 2 mm ball then feels 0.13-0.18
      grid:
        beds.sand.contact.roll_lever: [reduced]
        beds.sand.contact.mu_roll: [0.72, 0.84, 0.96]
        beds.sand.contact.e_n: [0.6]
  gauss_newton:          # the calibration (issue 19): `snakemake --cores 2 calibrate` -> results/calibration/gauss_newton/
    # Damped Gauss-Newton steps, each from a sensitivity map (sensitivity.parameters' steps, sensitivity.metrics'
    # conditions and seeds) of these parameters and rows at the centre: a proposal is simulated and accepted if it
    # lowers the centre's loss (it becomes the centre and is mapped), else the step is halved (backtracking).
    # Fixed 2026-12-17 before the first step (commit 97bb672): the six targets, their sigmas and four parameters.
    # Fixed before the iterations (2026-12-17 14:05, commit 666a09c): the convergence rule, the step bounds and the
    # band rows. The first iterated run (plain Gauss-Newton, every proposal taken) went 3.46 -> 13.5 -> 15.5 (the holes'
    # response is curved); the acceptance rule above was added after it (14:40), the targets and loss unchanged.
    # Both theta_AB targets are measured as the scorecard and Fig. 4 measure them (issue 24, fixed 2026-12-21 before
    # the wide bed's search): where L* = A/(theta_AB - theta) diverges, fitted at the median_sweep campaign's X_i and
    # angles (fit.divergence_angle); wave 3 read theta_AB(3 mm) as theta_T of alpha and theta_AB(10.3 mm) as the
    # trapped fraction's 0.5 crossing at X_i 4.5 cm. K(3 mm) is not a target: no parameter of the map moves it by
    # more than 0.22 tolerance per step (a model-form finding, docs/sensitivity.md).
    output_dir: results/calibration/gauss_newton
    draws: [0, 2, 3, 4]    # other draws of the bed in the first map (beds.sand.seed is 1): their spread enters sigma
    iterations: 4          # at most this many steps; the last proposal is then simulated and judged
    min_gain: 1.0          # converged: the step would lower the loss by < 1, or moves every parameter < its 1 sigma
    missing_penalty: 100   # a target the check point cannot measure (a 10-sigma miss)
    targets:               # scorecard row: target, sigma (log: scored on ln, sigma a factor)
      fig02.theta_T.D2: {target: 4.6, sigma: 0.3}
      fig04.theta_AB.D10.3: {target: 2.5, sigma: 0.25}
      table1.K.D10.3: {target: 0.5, sigma: 1.5, log: true}
      fig04.moving.D10.3.theta2.75: {target: 0.0, sigma: 0.05}
      fig04.theta_AB.D3: {target: 4.4, sigma: 0.5}
      fig01.alpha.theta5: {target: 0.5, sigma: 0.15}
    parameters:            # one step's bounds in map steps, narrowed by sensitivity.parameters' bounds
      mu_roll: [-2, 2]
      holes: [-3, 3]
      radius_spread: [-1, 3]
      height_jitter: [-2, 2]
    n_balls:               # balls per condition for these rows in every map of this search (the map's own: 64)
      # Fixed 2026-12-21 17:55 UTC before the second search on the 24 cm bed (issue 24): 128 for every row whose 95%
      # CI spans zero for some parameter in the first map (d35579a's ci_spans_zero); alpha and the Fig. 1 peak run
      # 128 already. The targets, sigmas, loss, parameters, step bounds and stop rule are unchanged.
      fig02.theta_T.D2: 128
      fig04.theta_AB.D10.3: 128
      table1.K.D10.3: 128
      fig04.moving.D10.3.theta2.75: 128
      fig04.theta_AB.D3: 128
      table1.K.D6.3: 128
      table1.K.D7.1: 128
      fig05.theta_T.Xi0.3: 128
    band_rows:             # validation rows measured by every map too: the adopted point's band and its check
      - table1.K.D2
      - table1.K.D3
      - table1.K.D4.7
      - table1.K.D6.3
      - table1.K.D7.1
      - fig05.theta_T.Xi0.3
      - fig01.alpha.theta3.5
      - fig01.peak.theta3.5
      - energy.travel_before_trapping
  metrics:               # the loss: sum of ((ours - target)/sigma)^2 over these three targets only
    theta_T:             # theta_T(2 mm): zero of alpha = b - a' sin(theta), alpha by censored MLE (as Fig. 2's fit)
      target_deg: 4.6
      sigma_deg: 0.3
      D_mm: 2
      theta_deg: [3, 3.5, 4, 4.5, 5, 5.5, 6, 7]
      Xi_cm: 0.2
      n_balls: 32
    theta_AB:            # theta_AB(10.3 mm): where L* = A/(theta_AB - theta) diverges, at Fig. 4's X_i
      target_deg: 2.5
      sigma_deg: 0.25
      D_mm: 10.3
      theta_deg: [1.5, 1.75, 2, 2.25, 2.5, 2.75, 3]
      Xi_cm: 0.2
      n_balls: 24
    K:                   # K(10.3 mm) = (V2^2 - V1^2) / 2 (L2 - L1), the paper's extraction; scored on ln K
      target_m_s2: 0.5
      sigma_factor: 1.5
      D_mm: 10.3
      theta_deg: 2
      Xi_cm: [4.5, 16.5]
      n_balls: 24
      min_trapped_fraction: 0.9

# The sensitivity map: `snakemake --cores 2 sensitivity` (a separate target, not part of the default run)
# steps each parameter below up and down around this config's point and measures every scorecard row the
# reduced conditions under `metrics` can measure, with common random numbers (the same balls at every
# point); results/sensitivity/ (jacobian.nc, heatmap.png, summary.md). docs/sensitivity.md reads it.
sensitivity:
  bed: sand
  seed: 19980503         # the balls' draws, keyed on the condition only: the same at every point
  n_boot: 50             # alpha replicates per condition (theta_T's CI in the point files)
  n_resample: 200        # paired bootstrap over balls, jointly across each parameter's arms and the default
  draws: [0, 2, 3, 4]    # the default point on other draws of the bed (beds.sand.seed is 1): each row's spread
  parameters:            # relative: x0 (1 +- step); absolute: x0 +- step; log: x0 * step^+-1
    e_n: {paths: [beds.sand.contact.e_n], kind: relative, step: 0.2}
    mu: {paths: [beds.sand.contact.mu], kind: relative, step: 0.2, default: engines.dem3d.mu}
    mu_roll: {paths: [beds.sand.contact.mu_roll], kind: relative, step: 0.125}
    roll_stiffness: {paths: [beds.sand.contact.roll_stiffness], kind: log, step: 3, default: 1.0}
    t_c_s: {paths: [beds.sand.contact.t_c_s], kind: log, step: 2, default: engines.dem3d.t_c_s}
    height_jitter: {paths: [beds.sand.height_jitter_mm], kind: absolute, step: 0.05, bounds: [0, null]}
    radius_spread:       # r_min down and r_max up about their mean 0.225 mm
      paths: [beds.sand.r_min_mm, beds.sand.r_max_mm]
      signs: [-1, 1]
      kind: absolute
      step: 0.02
    holes:               # default off: one-sided, 0 -> 2 holes per cm2 of radius 0.8 mm (research/small-balls.md)
      paths: [beds.sand.holes_per_cm2]
      kind: absolute
      step: 2
      default: 0.0
      bounds: [0, null]
      set: {beds.sand.hole_radius_mm: 0.8}
  metrics:               # scorecard row id -> its reduced measurement (shared conditions run once, largest count)
    table1.K.D2: {kind: K, D_mm: 2, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.K.D3: {kind: K, D_mm: 3, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.K.D4.7: {kind: K, D_mm: 4.7, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.K.D6.3: {kind: K, D_mm: 6.3, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.K.D7.1: {kind: K, D_mm: 7.1, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.K.D10.3: {kind: K, D_mm: 10.3, theta_deg: 2, Xi_cm: [4.5, 16.5], n_balls: 64}
    table1.V_l.D2: {kind: V_l, D_mm: 2, theta_deg: 2, Xi_cm: [0.5, 1, 2, 4.5, 10.5, 16.5], n_balls: 64}
    table1.V_l.D3: {kind: V_l, D_mm: 3, theta_deg: 2, Xi_cm: [0.5, 1, 2, 4.5, 10.5, 16.5], n_balls: 64}
    table1.V_l.D4.7: {kind: V_l, D_mm: 4.7, theta_deg: 2, Xi_cm: [0.5, 1, 2, 4.5, 10.5, 16.5], n_balls: 64}
    energy.travel_before_trapping: {kind: travel, D_mm: 6.3, theta_deg: 2, Xi_cm: [0.5, 4.5, 10.5, 16.5, 18.5],
                                    n_balls: 64}
    fig02.theta_T.D2: {kind: theta_T, D_mm: 2, theta_deg: [3, 3.5, 4, 4.5, 5, 5.5, 6, 7], Xi_cm: 0.2, n_balls: 64}
    fig01.alpha.theta3.5: {kind: alpha, D_mm: 2, theta_deg: 3.5, Xi_cm: 0.2, n_balls: 128}
    fig01.alpha.theta5: {kind: alpha, D_mm: 2, theta_deg: 5, Xi_cm: 0.2, n_balls: 128}
    fig01.peak.theta3.5: {kind: peak, D_mm: 2, theta_deg: 3.5, Xi_cm: 0.2, n_balls: 128}
    # Fig. 4's theta_AB as the scorecard measures it: where L* = A/(theta_AB - theta) diverges, at the
    # campaign's X_i and angles (10.3 mm: those up to 3 deg, above which no ball of that size stops)
    fig04.theta_AB.D3: {kind: theta_AB, D_mm: 3, theta_deg: [1.5, 1.75, 2, 2.25, 2.5, 2.75, 3, 3.5, 4, 4.25, 4.5, 5],
                        Xi_cm: 0.2, n_balls: 64}
    fig05.theta_T.Xi0.3: {kind: theta_T, D_mm: 3, theta_deg: [2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6], Xi_cm: 0.3,
                          n_balls: 64}
    fig04.theta_AB.D10.3: {kind: theta_AB, D_mm: 10.3, theta_deg: [1.5, 1.75, 2, 2.25, 2.5, 2.75, 3], Xi_cm: 0.2,
                           n_balls: 64}
    fig04.trapped.D10.3.theta2: {kind: trapped_fraction, expect: trapped, D_mm: 10.3, theta_deg: 2, Xi_cm: 4.5,
                                 n_balls: 64}
    fig04.moving.D10.3.theta2.75: {kind: trapped_fraction, expect: moving, D_mm: 10.3, theta_deg: 2.75, Xi_cm: 4.5,
                                   n_balls: 64}
  not_covered:           # scorecard rows the conditions above cannot measure, and why
    traces.*: "the md bed's traces (rolling onset, its independence of V_i, long jumps): the parameters step the sand bed"
    fig09.linear_at_high_energy: "the md bed (Fig. 9): the parameters step the sand bed"
    fig03.same_form: "the 2D stochastic model (bds2d), not dem3d"
    table1.V_min: "needs the full Fig. 8 run-up set at 10.3 mm (the free fit's V_min rests on the curved part)"
    energy.threshold.D6.theta2: "V_min of 6.3 mm from the full Fig. 8 set; not in the reduced one"
    energy.threshold.D6.theta2.85: "a 2.85 deg campaign the reduced set does not run"
    table1.V_l.D6.3: "V_l needs six run-ups per D; the reduced set spends them on the failing 2-4.7 mm rows"
    table1.V_l.D7.1: "as table1.V_l.D6.3"
    table1.V_l.D10.3: "as table1.V_l.D6.3"
    table1.example.until: "V_l(10.3 mm): as table1.V_l.D6.3"
    table1.example.deceleration: "the same K as table1.K.D10.3 (in cm/s2): read that row"
    table1.a: "the paper's a is inconsistent (n/a in the scorecard)"
    fig07.linear_from.D4.7: "the linear range's start needs Fig. 7's nine run-ups"
    fig07.linear_from.D10.3: "as fig07.linear_from.D4.7"
    fig06.narrow: "Fig. 6's four run-ups at 10.3 mm are not in the reduced set"
    fig06.shifting: "as fig06.narrow"
    fig05.theta_T.Xi20: "Fig. 5's fast launch (X_i 20 cm) is not in the reduced set; nor its V_i rows"
    fig05.theta_T_independent_of_Vi: "as fig05.theta_T.Xi20"
    fig04.L_star_exponent: "the divergence fit needs Fig. 4's angles below theta_T at 100 balls"
    fig02.linear_below: "the branch split needs Fig. 2's eleven angles from 1.5 deg"
    fig02.exponential_above: "as fig02.linear_below"
    fig01.exponential_tail: "the LR test against a Weibull needs Fig. 1's 200 balls"
    fig01.peak.theta5: "at 5 deg most 2 mm balls escape: too few trapped for a peak at 64 balls"
