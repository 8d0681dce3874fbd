# The calibration (docs/calibration.md): `snakemake calibrate`, damped Gauss-Newton with backtracking on sensitivity
# maps of the protocol's parameters and rows (config calibration.gauss_newton). Iteration k simulates its point
# (iteration 0: the config's own; k > 0: step k-1's proposal, read through that checkpoint) and judges it (the
# calibration_check checkpoint): accepted, it becomes the centre and is mapped; rejected, the centre stays and the
# step's damping halves. Step k is taken from the centre's map. The search stops at convergence or after
# `iterations` steps; the last proposal is judged too and result.yaml names the last centre. Not part of
# `rule all`: a person adopts the result.
import yaml

from incline.calibration import gauss_newton

GAUSS_NEWTON = config.get("calibration", {}).get("gauss_newton", {})
GN_DIR = GAUSS_NEWTON.get("output_dir", "results/calibration/gauss_newton")


def gn_config(iteration):
    """The config iteration k's map runs on."""
    k = int(iteration)
    values = {}
    if k > 0:
        step = checkpoints.calibration_step.get(iteration=str(k - 1)).output.step
        values = yaml.safe_load(open(step).read())["values"]
    return gauss_newton.map_config(config, values, k)


def gn_candidate(w):
    points = sensitivity_map.points(gn_config(w.iteration))
    if w.point not in points:
        raise WorkflowError(f"{w.point!r} is not a point of the calibration's map (calibration.gauss_newton)")
    return points[w.point]


def gn_bed_settings(w):
    cfg = gn_config(w.iteration)
    for candidate in sensitivity_map.points(cfg).values():
        if calibration_candidates.bed_id(cfg, candidate) == w.sensbed:
            return plain(calibration_candidates.bed_settings(cfg, candidate))
    raise WorkflowError(f"no point of calibration iteration {w.iteration} runs on bed {w.sensbed!r}")


def gn_bed(w):
    cfg = gn_config(w.iteration)
    return f"{GN_DIR}/iter{w.iteration}/beds/{calibration_candidates.bed_id(cfg, gn_candidate(w))}.nc"


def gn_protocol():
    if not GAUSS_NEWTON:
        raise WorkflowError(
            "`calibrate` needs a `calibration.gauss_newton` section in the config (docs/calibration.md)"
        )
    return GAUSS_NEWTON


def gn_points(w):
    gn_protocol()
    return [f"{GN_DIR}/iter{w.iteration}/points/{name}.nc" for name in sensitivity_map.points(gn_config(w.iteration))]


def gn_centre_map(w):
    """The map step k is taken from: the centre's, as the verdict on iteration k's point names it (the
    start is always the first centre, so iteration 0's map is planned before anything runs)."""
    if int(w.iteration) == 0:
        return f"{GN_DIR}/iter0/jacobian.nc"
    verdict = checkpoints.calibration_check.get(iteration=w.iteration).output.check
    return f"{GN_DIR}/iter{yaml.safe_load(open(verdict).read())['centre']}/jacobian.nc"


def gn_draws_map(w):
    """The first map, whose draws of the bed give every step the targets' spread (none without draws)."""
    return {"draws": f"{GN_DIR}/iter0/jacobian.nc"} if GAUSS_NEWTON.get("draws") else {}


def gn_previous_check(w):
    k = int(w.iteration)
    return {} if k == 0 else {"previous": f"{GN_DIR}/iter{k - 1}/check.yaml"}


def gn_iterations(w):
    """Each iteration's step until one has converged or the protocol's count is reached, and the verdict
    on every iteration's point, the last proposal's included."""
    steps = []
    for k in range(int(gn_protocol()["iterations"])):
        steps.append(checkpoints.calibration_step.get(iteration=str(k)).output.step)
        if yaml.safe_load(open(steps[-1]).read())["converged"]:
            break
    return {"steps": steps, "checks": [f"{GN_DIR}/iter{k}/check.yaml" for k in range(len(steps) + 1)]}


use rule sensitivity_bed as calibration_map_bed with:
    output:
        bed=f"{GN_DIR}/iter{{iteration}}/beds/{{sensbed}}.nc",
    log:
        f"logs/calibration/iter{{iteration}}/bed_{{sensbed}}.log",
    benchmark:
        f"benchmarks/out/calibration/iter{{iteration}}/bed_{{sensbed}}.tsv"
    wildcard_constraints:
        iteration=r"\d+",
        sensbed="[A-Za-z][A-Za-z0-9_]*",
    params:
        name=lambda w: w.sensbed,
        bed=gn_bed_settings,


use rule sensitivity_point as calibration_map_point with:
    input:
        bed=gn_bed,
        code=code("stages.sensitivity_point", "dem3d"),
        kernels=ancient("results/code/dem3d-kernels.txt"),
    output:
        point=f"{GN_DIR}/iter{{iteration}}/points/{{point}}.nc",
    log:
        f"logs/calibration/iter{{iteration}}/{{point}}.log",
    benchmark:
        f"benchmarks/out/calibration/iter{{iteration}}/{{point}}.tsv"
    wildcard_constraints:
        iteration=r"\d+",
        point=r"[A-Za-z][A-Za-z0-9_]*",
    params:
        point=lambda w: plain(sensitivity_map.point_params(gn_config(w.iteration), gn_candidate(w))),


use rule sensitivity_gather as calibration_map_gather with:
    input:
        points=gn_points,
        paper=PAPER_VALUES,
        code=code("stages.sensitivity_gather"),
    output:
        jacobian=f"{GN_DIR}/iter{{iteration}}/jacobian.nc",
        heatmap=f"{GN_DIR}/iter{{iteration}}/heatmap.png",
        summary=f"{GN_DIR}/iter{{iteration}}/summary.md",
    log:
        f"logs/calibration/iter{{iteration}}/gather.log",
    wildcard_constraints:
        iteration=r"\d+",
    params:
        sensitivity=lambda w: plain(sensitivity_map.gather_settings(gn_config(w.iteration))),


checkpoint calibration_check:
    input:
        unpack(gn_previous_check),
        point=f"{GN_DIR}/iter{{iteration}}/points/{sensitivity_map.BASE}.nc",
        code=code("stages.calibration_check"),
    output:
        check=f"{GN_DIR}/iter{{iteration}}/check.yaml",
    log:
        "logs/calibration/iter{iteration}/check.log",
    wildcard_constraints:
        iteration=r"\d+",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        protocol=plain(GAUSS_NEWTON),
        iteration=lambda w: int(w.iteration),
    script:
        "../scripts/calibration_check.py"


checkpoint calibration_step:
    input:
        unpack(gn_draws_map),
        jacobian=gn_centre_map,
        check=f"{GN_DIR}/iter{{iteration}}/check.yaml",
        code=code("stages.calibration_step"),
    output:
        step=f"{GN_DIR}/iter{{iteration}}/step.yaml",
    log:
        "logs/calibration/iter{iteration}/step.log",
    wildcard_constraints:
        iteration=r"\d+",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        protocol=plain(GAUSS_NEWTON),
        parameters=plain(config.get("sensitivity", {}).get("parameters", {})),
        iteration=lambda w: int(w.iteration),
    script:
        "../scripts/calibration_step.py"


rule calibration_result:
    input:
        unpack(gn_iterations),
        code=code("stages.calibration_result"),
    output:
        result=f"{GN_DIR}/result.yaml",
    log:
        "logs/calibration/result.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        protocol=plain(GAUSS_NEWTON),
    script:
        "../scripts/calibration_result.py"


rule calibrate:
    input:
        rules.calibration_result.output,
