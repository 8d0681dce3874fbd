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
