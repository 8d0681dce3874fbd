# Config validation and the helpers every rule file shares: paths, grid, seeds, code dependencies.
from pathlib import Path

import jsonschema
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from incline import config as grid
from incline.calibration import check as check_calibration
from incline.stages import deps

try:
    validate(config, "../schemas/config.schema.yaml")
except WorkflowError as error:
    cause = error.__context__  # the jsonschema ValidationError, which names the key
    if not hasattr(cause, "json_path"):
        raise
    raise WorkflowError(f"config error at {cause.json_path.replace('$.', '', 1)}: {cause.message}") from None
try:
    grid.check(config)
    # One validator for every candidate's config (the calibration's and the map's, ~50): snakemake's
    # validate reads the schema afresh on each call, ~0.3 s of YAML apiece, at every start of snakemake
    schema = yaml.safe_load(Path(workflow.basedir, "workflow/schemas/config.schema.yaml").read_text())
    check_calibration(config, validate=jsonschema.Draft202012Validator(schema).validate)
except grid.ConfigError as error:
    raise WorkflowError(f"config error: {error}") from None

SRC = "src"

# Scheduling. At equal priority Snakemake's greedy pick prefers jobs with big inputs, so a bed's
# simulations went before everything else that was ready (benchmarks/README.md, "Pipeline budgets"):
# the sand bed began 144 s in, and the cubes, fits and figures all waited for the last batch, then ran
# one chain after another while a core stood idle. The batches (simulate, the calibration's and the
# map's points; priority 0) fill the cores around everything else:
PRIORITY_FIRST = 2  # code stamps and beds: every batch waits for its bed, a bed for its stamp
PRIORITY_SOON = 1  # the kernels' compiles, traces, cubes, fits, figures, gathers: as soon as they can


wildcard_constraints:
    engine="dem3d|bds2d",
    bed="[A-Za-z][A-Za-z0-9_]*",
    bed_key=f"[0-9a-f]{{{grid.BED_KEY_LENGTH}}}",
    campaign="[A-Za-z][A-Za-z0-9_]*",
    D=r"[0-9]+(\.[0-9]+)?",
    theta=r"[0-9]+(\.[0-9]+)?",
    Xi=r"[0-9]+(\.[0-9]+)?",
    Vi=r"[0-9]+(\.[0-9]+)?",
    batch=r"[0-9]+",


def code(*modules):
    """The stamp of the src/ files that incline.<modules> import, transitively, found by reading them
    (rule code_stamp): editing one reruns exactly the jobs that use it. Name a module the code picks at
    run time (an engine, a plot)."""
    return f"results/code/{'+'.join(modules)}.sha256"


localrules:
    code_stamp,


rule code_stamp:
    input:
        lambda w: deps.code_files(*(f"incline.{m}" for m in w.modules.split("+")), src=SRC),
    output:
        "results/code/{modules}.sha256",
    log:
        "logs/code/{modules}.log",
    wildcard_constraints:
        modules=r"[A-Za-z0-9_.+]+",
    priority: PRIORITY_FIRST
    script:
        "../scripts/code_stamp.py"


def plain(value):
    """Config values as builtins, so params compare equal across runs and hash stably."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, bool) or isinstance(value, str) or value is None:
        return value
    if isinstance(value, int):
        return int(value)
    return float(value)


def bed_settings(w):
    """The config entry of the bed file asked for; an old key (another version of the entry) is an error."""
    if f"results/beds/{w.bed}-{w.bed_key}.nc" != grid.bed_file(config, w.bed):
        raise WorkflowError(
            f"results/beds/{w.bed}-{w.bed_key}.nc is not the file of the configured beds.{w.bed}"
            f" ({grid.bed_file(config, w.bed)})"
        )
    return plain(grid.bed_geometry(config, w.bed))


POINT_BATCHES = grid.point_batches(config)
LEDGER_POINTS = grid.ledger_points(config)


def batch_paths(name):
    """Every simulation file a campaign needs: batch{b}.nc holds batches b, b + 1, ... up to
    batches_per_job of them (batches_run), b a multiple of batches_per_job."""
    c = config["campaigns"][name]
    n = grid.batch_count(c["n_balls"], grid.batch_size(config, c["engine"]))
    per_job = grid.batches_per_job(config, c["engine"])
    return [
        f"results/sims/{c['engine']}/{c['bed']}/D{D}/theta{theta}/Xi{Xi}/batch{b}.nc"
        for D, theta, Xi in grid.campaign_points(config, name)
        for b in range(0, n, per_job)
    ]


def batches_run(w):
    """How many batches the simulation file batch{w.batch}.nc holds: up to batches_per_job, as many as
    the campaigns holding its point need."""
    per_job = grid.batches_per_job(config, w.engine)
    needed = POINT_BATCHES.get((w.engine, w.bed, w.D, w.theta, w.Xi), 0)
    first = int(w.batch)
    if first % per_job or first >= needed:
        raise WorkflowError(
            f"results/sims/{w.engine}/{w.bed}/D{w.D}/theta{w.theta}/Xi{w.Xi}/batch{w.batch}.nc is no simulation"
            f" file of the config: its point needs {needed} batches, {per_job} to a file"
        )
    return min(per_job, needed - first)


def trace_paths(name):
    t = config["traces"][name]
    return [
        f"results/traces/{t['engine']}/{t['bed']}/D{D}/theta{theta}/Vi{Vi}/trace.nc"
        for D, theta, Vi in grid.trace_points(config, name)
    ]


def final_targets():
    return (
        [grid.bed_file(config, bed) for bed in config["beds"]]
        + [f"results/cubes/{name}.nc" for name in config["campaigns"]]
        + [f"results/fits/{name}.nc" for name in config["campaigns"]]
        + [p for name in config["traces"] for p in trace_paths(name)]
        + figure_targets()
    )
