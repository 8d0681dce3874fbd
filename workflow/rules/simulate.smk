# Simulation batches and single trajectories. A batch file is shared by every campaign holding its point.


def kernels_ready(w):
    """The engine's kernels, compiled by their own job before any simulation: an input whose date is
    ignored (ancient), so recompiling them reruns nothing that their code stamp does not."""
    return ancient(f"results/code/{w.engine}-kernels.txt")


rule kernels:
    input:
        code=lambda w: code("stages.kernels", w.engine),
    output:
        done="results/code/{engine}-kernels.txt",
    log:
        "logs/kernels/{engine}.log",
    benchmark:
        "benchmarks/out/kernels/{engine}.tsv"
    priority: PRIORITY_SOON
    threads: 1
    resources:
        mem_mb=800,
        runtime=15,
    params:
        engine=lambda w: w.engine,
    script:
        "../scripts/kernels.py"


rule simulate:
    input:
        bed=lambda w: grid.bed_file(config, w.bed),
        code=lambda w: code("stages.simulate", w.engine),
        kernels=kernels_ready,
    output:
        batch="results/sims/{engine}/{bed}/D{D}/theta{theta}/Xi{Xi}/batch{batch}.nc",
    log:
        "logs/simulate/{engine}/{bed}/D{D}_theta{theta}_Xi{Xi}_b{batch}.log",
    benchmark:
        "benchmarks/out/simulate/{engine}/{bed}/D{D}_theta{theta}_Xi{Xi}_b{batch}.tsv"
    threads: 1
    resources:
        mem_mb=800,
        runtime=lambda w: 120 * batches_run(w),
    params:
        engine=lambda w: w.engine,
        bed=lambda w: w.bed,
        point=lambda w: {
            "D_mm": w.D,
            "theta_deg": w.theta,
            "Xi_cm": w.Xi,
            "batch": int(w.batch),
            "batches": batches_run(w),
        },
        settings=lambda w: plain(
            grid.engine_settings(config, w.engine, w.bed)
            | {
                "ledger": (w.engine, w.bed, w.D, w.theta, w.Xi) in LEDGER_POINTS,
                "ledger_every": grid.ledger_every(config, w.engine),
            }
        ),
        batch_size=lambda w: grid.batch_size(config, w.engine),
        seed=config["seed"],
    script:
        "../scripts/simulate.py"


def trace_settings(w):
    """The trace set that holds this trajectory (its run length and sampling)."""
    for name, t in config["traces"].items():
        if (t["engine"], t["bed"]) == (w.engine, w.bed) and (w.D, w.theta, w.Vi) in grid.trace_points(config, name):
            return {"t_max_s": float(t["t_max_s"]), "sample_dt_s": float(t["sample_dt_s"])}
    raise WorkflowError(f"no trace set in the config holds {w}")


rule trace:
    input:
        bed=lambda w: grid.bed_file(config, w.bed),
        code=lambda w: code("stages.trace", w.engine),
        kernels=kernels_ready,
    output:
        trace="results/traces/{engine}/{bed}/D{D}/theta{theta}/Vi{Vi}/trace.nc",
    log:
        "logs/trace/{engine}/{bed}/D{D}_theta{theta}_Vi{Vi}.log",
    benchmark:
        "benchmarks/out/trace/{engine}/{bed}/D{D}_theta{theta}_Vi{Vi}.tsv"
    priority: PRIORITY_SOON
    threads: 1
    resources:
        mem_mb=800,
        runtime=60,
    params:
        engine=lambda w: w.engine,
        point=lambda w: {"D_mm": w.D, "theta_deg": w.theta, "V_i_cm_s": w.Vi},
        settings=lambda w: plain(grid.engine_settings(config, w.engine, w.bed)),
        run=trace_settings,
    script:
        "../scripts/trace.py"
