# The paper's statistics, as an overlay on config/config.yaml: Snakemake merges this file's mappings
# key by key over the default (a list here replaces the default's list), so the beds, engines, figures
# and everything not named here come from config/config.yaml, and a recalibrated default bed is the
# paper run's bed too. 700 balls per point where the paper released 20 balls x 35 times, 100 balls for
# Fig. 5 (as the default), 60 per speed for the MD of Fig. 9; denser angle grids near theta_T.
#   snakemake --cores N --configfile config/paper.yaml
# Batches of 100 balls, as many as the smallest point holds (Fig. 5): a job costs about a second before
# its first ball, and 50-ball batches would make 1568 simulation jobs of this run, 100-ball ones half
# as many. (Batches of another size draw other launch positions, so this run shares no batch with the
# default one.)
batch_size: 100
campaigns:
  histograms:        # Fig. 1
    n_balls: 700
  alpha_sweep:       # Fig. 2
    theta_deg: [1.5, 2, 2.5, 3, 3.5, 4, 4.25, 4.5, 4.75, 5, 5.5, 6, 7, 8]
    n_balls: 700
  stochastic:        # Fig. 3
    n_balls: 2000
  median_sweep:      # Fig. 4
    theta_deg: [1.5, 2, 2.25, 2.5, 2.75, 3, 3.5, 4, 4.25, 4.5, 5, 5.5]
    n_balls: 700
  runup_distributions:   # Fig. 6
    n_balls: 700
  runup_means:       # Fig. 7
    n_balls: 700
  speed_means:       # Fig. 8 and Table I
    n_balls: 700
  md_energy:         # Fig. 9
    n_balls: 60
fit:
  n_boot: 1000
