"""dem3d's contact step in several trees, interleaved: medians over rounds, ns per contact step.

Run:  python benchmarks/dem3d_ab.py TREE [TREE ...] [--rounds 10]
Each TREE is a checkout (e.g. `git worktree add /tmp/before <commit>`) whose own `src` runs the step,
in a fresh process per tree and round, the trees in turn: this VM's speed drifts by up to 1.6x within
minutes, and interleaving shifts every tree alike. Each tree's kernels are compiled (or loaded) by a
first, uncounted round. Columns: rolling on the base (1 contact) and resting in a three-grain pocket
(3 contacts), the ledger off and on, without and with rolling resistance (mu_roll 0.02, reduced lever);
each a CPU-time best of 5 within its round (dem3d_speed.py's cases, less the reference step).
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
from dataclasses import replace

CASES = ["1c", "3c", "1c ledger", "3c ledger", "1c roll", "3c roll", "1c roll+ledger", "3c roll+ledger"]


def child():
    import numba

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from dem3d_speed import best, pocket_bed

    from incline import beds, dem3d

    numba.set_num_threads(1)
    R = 1e-3
    empty = beds.make_bed([], [], [], length=10.0, width=0.02)
    pocket = pocket_bed()
    h = math.sqrt((R + 0.5e-3) ** 2 - 4 * 0.5e-3**2 / 3)
    times = []
    for physics in (dem3d.Params(), dem3d.Params(mu_roll=0.02, roll_lever="reduced")):
        for ledger in (False, True):
            params = replace(physics, ledger=ledger)
            for bed, pos, theta in ((empty, [0.01, 0.01, R - 1e-9], 2.0), (pocket, [0.005, 0.005, 0.5e-3 + h], 1.0)):
                def run(bed=bed, theta=theta, pos=pos, params=params):
                    return dem3d.trace(bed, 2 * R, theta, pos, [0, 0, 0], [0, 0, 0], params, t_max=1.0,
                                       sample_dt=1.0, stop_rule=False)
                run()
                t, ds = best(run, 5)
                times.append(t / ds.attrs["n_contact_steps"] * 1e9)
    print(" ".join(f"{t:.2f}" for t in times))


def one_round(tree):
    env = dict(os.environ, PYTHONPATH=os.path.join(tree, "src"))
    done = subprocess.run([sys.executable, os.path.abspath(__file__), "--child"], env=env, capture_output=True,
                          text=True, check=True)
    return [float(x) for x in done.stdout.split()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trees", nargs="*")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--child", action="store_true")
    args = ap.parse_args()
    if args.child:
        return child()
    for tree in args.trees:
        one_round(tree)
    rows = {tree: [] for tree in args.trees}
    for _ in range(args.rounds):
        for tree in args.trees:
            rows[tree].append(one_round(tree))
    print(f"# medians of {args.rounds} interleaved rounds, ns per contact step; load average "
          f"{os.getloadavg()[0]:.2f} at the end")
    print("tree | " + " | ".join(CASES) + " | ledger's cost (1c, 3c; with rolling)")
    for tree, runs in rows.items():
        m = [statistics.median(col) for col in zip(*runs, strict=True)]
        cost = f"+{m[2] / m[0] - 1:.0%}, +{m[3] / m[1] - 1:.0%}; +{m[6] / m[4] - 1:.0%}, +{m[7] / m[5] - 1:.0%}"
        print(f"{tree} | " + " | ".join(f"{x:.1f}" for x in m) + f" | {cost}")


if __name__ == "__main__":
    main()
