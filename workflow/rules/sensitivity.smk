# The sensitivity map (docs/sensitivity.md): `snakemake sensitivity` steps each parameter of
# config["sensitivity"] up and down around the default point, with the calibration's machinery and
# common random numbers. Not part of `rule all`.
from incline.calibration import sensitivity as sensitivity_map

SENSITIVITY = sensitivity_map.points(config) if "sensitivity" in config else {}
# where the map goes: an overlay (config/screening.yaml) can send a second map elsewhere
SENSITIVITY_DIR = config.get("sensitivity", {}).get("output_dir", "results/sensitivity")
SENSITIVITY_NAME = Path(SENSITIVITY_DIR).name


def sensitivity_candidate(w):
    if w.point not in SENSITIVITY:
        raise WorkflowError(f"{w.point!r} is not a point of config sensitivity.parameters")
    return SENSITIVITY[w.point]


def sensitivity_bed_path(candidate):
    return f"{SENSITIVITY_DIR}/beds/{calibration_candidates.bed_id(config, candidate)}.nc"


def sensitivity_bed_settings(w):
    for candidate in SENSITIVITY.values():
        if calibration_candidates.bed_id(config, candidate) == w.sensbed:
            return plain(calibration_candidates.bed_settings(config, candidate))
    raise WorkflowError(f"no sensitivity point runs on bed {w.sensbed!r}")


def sensitivity_points(w):
    if not SENSITIVITY:
        raise WorkflowError("`sensitivity` needs a `sensitivity` section in the config (see docs/sensitivity.md)")
    return [f"{SENSITIVITY_DIR}/points/{name}.nc" for name in SENSITIVITY]


rule sensitivity_bed:
    input:
        code=code("stages.bed"),
    output:
        bed=f"{SENSITIVITY_DIR}/beds/{{sensbed}}.nc",
    log:
        f"logs/{SENSITIVITY_NAME}/bed_{{sensbed}}.log",
    benchmark:
        f"benchmarks/out/{SENSITIVITY_NAME}/bed_{{sensbed}}.tsv"
    wildcard_constraints:
        sensbed="[A-Za-z][A-Za-z0-9_]*",
    priority: PRIORITY_FIRST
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
        kernels=ancient("results/code/dem3d-kernels.txt"),
    output:
        point=f"{SENSITIVITY_DIR}/points/{{point}}.nc",
    log:
        f"logs/{SENSITIVITY_NAME}/{{point}}.log",
    benchmark:
        f"benchmarks/out/{SENSITIVITY_NAME}/{{point}}.tsv"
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
        jacobian=f"{SENSITIVITY_DIR}/jacobian.nc",
        heatmap=f"{SENSITIVITY_DIR}/heatmap.png",
        summary=f"{SENSITIVITY_DIR}/summary.md",
    log:
        f"logs/{SENSITIVITY_NAME}/gather.log",
    priority: PRIORITY_SOON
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
