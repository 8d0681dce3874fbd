# SLURM through snakemake-executor-plugin-slurm:
#   snakemake --profile profiles/slurm [--configfile config/paper.yaml]
# Set your account/partition below (or with --default-resources on the command line).
executor: slurm
jobs: 200
latency-wait: 60
rerun-incomplete: true
retries: 1
# A file rewritten with the same bytes reruns nothing (see profiles/default).
max-checksum-file-size: 256MB
default-resources:
  slurm_account: "your_account"
  slurm_partition: "standard"
  mem_mb: 1000
  runtime: 30
  cpus_per_task: 1
set-resources:
  bed: {mem_mb: 1500, runtime: 15}
  simulate: {mem_mb: 800, runtime: 120}
  trace: {mem_mb: 800, runtime: 60}
  cube: {mem_mb: 4000, runtime: 20}
  fit: {mem_mb: 2000, runtime: 30}
set-threads:
  simulate: 1
# Hundreds of small batches are bundled: 40 batch jobs run inside one SLURM job.
groups:
  - simulate=sims
group-components:
  - sims=40
