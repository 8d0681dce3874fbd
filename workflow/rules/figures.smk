# One figure per paper figure, plus the regime map, the energy ledger and each bed's diagnostics.
from incline.figures import FIGURES

EXTRA_FIGURES = ("table1", "energy_ledger")  # config figures entries with rules of their own


def figure_files(stem):
    return [f"results/figures/{stem}.{ext}" for ext in ("png", "pdf")]


def figure_targets():
    paper = [p for fig in config["figures"] if fig not in EXTRA_FIGURES for p in figure_files(f"{fig}_{FIGURES[fig]}")]
    tables = ["results/tables/table1.csv"] if "table1" in config["figures"] else []
    ledger = figure_files("energy_ledger") if "energy_ledger" in config["figures"] else []
    beds = [p for bed in config["beds"] for p in figure_files(f"bed_{bed}")]
    return paper + tables + ledger + beds + figure_files("regime_map") + ["results/scorecard.md"]


def figure_inputs(fig):
    options = config["figures"][fig]
    stamp = code("stages.figure", f"figures.{FIGURES[fig]}")
    if "traces" in options:
        names = [options["traces"]] + list(options.get("extra_traces", []))
        bed = {"bed": grid.bed_file(config, options["bed"])} if "bed" in options else {}
        return {"traces": [p for name in names for p in trace_paths(name)], **bed, "paper": PAPER_VALUES, "code": stamp}
    name = options["campaign"]
    return {"cube": f"results/cubes/{name}.nc", "fit": f"results/fits/{name}.nc", "paper": PAPER_VALUES, "code": stamp}


# One rule per paper figure, so each output carries its own report caption (captions take no wildcards).
for fig in (f for f in config["figures"] if f not in EXTRA_FIGURES):
    stem = f"{fig}_{FIGURES[fig]}"

    rule:
        name:
            f"figure_{fig}"
        input:
            **figure_inputs(fig),
        output:
            png=report(
                f"results/figures/{stem}.png",
                caption=f"../report/{fig}.rst",
                category="Paper figures" if fig.startswith("fig") else "Extra figures",
            ),
            pdf=f"results/figures/{stem}.pdf",
        log:
            f"logs/figure/{stem}.log",
        benchmark:
            f"benchmarks/out/figure/{stem}.tsv"
        priority: PRIORITY_SOON
        resources:
            mem_mb=1000,
            runtime=10,
        params:
            fig=fig,
            options={
                k: plain(v)
                for k, v in config["figures"][fig].items()
                if k not in ("campaign", "traces", "extra_traces", "bed")
            },
        script:
            "../scripts/figure.py"


rule regime_map:
    input:
        fits=[f"results/fits/{name}.nc" for name in config["campaigns"]],
        paper=PAPER_VALUES,
        code=code("stages.regime_map"),
    output:
        png=report("results/figures/regime_map.png", caption="../report/regime_map.rst", category="Extra figures"),
        pdf="results/figures/regime_map.pdf",
    log:
        "logs/figure/regime_map.log",
    benchmark:
        "benchmarks/out/figure/regime_map.tsv"
    priority: PRIORITY_SOON
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        campaigns=list(config["campaigns"]),
    script:
        "../scripts/regime_map.py"


rule energy_ledger:
    input:
        cube=lambda w: f"results/cubes/{figure_campaign('energy_ledger')}.nc",
        paper=PAPER_VALUES,
        code=code("stages.energy_ledger"),
    output:
        png=report("results/figures/energy_ledger.png", caption="../report/energy_ledger.rst", category="Extra figures"),
        pdf="results/figures/energy_ledger.pdf",
    log:
        "logs/figure/energy_ledger.log",
    benchmark:
        "benchmarks/out/figure/energy_ledger.tsv"
    priority: PRIORITY_SOON
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        options={k: plain(v) for k, v in config["figures"].get("energy_ledger", {}).items() if k != "campaign"},
    script:
        "../scripts/energy_ledger.py"


rule bed_figure:
    input:
        bed=lambda w: grid.bed_file(config, w.bed),
        paper=PAPER_VALUES,
        code=code("stages.bed_figure"),
    output:
        png=report("results/figures/bed_{bed}.png", caption="../report/bed.rst", category="Extra figures"),
        pdf="results/figures/bed_{bed}.pdf",
    log:
        "logs/figure/bed_{bed}.log",
    benchmark:
        "benchmarks/out/figure/bed_{bed}.tsv"
    priority: PRIORITY_SOON
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/bed_figure.py"
