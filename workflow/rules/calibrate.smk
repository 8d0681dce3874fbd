# Wave 2's calibration grid (docs/calibration.md): `snakemake calibrate_grid` scores every candidate of
# config["calibration"]["searches"] by the protocol fixed there. The calibration itself is now the iterated
# Gauss-Newton search of gauss_newton.smk (`snakemake calibrate`). Neither is part of `rule all`: their
# values are copied into the config by hand.
from incline.calibration import candidates as calibration_candidates
from incline.calibration import stage as calibration_stage

CALIBRATION = {c.name: c for c in calibration_candidates.candidates(config)} if "calibration" in config else {}


def calibration_candidate(w):
    if w.point not in CALIBRATION:
        raise WorkflowError(f"{w.point!r} is not a point of config calibration.searches")
    return CALIBRATION[w.point]


def calibration_bed_path(candidate):
    return f"results/calibration/beds/{calibration_candidates.bed_id(config, candidate)}.nc"


def calibration_bed_settings(w):
    for candidate in CALIBRATION.values():
        if calibration_candidates.bed_id(config, candidate) == w.calbed:
            return plain(calibration_candidates.bed_settings(config, candidate))
    raise WorkflowError(f"no calibration point runs on bed {w.calbed!r}")


def calibration_points(w):
    if not CALIBRATION:
        raise WorkflowError("`calibrate_grid` needs a `calibration` section in the config (see docs/calibration.md)")
    return [f"results/calibration/points/{name}.nc" for name in CALIBRATION]


rule calibration_bed:
    input:
        code=code("stages.bed"),
    output:
        bed="results/calibration/beds/{calbed}.nc",
    log:
        "logs/calibration/bed_{calbed}.log",
    benchmark:
        "benchmarks/out/calibration/bed_{calbed}.tsv"
    wildcard_constraints:
        calbed="[A-Za-z][A-Za-z0-9_]*",
    priority: PRIORITY_FIRST
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    params:
        name=lambda w: w.calbed,
        bed=calibration_bed_settings,
    script:
        "../scripts/bed.py"


rule calibration_point:
    input:
        bed=lambda w: calibration_bed_path(calibration_candidate(w)),
        code=code("stages.calibration_point", "dem3d"),
        kernels=ancient("results/code/dem3d-kernels.txt"),
    output:
        point="results/calibration/points/{point}.nc",
    log:
        "logs/calibration/{point}.log",
    benchmark:
        "benchmarks/out/calibration/{point}.tsv"
    wildcard_constraints:
        point=r"[A-Za-z][A-Za-z0-9_.\-]*",
    threads: 1
    resources:
        mem_mb=800,
        runtime=30,
    params:
        point=lambda w: plain(calibration_stage.point_params(config, calibration_candidate(w))),
    script:
        "../scripts/calibration_point.py"


rule calibration_gather:
    input:
        points=calibration_points,
        code=code("stages.calibration_gather"),
    output:
        points="results/calibration/points.nc",
        loss="results/calibration/loss.png",
        best="results/calibration/best.yaml",
    log:
        "logs/calibration/gather.log",
    priority: PRIORITY_SOON
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        calibration=plain(config.get("calibration", {})),
    script:
        "../scripts/calibration_gather.py"


rule calibrate_grid:
    input:
        rules.calibration_gather.output,
