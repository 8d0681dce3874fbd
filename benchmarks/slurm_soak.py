"""Soak of the executor: 100 tiny simulation jobs, two of them killed at random mid-run, then a rerun.

    python benchmarks/slurm_soak.py [--executor auto|slurm|local] [--points 10] [--batches 10] [--seed 1]
                                    [--folder DIR]   (keep the runs there; a finished reference is reused)

Through the local Slurm of tools/slurm-up.sh (`--profile profiles/slurm --workflow-profile
profiles/slurm-local`, one Slurm job per batch), or Snakemake's default executor where Slurm is absent.
A reference copy of the workflow runs the same config with `--cores 2` first. The soak run keeps going
past failures (no retries), and two simulation jobs are killed with SIGKILL while they run: by
`scancel --signal=KILL --full` under Slurm, by killing the job's process tree locally. The rerun must
then complete, and every batch file and the cube must equal the reference's.
Prints one table: job counts, wall times, what was killed, what the rerun ran, and the comparison.
"""
import argparse
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import xarray as xr
import yaml

ROOT = Path(__file__).resolve().parents[1]
COPIED = ("Snakefile", "workflow", "config", "profiles", "src")
TARGET = "results/cubes/soak.nc"
SLURM = ("--profile", "profiles/slurm", "--workflow-profile", "profiles/slurm-local",
         "--group-components", "sims=1", "--jobs", "4")


def soak_config(points, batches):
    """One dem3d campaign of `points` angles × `batches` batches of 3 balls: points × batches jobs."""
    config = yaml.safe_load((ROOT / "tests" / "workflow" / "tiny.yaml").read_text())
    config["batch_size"] = 3
    config["campaigns"] = {"soak": {"engine": "dem3d", "bed": "sand", "D_mm": [2],
                                    "theta_deg": [round(3.0 + 0.25 * k, 2) for k in range(points)],
                                    "Xi_cm": [0.2], "n_balls": 3 * batches}}
    config["traces"], config["figures"] = {}, {}
    return config


def workflow_copy(dest, config):
    """The workflow in dest, with numba's caches (kept valid: copytree keeps the sources' mtimes)."""
    dest.mkdir(parents=True)
    for name in COPIED:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, dest / name, ignore=shutil.ignore_patterns("*.egg-info"))
        else:
            shutil.copy2(source, dest / name)
    (dest / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return dest


def snakemake(workdir, *args):
    return [sys.executable, "-m", "snakemake", *args]


def run(workdir, *args, check=True):
    start = time.monotonic()
    result = subprocess.run(snakemake(workdir, *args), cwd=workdir, capture_output=True, text=True)
    if check and result.returncode != 0:
        raise SystemExit(f"snakemake {' '.join(args)} failed in {workdir}:\n{(result.stdout + result.stderr)[-3000:]}")
    return result, time.monotonic() - start


def planned_simulations(workdir, *args):
    out = subprocess.run(snakemake(workdir, "-n", *args), cwd=workdir, capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if line.strip() in ("rule simulate:", "localrule simulate:"))


def slurm_available():
    if not all(shutil.which(tool) for tool in ("sbatch", "sinfo", "squeue", "scancel")):
        return False
    state = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], capture_output=True, text=True).stdout.split()
    return "idle" in state or "mix" in state or "alloc" in state


def running_slurm_simulations():
    out = subprocess.run(["squeue", "-h", "-t", "RUNNING", "-o", "%i|%k"], capture_output=True, text=True).stdout
    return [line.split("|")[0] for line in out.splitlines() if "simulate" in line]


def kill_slurm_job(job_id):
    subprocess.run(["scancel", "--signal=KILL", "--full", job_id], check=True)
    return f"Slurm job {job_id}"


def running_local_simulations(snakemake_process):
    try:
        children = snakemake_process.children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    jobs = []
    for child in children:
        try:
            if "simulate.py" in " ".join(child.cmdline()):
                jobs.append(child)
        except psutil.NoSuchProcess:
            continue
    return jobs


def kill_local_job(process):
    name = next((part for part in process.cmdline() if "simulate.py" in part), "?")
    for p in [process, *process.children(recursive=True)]:
        try:
            p.kill()
        except psutil.NoSuchProcess:
            pass
    return f"process {process.pid} ({Path(name).name})"


def soak_run(workdir, args, executor, kills, rng, done_before_kill):
    """Run with --keep-going, killing `kills` running simulation jobs once `done_before_kill` batches exist."""
    log = workdir / "soak_run.log"   # a file, not a pipe: a full pipe would stall Snakemake mid-run
    with open(log, "w") as handle:
        process = subprocess.Popen(snakemake(workdir, *args), cwd=workdir, stdout=handle,
                                   stderr=subprocess.STDOUT, text=True)
        killed, start = _kill_while_running(process, workdir, executor, kills, rng, done_before_kill)
    return process.returncode, time.monotonic() - start, killed, log.read_text()


