# SLURM through snakemake-executor-plugin-slurm:
#   snakemake --profile profiles/slurm [--configfile config/paper.yaml]
# Set your account/partition below (or with --default-resources on the command line).
# Each rule's threads, mem_mb and runtime are set in its rule (workflow/rules/), the one place for them.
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
  cpus_per_task: 1
# Hundreds of small batches are bundled: 10 simulation jobs (up to batches_per_job = 4 batches each, so up
# to 40 batches) run inside one SLURM job.
groups:
  - simulate=sims
group-components:
  - sims=10
