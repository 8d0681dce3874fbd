# Overlay on profiles/slurm for the one-node cluster that tools/slurm-up.sh starts (no accounting):
#   snakemake --profile profiles/slurm --workflow-profile profiles/slurm-local
# A workflow profile overrides the profile it is given with, key by key.
# Without slurmdbd, `sacct` cannot see jobs: the plugin reads their states from squeue, which keeps
# finished jobs for MinJobAge (an hour on that cluster; the plugin needs >= 3 × the first check delay).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 2
# One node with few CPUs: every job there is short, so poll often.
max-status-checks-per-second: 2
jobs: 8
# Also the most CPUs one group job asks for: a group's parallel layers beyond it run in series.
cores: 2
latency-wait: 10
# No account on that cluster; its one partition is called `local`.
default-resources:
  slurm_partition: "local"
  mem_mb: 1000
  runtime: 30
  cpus_per_task: 1
# On one node a Slurm job's fixed costs (sbatch, the job's own Snakemake start, the plugin's poll, whose
# interval grows by 10 s while nothing finishes) exceed a cube's, fit's or figure's seconds of work: the
# whole chain after the simulations runs as one group job. Group names replace the profile's, so `sims`
# is repeated here.
groups:
  - simulate=sims
  - cube=post
  - fit=post
  - figure_fig01=post
  - figure_fig02=post
  - figure_fig03=post
  - figure_fig04=post
  - figure_fig05=post
  - figure_fig06=post
  - figure_fig07=post
  - figure_fig08=post
  - figure_fig09=post
  - figure_fig10=post
  - figure_fig11=post
  - figure_fig12=post
  - energy_ledger=post
  - regime_map=post
  - scorecard=post
  - table1=post