def _kill_while_running(process, workdir, executor, kills, rng, done_before_kill):
    watched = psutil.Process(process.pid)
    killed, start = [], time.monotonic()
    while process.poll() is None:
        done = len(list((workdir / "results" / "sims").rglob("batch*.nc")))
        if len(killed) < kills and done >= done_before_kill[len(killed)]:
            running = running_slurm_simulations() if executor == "slurm" else running_local_simulations(watched)
            if running:
                time.sleep(rng.uniform(0.5, 2.0))   # somewhere inside the job, not at its start
                victim = rng.choice(running)
                try:
                    killed.append(kill_slurm_job(victim) if executor == "slurm" else kill_local_job(victim))
                except (subprocess.CalledProcessError, psutil.NoSuchProcess):
                    pass                             # it finished meanwhile: pick another
        time.sleep(0.5)
    return killed, start


def same_results(soak, reference):
    """Every netCDF file of the reference, compared with the soak's: values, coordinates and attributes,
    but for git_commit (the provenance of the checkout, which may gain a commit between the runs)."""
    names = sorted(p.relative_to(reference) for p in (reference / "results").rglob("*.nc"))
    differ = []
    for name in names:
        ours, theirs = xr.load_dataset(soak / name), xr.load_dataset(reference / name)
        for ds in (ours, theirs):
            ds.attrs.pop("git_commit", None)
        if not ours.identical(theirs):
            differ.append(str(name))
    return len(names), differ


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--executor", choices=("auto", "slurm", "local"), default="auto")
    parser.add_argument("--points", type=int, default=10)
    parser.add_argument("--batches", type=int, default=10)
    parser.add_argument("--kills", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--folder", type=Path, help="where to run (kept; a finished reference is reused)")
    options = parser.parse_args()
    executor = options.executor
    if executor == "auto":
        executor = "slurm" if slurm_available() else "local"
    elif executor == "slurm" and not slurm_available():
        raise SystemExit("no idle Slurm node: run `sudo tools/slurm-up.sh` first")
    rng = random.Random(options.seed)
    n_jobs = options.points * options.batches
    # kill points spread over the middle of the run
    done_before_kill = sorted(rng.sample(range(n_jobs // 5, 4 * n_jobs // 5), options.kills))
    config = soak_config(options.points, options.batches)
    folder = options.folder or Path(tempfile.mkdtemp(prefix="incline-soak-"))
    try:
        reference = folder / "reference"
        reference_config = reference / "config" / "config.yaml"
        if (reference / TARGET).exists() and yaml.safe_load(reference_config.read_text()) == config:
            reference_s = float("nan")
        else:
            shutil.rmtree(reference, ignore_errors=True)
            workflow_copy(reference, config)
            _, reference_s = run(reference, "--cores", "2", TARGET)
        shutil.rmtree(folder / "soak", ignore_errors=True)
        soak = workflow_copy(folder / "soak", config)
        args = (*SLURM,) if executor == "slurm" else ("--cores", "2")
        args = (*args, "--keep-going", "--retries", "0", TARGET)
        code, first_s, killed, output = soak_run(soak, args, executor, options.kills, rng, done_before_kill)
        failed = output.count("Error in rule simulate:")
        missing = n_jobs - len(list((soak / "results" / "sims").rglob("batch*.nc")))
        rerun_plan = planned_simulations(soak, *args[:-1], TARGET)
        _, rerun_s = run(soak, *args)
        n_files, differ = same_results(soak, reference)
        rows = [
            ("executor", executor),
            ("simulation jobs", n_jobs),
            ("reference run (--cores 2, default executor)",
             f"{reference_s:.0f} s" if reference_s == reference_s else "reused from an earlier run"),
            ("soak run with kills (exit code)", f"{first_s:.0f} s ({code})"),
            ("killed", "; ".join(killed) or "none"),
            ("simulation jobs failed in that run", failed),
            ("batch files missing after it", missing),
            ("simulation jobs the rerun plans", rerun_plan),
            ("rerun", f"{rerun_s:.0f} s"),
            ("files compared with the reference", n_files),
            ("files that differ", ", ".join(differ) or "none"),
        ]
        width = max(len(name) for name, _ in rows)
        for name, value in rows:
            print(f"{name:<{width}}  {value}")
        if differ or missing != rerun_plan:
            raise SystemExit(1)
    finally:
        if options.folder is None:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
