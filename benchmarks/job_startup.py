"""Fixed cost per job of each rule kind: what a job pays before (and besides) its own work.

    python benchmarks/job_startup.py [--repeat N] [--snakemake] [--workflow DIR]

Every number comes from fresh processes, as the minimum over N runs (the machine may be shared: the
minimum is the closest to the cost itself), in wall and CPU seconds:
- imports: `python -c "<the imports of workflow/scripts/<rule>.py>"`, what a rule's script loads
  before it does anything;
- kernel (simulate, trace): after those imports and reading a small bed from its file, the first call
  of the engine minus a second, identical one: numba setting up its compiler target and loading the
  compiled kernel from its cache, which every job that calls numba pays once (the cache must be warm:
  run this once first, or the first pass measures compilation);
- Snakemake's script preamble (`import snakemake.logging, snakemake.iocontainers`, which every
  `script:` job runs to unpickle its `snakemake` object) and the bare interpreter;
- with --snakemake, a cross-check: no-op jobs (the same imports, an empty output) run by
  `snakemake --cores 1`, wall time from each job's `benchmark:` file and for the whole run.
The workflow folder (default: this checkout) supplies the scripts, so the same command measures an
older checkout: `PYTHONPATH=OLD/src python benchmarks/job_startup.py --workflow OLD`.
"""
import argparse
import ast
import csv
import os
import resource
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PREAMBLE = "import pickle, snakemake.logging, snakemake.iocontainers"
ENGINE_RULES = {"simulate": ("dem3d batch", "bds2d batch"), "trace": ("dem3d trace",)}
# what Snakemake's shell sets for a job of one thread (every rule here has threads: 1); without it
# OpenBLAS starts a thread per core at numpy's import, which costs CPU time no job pays
JOB_ENV = dict(os.environ, NUMBA_NUM_THREADS="1", **{name: "1" for name in (
    "OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS",
    "NUMEXPR_NUM_THREADS")})

KERNEL_PROBE = textwrap.dedent("""
    import sys, time
    exec(sys.argv[3])                       # the rule script's imports
    import numpy as np
    from incline import beds, engines
    bed = beds.load(sys.argv[2])
    settings = dict(e_n=0.6, mu=0.13, t_c_s=5e-5, dt_per_t_c=0.02, contact_law="linear",
                    clip_normal_force=False, v_stop_cm_s=0.1, t_rest_s=0.01, t_max_s=0.02)
    def batch(engine):
        engines.run_batch(engine, bed, 0.002, 3.5, 0.05, 1, np.random.SeedSequence(1), settings)
    def trace():
        from incline import dem3d
        p = engines.params("dem3d", settings)
        pos, vel, omega = dem3d.launch_state(bed, 0.002, 0.05, 0.005, p, 3.5)
        dem3d.trace(bed, 0.002, 3.5, pos, vel, omega, p, t_max=0.02, sample_dt=1e-3)
    work = {"dem3d batch": lambda: batch("dem3d"), "bds2d batch": lambda: batch("bds2d"), "dem3d trace": trace}
    walls, cpus = [], []
    for _ in range(2):
        wall, cpu = time.perf_counter(), time.process_time()
        work[sys.argv[1]]()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    print(walls[0] - walls[1], cpus[0] - cpus[1])
""")


def script_imports(script):
    """The import statements of a rule script, as one line of Python."""
    tree = ast.parse(Path(script).read_text())
    return "; ".join(ast.unparse(node) for node in tree.body if isinstance(node, (ast.Import, ast.ImportFrom)))


def timed(argv, repeat):
    """(min wall s, min CPU s) of running argv `repeat` times."""
    walls, cpus = [], []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=JOB_ENV)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return min(walls), min(cpus)


def kernel_load(name, bed, statement, repeat):
    """(min wall s, min CPU s) of the first engine call beyond a second one, after the script's imports."""
    runs = []
    for _ in range(repeat):
        out = subprocess.run([sys.executable, "-c", KERNEL_PROBE, name, str(bed), statement], check=True,
                             capture_output=True, text=True, env=JOB_ENV)
        runs.append([float(x) for x in out.stdout.split()[-2:]])
    return min(r[0] for r in runs), min(r[1] for r in runs)


def fixed_costs(workflow, repeat):
    print(f"{'':<26} {'wall s':>7} {'CPU s':>7}")
    for label, code in (("(interpreter)", "pass"), ("(Snakemake script preamble)", PREAMBLE)):
        wall, cpu = timed([sys.executable, "-c", code], repeat)
        print(f"{label:<26} {wall:>7.3f} {cpu:>7.3f}")
    with tempfile.TemporaryDirectory() as folder:
        bed = Path(folder, "bed.nc")
        subprocess.run([sys.executable, "-c", "import sys; from incline import beds; "
                        "beds.save(beds.generate(0.03, 0.01, 0.20e-3, 0.25e-3, 0.80, 1), sys.argv[1])", bed],
                       check=True)
        print(f"\n{'rule script':<26} {'wall s':>7} {'CPU s':>7}  what")
        for script in sorted(Path(workflow, "workflow", "scripts").glob("*.py")):
            statement = script_imports(script)
            wall, cpu = timed([sys.executable, "-c", statement], repeat)
            print(f"{script.stem:<26} {wall:>7.3f} {cpu:>7.3f}  imports: {statement}")
            for name in ENGINE_RULES.get(script.stem, ()):
                k_wall, k_cpu = kernel_load(name, bed, statement, repeat)
                print(f"{'':<26} {k_wall:>7.3f} {k_cpu:>7.3f}  + first {name} call (numba set-up, cached kernel)")
                print(f"{'':<26} {wall + k_wall:>7.3f} {cpu + k_cpu:>7.3f}  = before its first ball")


def snakemake_jobs(workflow, repeat):
    scripts = sorted(Path(workflow, "workflow", "scripts").glob("*.py"))
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        rules = []
        for script in scripts:
            (folder / f"{script.stem}.py").write_text(
                f"{script_imports(script)}\nopen(snakemake.output[0], 'w').close()\n")
            rules.append(textwrap.dedent(f"""
                rule {script.stem}:
                    output: "out/{script.stem}/{{k}}"
                    benchmark: "bench/{script.stem}/{{k}}.tsv"
                    script: "{script.stem}.py"
                """))
        (folder / "Snakefile").write_text("".join(rules))
        targets = [f"out/{s.stem}/{k}" for s in scripts for k in range(repeat)]
        start = time.perf_counter()
        run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", *targets, "--quiet"], cwd=folder,
                             capture_output=True, text=True)
        total = time.perf_counter() - start
        if run.returncode:
            sys.exit(f"the no-op workflow failed:\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
        # Snakemake samples a job's CPU time every few seconds, too coarsely for these: wall time only
        print(f"\n{'no-op Snakemake job':<26} {'wall s':>7}  (from each job's benchmark: file)")
        for script in scripts:
            records = [next(csv.DictReader(open(path), delimiter="\t"))
                       for path in sorted((folder / "bench" / script.stem).glob("*.tsv"))]
            print(f"{script.stem:<26} {min(float(r['s']) for r in records):>7.3f}")
        print(f"{'(whole run, per job)':<26} {total / len(targets):>7.3f}  with Snakemake's start-up and scheduling")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--snakemake", action="store_true", help="also time no-op jobs under Snakemake")
    parser.add_argument("--workflow", default=str(ROOT), help="checkout whose workflow/scripts to measure")
    args = parser.parse_args()
    fixed_costs(args.workflow, args.repeat)
    if args.snakemake:
        snakemake_jobs(args.workflow, args.repeat)


if __name__ == "__main__":
    main()
