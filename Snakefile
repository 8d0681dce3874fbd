# Henrique et al., PRE 57, 4743 (1998): every figure and table from one config.
# `snakemake --cores 2` builds all; `--configfile config/paper.yaml` runs the paper's statistics.
configfile: "config/config.yaml"


include: "workflow/rules/scheduler.smk"
include: "workflow/rules/common.smk"
include: "workflow/rules/beds.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/gauss_newton.smk"


rule all:
    default_target: True
    input:
        final_targets(),
