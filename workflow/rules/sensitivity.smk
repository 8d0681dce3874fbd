# The sensitivity map (docs/sensitivity.md): `snakemake sensitivity` steps each parameter of
# config["sensitivity"] up and down around the default point, with the calibration's machinery and
# common random numbers. Not part of `rule all`.
from incline.calibration import sensitivity as sensitivity_map

SENSITIVITY = sensitivity_map.points(config) if "sensitivity" in config else {}


def sensitivity_candidate(w):
    if w.point not in SENSITIVITY:
        raise WorkflowError(f"{w.point!r} is not a point of config sensitivity.parameters")
    return SENSITIVITY[w.point]


def sensitivity_bed_path(candidate):
    return f"results/sensitivity/beds/{calibration_candidates.bed_id(config, candidate)}.nc"


def sensitivity_bed_settings(w):
    for candidate in SENSITIVITY.values():
        if calibration_candidates.bed_id(config, candidate) == w.sensbed:
            return plain(calibration_candidates.bed_settings(config, candidate))
    raise WorkflowError(f"no sensitivity point runs on bed {w.sensbed!r}")


def sensitivity_points(w):
    if not SENSITIVITY:
        raise WorkflowError("`sensitivity` needs a `sensitivity` section in the config (see docs/sensitivity.md)")
    return [f"results/sensitivity/points/{name}.nc" for name in SENSITIVITY]


rule sensitivity_bed:
    input:
        code=code("stages.bed"),
    output:
        bed="results/sensitivity/beds/{sensbed}.nc",
    log:
        "logs/sensitivity/bed_{sensbed}.log",
    benchmark:
        "benchmarks/out/sensitivity/bed_{sensbed}.tsv"
    wildcard_constraints:
        sensbed="[A-Za-z][A-Za-z0-9_]*",
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    params:
        name=lambda w: w.sensbed,
        bed=sensitivity_bed_settings,
    script:
        "../scripts/bed.py"


rule sensitivity_point:
    input:
        bed=lambda w: sensitivity_bed_path(sensitivity_candidate(w)),
        code=code("stages.sensitivity_point", "dem3d"),
    output:
        point="results/sensitivity/points/{point}.nc",
    log:
        "logs/sensitivity/{point}.log",
    benchmark:
        "benchmarks/out/sensitivity/{point}.tsv"
    wildcard_constraints:
        point=r"[A-Za-z][A-Za-z0-9_]*",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        point=lambda w: plain(sensitivity_map.point_params(config, sensitivity_candidate(w))),
    script:
        "../scripts/sensitivity_point.py"


rule sensitivity_gather:
    input:
        points=sensitivity_points,
        paper=PAPER_VALUES,
        code=code("stages.sensitivity_gather"),
    output:
        jacobian="results/sensitivity/jacobian.nc",
        heatmap="results/sensitivity/heatmap.png",
        summary="results/sensitivity/summary.md",
    log:
        "logs/sensitivity/gather.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        sensitivity=plain(sensitivity_map.gather_settings(config)) if "sensitivity" in config else {},
    script:
        "../scripts/sensitivity_gather.py"


rule sensitivity:
    input:
        rules.sensitivity_gather.output,
