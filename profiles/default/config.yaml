# Local defaults, picked up automatically (workflow-specific profile).
cores: 2
printshellcmds: true
keep-going: false
rerun-incomplete: true
latency-wait: 5
