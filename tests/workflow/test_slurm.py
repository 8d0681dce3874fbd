"""The tiny workflow through a real Slurm, as a user runs it on a cluster: `--profile profiles/slurm`
(snakemake-executor-plugin-slurm, every job submitted with sbatch), with the overlay for the one-node
cluster that tools/slurm-up.sh starts on this machine (no accounting: squeue reports job states)."""
import shutil
import signal
import subprocess

import pytest
import xarray as xr

from conftest import SNAKEMAKE, planned, tiny_copy

pytestmark = [pytest.mark.slurm, pytest.mark.slow]
PROFILE = ("--profile", "profiles/slurm", "--workflow-profile", "profiles/slurm-local")


def idle_cpus():
    """CPUs of the idle local Slurm node; skips, saying why, where there is none."""
    missing = [tool for tool in ("sbatch", "sinfo", "squeue") if shutil.which(tool) is None]
    if missing:
        pytest.skip(f"no Slurm here ({', '.join(missing)} not found): `sudo tools/slurm-up.sh` starts one")
    result = subprocess.run(["sinfo", "-h", "-N", "-o", "%t %c"], capture_output=True, text=True, timeout=30)
    nodes = [line.split() for line in result.stdout.splitlines() if line.strip()]
    idle = [int(cpus) for state, cpus in nodes if state == "idle"]
    if result.returncode != 0 or not idle:
        pytest.skip(f"no idle Slurm node (sinfo: {(result.stdout + result.stderr).strip() or 'nothing'}):"
                    " `sudo tools/slurm-up.sh` starts one")
    return max(idle)


def products(root):
    return {p.relative_to(root) for p in (root / "results").rglob("*") if p.is_file() and not p.name.startswith(".")}


def test_tiny_workflow_through_slurm_matches_a_local_run(request, tmp_path):
    cores = min(2, idle_cpus())
    workdir = tiny_copy(tmp_path / "wf")
    log = tmp_path / "slurm_run.log"
    # The cluster's run is mostly waiting (sbatch, each job's own Snakemake start, the plugin's polls): the
    # local run it is compared with (tiny_finished) goes on meanwhile, instead of before it.
    with open(log, "w") as out, subprocess.Popen(SNAKEMAKE + [*PROFILE, "--cores", str(cores)], cwd=workdir,
                                                 stdout=out, stderr=subprocess.STDOUT) as run:
        try:
            local = request.getfixturevalue("tiny_finished")
            returncode = run.wait(timeout=1800)
        finally:
            if run.poll() is None:   # the local run failed, or the timeout: on SIGINT Snakemake cancels its jobs
                run.send_signal(signal.SIGINT)
    output = log.read_text()
    assert returncode == 0, f"snakemake through Slurm failed:\n{output[-4000:]}"
    assert "has been submitted with SLURM jobid" in output   # sbatch ran them, not the local executor
    assert products(workdir) == products(local)
    for cube in sorted((workdir / "results" / "cubes").glob("*.nc")):
        ours, theirs = (xr.load_dataset(root / "results" / "cubes" / cube.name) for root in (workdir, local))
        xr.testing.assert_identical(ours, theirs)
    assert planned(workdir) == set()
