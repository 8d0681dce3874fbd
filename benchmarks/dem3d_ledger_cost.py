"""The energy ledger's cost per batch: off, kept by a sample (every k-th ball), kept by every ball.

Run:  python benchmarks/dem3d_ledger_cost.py [--balls 24] [--rounds 5] [--every 4]
At dem3d_speed.py's reference points with the configured physics: one numba thread, CPU time of this
process, the three settings interleaved in each round (this VM's speed drifts within minutes), the
median over rounds of each setting's time over the ledger-off time of the same round. The trajectories
are the same in all three (tests/physics/test_dem3d_ledger.py), so the ratios are the ledger's cost.
"""
import argparse
import platform
import statistics
import time
from dataclasses import replace

import numba
import numpy as np
from dem3d_speed import reference_points

from incline import dem3d, provenance


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=24)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--every", type=int, default=4)
    ap.add_argument("--length", type=float, default=0.3)
    args = ap.parse_args()
    numba.set_num_threads(1)
    print(f"# the ledger's cost per batch on {provenance.cpu_model()} ({platform.machine()}), numba "
          f"{numba.__version__}; one thread, CPU time; {args.balls} balls a batch, median of {args.rounds} "
          f"interleaved rounds")
    _, _, points = reference_points(args.length)
    for name, bed, D, theta, V, label, physics in points:
        P = physics["configured"]
        settings = {"off": P, f"every {args.every}th ball": replace(P, ledger_every=args.every),
                    "every ball": replace(P, ledger=True)}
        for p in settings.values():
            dem3d.run_batch(bed, D, theta, V, 2, 0, p)
        times = {key: [] for key in settings}
        for _ in range(args.rounds):
            for key, p in settings.items():
                t0 = time.process_time()
                ds = dem3d.run_batch(bed, D, theta, V, args.balls, 1, p)
                times[key].append(time.process_time() - t0)
        off = np.array(times["off"])
        cells = [f"off {statistics.median(off) / args.balls:.4f} s/ball"]
        for key in list(settings)[1:]:
            ratio = statistics.median(np.array(times[key]) / off)
            cells.append(f"{key} {ratio - 1:+.1%}")
        print(f"{name:4s} D={D * 1e3:5.1f} mm θ={theta:3.1f}° {label:12s}: " + ", ".join(cells)
              + f"  (mean L {float(ds.stop_distance.mean()) * 100:.1f} cm)")


if __name__ == "__main__":
    main()
