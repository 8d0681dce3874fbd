"""The bed's FIRE relaxation: this tree's kernel against another tree's, alternately, on one config's bed.

Run:  git worktree add /tmp/old 9b4f872
      python benchmarks/bed_relax_ab.py --old /tmp/old [--bed sand] [--config config/config.yaml] [--rounds 2]

The config's bed (its beds.<name> entry as the bed rule reads it, incline.config.bed_geometry) is drawn
once by this tree up to its relaxation (beds.generate's start positions and radii, captured at the call of
_beds_kernel._relax). Each round runs the relaxation in two fresh processes (PYTHONPATH=<tree>/src), the
other tree's first: each warms its kernel on a tiny bed, then times the whole relaxation
(time.perf_counter, one thread). The two must end with the same status, step count and positions, bit
for bit (the script says so, or fails).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).resolve()
ROOT = HERE.parents[1]

WORKER = r"""
import json, sys, time
import numpy as np
from incline._beds_kernel import _relax
a = np.load(sys.argv[1])
rng = np.random.default_rng(0)
_relax(rng.uniform(0, 20, 60), rng.uniform(0, 5, 60), np.full(60, 1.0), 20.0, 5.0, 1e-3, 10_000)
x, y = a["x"].copy(), a["y"].copy()
t = time.perf_counter()
status, steps, worst = _relax(x, y, a["r"], float(a["length"]), float(a["width"]), float(a["tolerance"]),
                              int(a["max_steps"]))
seconds = time.perf_counter() - t
np.savez(sys.argv[2], x=x, y=y)
print(json.dumps(dict(seconds=seconds, status=int(status), steps=int(steps), worst=float(worst))))
"""


class _Captured(Exception):
    pass


def capture_inputs(config, bed_name, path):
    """The arguments beds.generate hands _relax for the config's bed, saved to path."""
    sys.path.insert(0, str(ROOT / "src"))
    from incline import _beds_kernel, beds
    from incline.config import bed_geometry
    from incline.units import si

    settings = bed_geometry(yaml.safe_load(Path(config).read_text()), bed_name)

    def capture(x, y, r, length, width, tolerance, max_steps):
        np.savez(path, x=x, y=y, r=r, length=length, width=width, tolerance=tolerance, max_steps=max_steps)
        raise _Captured

    _beds_kernel._relax, original = capture, _beds_kernel._relax
    try:
        beds.generate(**si(settings))
    except _Captured:
        return np.load(path)["x"].size
    finally:
        _beds_kernel._relax = original
    raise RuntimeError("beds.generate did not relax")


def run(tree, inputs, outputs):
    env = dict(os.environ, PYTHONPATH=str(Path(tree) / "src"), NUMBA_NUM_THREADS="1")
    done = subprocess.run([sys.executable, "-c", WORKER, inputs, outputs], env=env, check=True,
                          capture_output=True, text=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True, help="the other tree (a git worktree)")
    parser.add_argument("--bed", default="sand")
    parser.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        inputs = os.path.join(folder, "inputs.npz")
        grains = capture_inputs(args.config, args.bed, inputs)
        print(f"bed {args.bed} of {args.config}: {grains} grains")
        times = {"old": [], "this": []}
        for k in range(args.rounds):
            ends = {}
            for name, tree in (("old", args.old), ("this", ROOT)):
                out = os.path.join(folder, f"{name}.npz")
                result = run(tree, inputs, out)
                times[name].append(result["seconds"])
                ends[name] = (result["status"], result["steps"], np.load(out))
                print(f"round {k + 1}, {name:4s}: {result['seconds']:6.2f} s, status {result['status']},"
                      f" {result['steps']} steps, largest overlap {result['worst']:.3g}")
            (s0, n0, a), (s1, n1, b) = ends["old"], ends["this"]
            same = s0 == s1 and n0 == n1 and all(a[v].tobytes() == b[v].tobytes() for v in ("x", "y"))
            if not same:
                sys.exit(f"round {k + 1}: the two relaxations differ")
        best_old, best_this = min(times["old"]), min(times["this"])
        print(f"bit for bit the same; best of {args.rounds}: old {best_old:.2f} s, this {best_this:.2f} s,"
              f" {best_old / best_this:.2f}x")


if __name__ == "__main__":
    main()
