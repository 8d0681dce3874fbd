# Local defaults, picked up automatically (workflow-specific profile).
cores: 2
printshellcmds: true
keep-going: false
rerun-incomplete: true
latency-wait: 5
# Snakemake reruns a job whose input is newer than its output unless the input's checksum equals the
# one recorded when the job last ran; it checksums only files below this size (default 1 MB, less
# than a default bed). So a file rewritten with the same bytes (e.g. by `--force`) reruns nothing.
max-checksum-file-size: 256MB
# The default ILP scheduler solves an integer program over every ready job at each scheduling pass
# (its objective only matters for temp files, which this workflow has none of); with the paper run's
# ~800 ready batches that kept Snakemake's own process at a third of a core. The greedy one picks by
# priority and resources at a fraction of the cost. Results do not depend on job order (seeds).
scheduler: greedy
# Snakemake's job rate limit (default 100/1s) ends every scheduling pass that leaves jobs waiting with a
# timer for another pass 1 s later, and every finished job starts one more such chain: after N jobs,
# ~N passes a second, each re-evaluating the params and resources of every waiting job. That kept
# Snakemake's own process at 20-26% of a core in the paper run (snakemake 9.27). Over 60 s the same
# cap (100 jobs a second) lets a chain pass once a minute; a finished job still starts the next at once.
max-jobs-per-timespan: 6000/60s
