# One figure per paper figure, plus the regime map and each bed's diagnostics.
from incline.figures import FIGURES

FIGURE_DIR = Path(SRC, "figures")
FIGURE_SHARED = sorted(str(p) for p in FIGURE_DIR.iterdir()
                       if p.suffix in (".py", ".mplstyle") and p.stem not in (*FIGURES.values(), "baselines"))


def figure_code(module):
    return [str(FIGURE_DIR / f"{module}.py")] + FIGURE_SHARED + sources("figurefile")


def figure_files(stem):
    return [f"results/figures/{stem}.{ext}" for ext in ("png", "pdf")]


def figure_targets():
    paper = [p for fig in config["figures"] if fig != "table1" for p in figure_files(f"{fig}_{FIGURES[fig]}")]
    tables = ["results/tables/table1.csv"] if "table1" in config["figures"] else []
    beds = [p for bed in config["beds"] for p in figure_files(f"bed_{bed}")]
    return paper + tables + beds + figure_files("regime_map") + ["results/scorecard.md"]


def figure_inputs(fig):
    options = config["figures"][fig]
    if "traces" in options:
        return {"traces": trace_paths(options["traces"]), "code": figure_code(FIGURES[fig])}
    name = options["campaign"]
    return {"cube": f"results/cubes/{name}.nc", "fit": f"results/fits/{name}.nc", "code": figure_code(FIGURES[fig])}


# One rule per paper figure, so each output carries its own report caption (captions take no wildcards).
for fig in (f for f in config["figures"] if f != "table1"):
    stem = f"{fig}_{FIGURES[fig]}"

    rule:
        name:
            f"figure_{fig}"
        input:
            **figure_inputs(fig),
        output:
            png=report(f"results/figures/{stem}.png", caption=f"../report/{fig}.rst", category="Paper figures"),
            pdf=f"results/figures/{stem}.pdf",
        params:
            fig=fig,
            options={k: plain(v) for k, v in config["figures"][fig].items() if k not in ("campaign", "traces")},
        log:
            f"logs/figure/{stem}.log",
        benchmark:
            f"benchmarks/out/figure/{stem}.tsv"
        script:
            "../scripts/figure.py"


rule regime_map:
    input:
        fits=[f"results/fits/{name}.nc" for name in config["campaigns"]],
        code=figure_code(FIGURES["regime_map"]),
    output:
        png=report("results/figures/regime_map.png", caption="../report/regime_map.rst", category="Extra figures"),
        pdf="results/figures/regime_map.pdf",
    params:
        campaigns=list(config["campaigns"]),
    log:
        "logs/figure/regime_map.log",
    benchmark:
        "benchmarks/out/figure/regime_map.tsv"
    script:
        "../scripts/regime_map.py"


rule bed_figure:
    input:
        bed=lambda w: grid.bed_file(config, w.bed),
        code=figure_code(FIGURES["bed"]) + sources("bed_diagnostics"),
    output:
        png=report("results/figures/bed_{bed}.png", caption="../report/bed.rst", category="Extra figures"),
        pdf="results/figures/bed_{bed}.pdf",
    log:
        "logs/figure/bed_{bed}.log",
    benchmark:
        "benchmarks/out/figure/bed_{bed}.tsv"
    script:
        "../scripts/bed_figure.py"
