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
# Inside a group job the plugin runs its jobs one at a time (`--jobs 1`), each as an srun step with its own
# Snakemake start. The tiny run through this cluster took 224 s with its 15 cubes, fits and figures as one
# group job (98 s of it that job), 145 s with each a job of its own (AMD EPYC VM, idle, 2026-12-22). So only
# the simulations are grouped, as in profiles/slurm (a workflow profile's list replaces the profile's).
groups:
  - simulate=sims
