# Fits per campaign, Table I and the scorecard against the paper's quoted values.
from incline.scorecard.setup import config_slice as scorecard_setup

PAPER_VALUES = "config/paper_values.yaml"


def figure_campaign(fig):
    return config["figures"][fig]["campaign"]


rule fit:
    input:
        cube="results/cubes/{campaign}.nc",
        code=code("stages.fit"),
    output:
        fit="results/fits/{campaign}.nc",
    log:
        "logs/fit/{campaign}.log",
    benchmark:
        "benchmarks/out/fit/{campaign}.tsv"
    priority: PRIORITY_SOON
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        fit=plain(config["fit"]),
    script:
        "../scripts/fit.py"


rule table1:
    input:
        fit=lambda w: f"results/fits/{figure_campaign('table1')}.nc",
        paper=PAPER_VALUES,
        code=code("stages.table1"),
    output:
        csv=report("results/tables/table1.csv", caption="../report/table1.rst", category="Tables"),
        md="results/tables/table1.md",
        tex="results/tables/table1.tex",
    log:
        "logs/table1.log",
    benchmark:
        "benchmarks/out/table1/table1.tsv"
    priority: PRIORITY_SOON
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/table1.py"


SCORED = [f"fig{n:02d}" for n in range(1, 10)]


def scored_fits():
    """The fit file behind each figure that the scorecard checks, by figure id."""
    return {
        fig: f"results/fits/{figure_campaign(fig)}.nc" for fig in SCORED if "campaign" in config["figures"].get(fig, {})
    }


def scored_traces():
    """The trace sets behind Figs. 10-12 (the MD runs the scorecard checks), not every trace set."""
    names = {config["figures"][fig]["traces"] for fig in ("fig10", "fig11", "fig12") if fig in config["figures"]}
    return [p for name in sorted(names) for p in trace_paths(name)]


rule scorecard:
    input:
        fits=sorted(set(scored_fits().values())),
        traces=scored_traces(),
        paper=PAPER_VALUES,
        map_reading="config/map_reading.yaml",
        code=code("stages.scorecard"),
    output:
        md=report("results/scorecard.md", caption="../report/scorecard.rst", category="Scorecard"),
        json="results/scorecard.json",
    log:
        "logs/scorecard.log",
    benchmark:
        "benchmarks/out/scorecard/scorecard.tsv"
    priority: PRIORITY_SOON
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        fits=scored_fits(),
        setup=plain(scorecard_setup(config)),
    script:
        "../scripts/scorecard.py"
