"""Persistent contact: this tree's dem3d kernel against wave 1's (commit 6b10fd5), same machine, same physics.

Run:  git worktree add /tmp/wave1 6b10fd5
      python benchmarks/dem3d_wave1_ab.py --old /tmp/wave1 [--rounds 3] [--balls 20]

The case (issue 25): a 2 mm ball at θ = 1° on a sand-like bed (r 0.20–0.25 mm, fraction 0.8, height
jitter 0.05 mm, 0.1 m × 0.02 m), t_c 2e-5 s (dt = t_c/50), launched rolling at V_i(X_i = 0.2 cm), 20 balls;
the linear law with e_n 0.6, μ 0.13, no rolling resistance and no static hold (wave 1 has neither), the
rest window t_rest 0.05 s. Nearly every step is in contact: the ball rolls a few mm, then sits in a pocket
for the rest window. The bed is generated once, by this tree, and handed to both kernels as arrays.

Each kernel runs in its own process (PYTHONPATH=<tree>/src), the two alternately, --rounds times; each run
reports its CPU time (time.process_time, one numba thread, after a warm-up batch that compiles), the
simulated ball-seconds (sum of stop times), the steps and the contact steps. The batches' stop distances
and times must agree bit for bit (same physics, same numerics): the script says so, or fails.
This tree's runs also report the contacts and the listed grains per force evaluation, and measure in the
same process the reference step (benchmarks/dem3d_speed.py: velocity Verlet with a minimal contact, nothing
else) with one contact (the base) and with three (a pocket): the floor of a step with that many contacts,
before any neighbour list, sheet, rolling resistance, event or stop bookkeeping.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
D, THETA, X_I, T_C, BALLS = 2e-3, 1.0, 0.002, 2e-5, 20


def worker(bed_path, balls):
    import numba
    import numpy as np

    from incline import beds, dem3d
    numba.set_num_threads(1)
    g = np.load(bed_path)
    bed = beds.make_bed(g["x"], g["y"], g["r"], z=g["z"], length=float(g["length"]), width=float(g["width"]))
    params = dem3d.Params(t_c=T_C)
    V_i = math.sqrt(10.0 / 7.0 * params.g * X_I * math.sin(math.radians(THETA)))
    dem3d.run_batch(bed, D, THETA, V_i, 1, 0, params)       # compiles (or loads the cache)
    t0 = time.process_time()
    ds = dem3d.run_batch(bed, D, THETA, V_i, balls, 1, params, diagnostics=True)
    t = time.process_time() - t0
    out = dict(cpu_s=t, ball_s=float(ds.stop_time.sum()), steps=int(ds.n_steps.sum()),
               contact_steps=int(ds.n_contact_steps.sum()), status=ds.status.values.tolist(),
               stop_distance=ds.stop_distance.values.tolist(), stop_time=ds.stop_time.values.tolist())
    if "--floor" in sys.argv:     # since issue 25, counted with the ledger on: untimed, same trajectories
        from dataclasses import replace
        dl = dem3d.run_batch(bed, D, THETA, V_i, balls, 1, replace(params, ledger=True), diagnostics=True)
        evaluations = out["steps"] - int(dl.n_jumped_steps.sum())
        out["contacts_per_step"] = int(dl.n_contact_evaluations.sum()) / evaluations
        out["listed_per_step"] = int(dl.n_listed_evaluations.sum()) / evaluations
    if "--floor" in sys.argv:
        sys.path.insert(0, str(HERE.parent))
        import dem3d_speed
        pb = dem3d_speed.pocket_bed()     # grains of 0.5 mm radius; the ball's radius is D/2
        h = math.sqrt((D / 2 + 0.5e-3) ** 2 - 4 * 0.5e-3**2 / 3)
        out["floor_ns"], out["floor_contacts"] = dem3d_speed.step_floor(
            dem3d.Params(t_c=T_C), D / 2, THETA, (pb.x.values, pb.y.values, pb.z.values, pb.r.values),
            (0.005, 0.005, 0.5e-3 + h, 0.0), 3)
        out["floor1_ns"], _ = dem3d_speed.step_floor(dem3d.Params(t_c=T_C), D / 2, THETA, ([], [], [], []),
                                                     (0.01, 0.01, D / 2 - 1e-9, 0.0), 3)
    print(json.dumps(out))


def run_tree(tree, bed_path, balls, floor=False):
    env = dict(os.environ, PYTHONPATH=str(Path(tree) / "src"))
    cmd = [sys.executable, str(HERE), "--worker", bed_path, "--balls", str(balls)] + (["--floor"] if floor else [])
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--old", default="/tmp/wave1", help="a checkout of 6b10fd5 (git worktree add /tmp/wave1 6b10fd5)")
    ap.add_argument("--new", default=str(HERE.parents[1]), help="the tree to measure (default: this one)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--balls", type=int, default=BALLS)
    ap.add_argument("--worker")
    ap.add_argument("--floor", action="store_true")
    args = ap.parse_args()
    if args.worker:
        return worker(args.worker, args.balls)
    import numpy as np

    from incline import beds, provenance
    bed = beds.generate(0.1, 0.02, 0.20e-3, 0.25e-3, 0.8, 7, height_jitter=0.05e-3)
    with tempfile.TemporaryDirectory() as tmp:
        bed_path = str(Path(tmp) / "bed.npz")
        np.savez(bed_path, x=bed.x.values, y=bed.y.values, z=bed.z.values, r=bed.r.values,
                 length=bed.attrs["length"], width=bed.attrs["width"])
        load = os.getloadavg()[0]
        print(f"# persistent contact on {provenance.cpu_model()}: D {D * 1e3:g} mm, θ {THETA:g}°, t_c {T_C:g} s, "
              f"{args.balls} balls, {bed.sizes['grain']} grains; load average {load:.2f} at the start")
        best = {}
        first = {}
        for r in range(args.rounds):
            for name, tree in (("wave 1 (6b10fd5)", args.old), ("this tree", args.new)):
                out = run_tree(tree, bed_path, args.balls, floor=name == "this tree")
                first.setdefault(name, out)
                per_s = out["cpu_s"] / out["ball_s"]
                per_step = out["cpu_s"] / out["steps"] * 1e9
                print(f"round {r + 1} {name:17s}: {per_s:.4f} CPU-s per ball-second, {per_step:5.1f} ns/step "
                      f"({out['contact_steps'] / out['steps']:.0%} of {out['steps']} steps in contact)"
                      + (f"; {out['contacts_per_step']:.2f} contacts and {out['listed_per_step']:.1f} listed grains "
                         f"per evaluation; reference step, 1 contact {out['floor1_ns']:.1f} ns, 3 contacts "
                         f"{out['floor_ns']:.1f} ns" if "floor_ns" in out else ""),
                      flush=True)
                prev = best.get(name)
                if prev is None or per_s < prev[0]:
                    best[name] = (per_s, per_step, out.get("floor_ns"))
        a, b = first["wave 1 (6b10fd5)"], first["this tree"]
        same = all(a[k] == b[k] for k in ("status", "stop_distance", "stop_time"))
        print(f"# stop distances, times and fates bit for bit the same: {same}")
        old, new = best["wave 1 (6b10fd5)"], best["this tree"]
        print(f"# best of {args.rounds}: wave 1 {old[0]:.4f}, this tree {new[0]:.4f} CPU-s per ball-second: "
              f"{old[0] / new[0]:.2f}x faster; per step {old[1]:.1f} → {new[1]:.1f} ns, "
              f"reference step {new[2]:.1f} ns; "
              f"load average {os.getloadavg()[0]:.2f} at the end")
        if not same:
            sys.exit("the two kernels disagree: not the same physics and numerics")


if __name__ == "__main__":
    main()
