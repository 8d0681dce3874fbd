"""Workflow fixtures: a private copy of the workflow in a temporary folder, and a planner.

The copy holds Snakefile, workflow/, config/, profiles/ and src/ (the rules' code stamps digest src/
files), so tests can edit any of them without touching the checkout. src/ keeps its __pycache__ folders
and the files their times, so the copy's jobs load the checkout's compiled numba kernels instead of
compiling their own (numba keys its cache to the source file's time and size).
"""
import fcntl
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
COPIED = ("Snakefile", "workflow", "config", "profiles", "src")
TINY = Path(__file__).with_name("tiny.yaml")
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def copy_workflow(dest):
    dest.mkdir(parents=True)
    for name in COPIED:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, dest / name, ignore=shutil.ignore_patterns("*.egg-info"))
        else:
            shutil.copy2(source, dest / name)
    return dest


def snakemake(workdir, *args, check=True, timeout=600):
    """Run snakemake in workdir; returns the CompletedProcess (stdout and stderr merged)."""
    result = subprocess.run(SNAKEMAKE + list(args), cwd=workdir, capture_output=True, text=True,
                            timeout=timeout)
    result.output = result.stdout + result.stderr
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.output[-4000:]}")
    return result


def planned(workdir, *targets):
    """The set of (rule, first output) that `snakemake -n` would run."""
    out = snakemake(workdir, "-n", "--cores", "2", *targets).output
    jobs, rule = set(), None
    for line in out.splitlines():
        match = re.match(r"^(?:local)?(?:rule|checkpoint) (\w+):", line.strip())
        if match:
            rule = match.group(1)
        elif rule and line.strip().startswith("output:"):
            jobs.add((rule, line.split(":", 1)[1].strip().split(",")[0].split(" (")[0]))  # drop "(update)"
            rule = None
    if not jobs and "Nothing to be done" not in out:
        raise AssertionError(f"could not parse the dry run:\n{out[-3000:]}")
    return jobs


def read_config(workdir):
    return yaml.safe_load((workdir / "config" / "config.yaml").read_text())


def write_config(workdir, config):
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


# The kernels a job calls (bed relaxation; dem3d's batch, ledger and trace; bds2d), as the bed and kernels
# jobs compile them: the tiny config's sand bed, then incline.engines.warm_up.
WARM_UP = """
import sys, yaml
from incline import beds, engines, config as grid
from incline.units import si
cfg = yaml.safe_load(open(sys.argv[1]))
beds.generate(**si(grid.bed_geometry(cfg, "sand")))
for engine in ("dem3d", "bds2d"):
    engines.warm_up(engine)
"""


def _shared_root(tmp_path_factory):
    """The parent of every pytest-xdist worker's temporary folder (the session's own without xdist)."""
    root = tmp_path_factory.getbasetemp()
    return root.parent if os.environ.get("PYTEST_XDIST_WORKER") else root


@pytest.fixture(scope="session", autouse=True)
def warm_kernel_cache(tmp_path_factory):
    """Compile the jobs' kernels once per session into the checkout's src/__pycache__, before any copy of
    the workflow is made: every copy then carries the cache and its jobs load the kernels, where on an
    empty cache (a fresh clone) each job process compiled its own, ~40 CPU-s apiece. A warm cache makes
    this a 2 s check."""
    root = _shared_root(tmp_path_factory)
    with open(root / "kernels_warm.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (root / "kernels_warm").exists():
            subprocess.run([sys.executable, "-c", WARM_UP, str(TINY)], cwd=ROOT, check=True, timeout=600,
                           env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
            (root / "kernels_warm").touch()


def pytest_collection_modifyitems(items):
    """The Slurm run first: it is the suite's longest test (~2.5 min, mostly waiting on the cluster's
    jobs), and started first its worker's share and the other worker's stealing fill the time beside it,
    instead of one worker idling at the end while it finishes. The order of the others is kept."""
    items.sort(key=lambda item: item.get_closest_marker("slurm") is None)


@pytest.fixture
def workflow_copy(tmp_path):
    return copy_workflow(tmp_path / "wf")


def tiny_copy(dest):
    """A private copy of the workflow with the tiny config as its config."""
    workdir = copy_workflow(dest)
    shutil.copy(TINY, workdir / "config" / "config.yaml")
    return workdir


@pytest.fixture(scope="session")
def tiny_finished(tmp_path_factory):
    """The tiny workflow, run to the end once with `--cores 2` (shared: treat it as read-only).

    Once per test session, not once per pytest-xdist worker: the workers share the parent of their
    temporary folders, and the first to take the lock runs it there."""
    root = _shared_root(tmp_path_factory)
    workdir = root / "tiny_finished" / "wf"
    with open(root / "tiny_finished.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (root / "tiny_finished" / "done").exists():
            shutil.rmtree(workdir.parent, ignore_errors=True)
            tiny_copy(workdir)
            snakemake(workdir, "--cores", "2")
            (root / "tiny_finished" / "done").touch()
    return workdir


@pytest.fixture
def tree(tiny_finished, tmp_path):
    """A private copy of the finished tiny tree (mtimes and .snakemake metadata kept)."""
    return Path(shutil.copytree(tiny_finished, tmp_path / "wf", symlinks=True))
