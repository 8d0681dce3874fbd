"""Speed of the bds2d engine: collision events per second per core, and balls per second.

Usage: python benchmarks/bds2d_speed.py [--balls N] [--threads T] [--theta DEG ...]
Single-threaded by default (per-core numbers). A measurement, not a test; the machine may be shared,
so the time used is this process's CPU time
(single thread) when smaller than the wall time; run it a few times and keep the best.
"""
import argparse
import time

import numba

from incline import bds2d


def measure(theta, n_balls, D=2e-3, V_i=0.05, length=0.5, repeat=3, seed=1):
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, length)
    bds2d.run_batch(line, D, theta, V_i, 4, seed)        # compile / load the cache
    best = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        c0 = time.process_time()
        ds = bds2d.run_batch(line, D, theta, V_i, n_balls, seed)
        wall = time.perf_counter() - t0
        # CPU time of this process: on a shared machine it excludes the time others hold the core
        wall = min(wall, time.process_time() - c0)
        if best is None or wall < best[0]:
            best = (wall, ds)
    wall, ds = best
    n_coll = int(ds.n_collisions.sum())
    n_ev = int(ds.n_events.sum())
    st = ds.status.values
    return dict(theta=theta, balls=n_balls, wall_s=wall, collisions=n_coll, events=n_ev,
                coll_per_s=n_coll / wall, events_per_s=n_ev / wall, balls_per_s=n_balls / wall,
                trapped=float((st == 0).mean()), escaped=float((st == 1).mean()),
                coll_per_ball=n_coll / n_balls)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=4000)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--theta", type=float, nargs="*", default=[3.0, 8.0, 12.0])
    a = ap.parse_args()
    numba.set_num_threads(a.threads)
    print(f"threads={a.threads}  D=2 mm, sand line (r 0.20-0.25 mm, fraction 0.8, 0.5 m), V_i=5 cm/s")
    print(f"{'theta':>6} {'balls':>6} {'cpu s':>8} {'coll/ball':>10} {'Mcoll/s':>8} {'Mevents/s':>10} "
          f"{'balls/s':>9} {'trapped':>8}")
    for th in a.theta:
        n = a.balls if th < 8 else max(200, a.balls // 10)
        r = measure(th, n)
        print(f"{th:6.1f} {n:6d} {r['wall_s']:8.3f} {r['coll_per_ball']:10.1f} {r['coll_per_s'] / 1e6:8.3f} "
              f"{r['events_per_s'] / 1e6:10.3f} {r['balls_per_s']:9.0f} {r['trapped']:8.3f}")


if __name__ == "__main__":
    main()
