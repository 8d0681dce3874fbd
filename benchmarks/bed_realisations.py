"""Fig. 1 on several realisations of one bed: is the spiky 2 mm histogram the bed's or the mechanism's?

Run:  python benchmarks/bed_realisations.py [--config config/config.yaml] [--bed sand] [--seeds 1 2 3 4 5 6]
                                          [--D-mm 2] [--theta 3.5] [--Xi-cm 0.2] [--balls 200] [--jobs 2]
Each seed redraws beds.<bed> with only its `seed` changed (same settings, same holes density). Every bed
gets the same balls: the campaign's batch seeds of the config (incline.seeds.batch_seed), so the seed the
config names reproduces the default run's first `--balls` balls of that point. Per bed: the trapped
share, the median L, the KDE peak (the scorecard's L_peak, tails.auto_L0), α of the exponential tail with
its bootstrap CI and the LR test against a Weibull (fit.tails.exponential_tail, as the fit stage), and the
share of trapped balls at the bed's three most common stopping places (0.2 mm bins along x). Then the
k-sample Anderson–Darling test of the trapped distances across beds (scipy.stats.anderson_ksamp; its p is
clipped to [0.001, 0.25]): a small p says the bed's realisation shapes the distribution, beyond ball noise.
"""
import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import yaml
from scipy import stats

from incline import batches, beds, records, seeds
from incline import config as grid
from incline.fit import tails
from incline.units import si

SPOT_BIN_M = 2e-4


def one_bed(cfg, bed_name, seed, D_mm, theta, Xi_cm, n_balls):
    bed_settings = {**grid.bed_geometry(cfg, bed_name), "seed": seed}
    bed = beds.generate(**si(bed_settings))
    settings = grid.engine_settings(cfg, "dem3d", bed_name)
    size = grid.batch_size(cfg, "dem3d")
    where = si({"D_mm": D_mm, "theta_deg": theta, "Xi_cm": Xi_cm})
    parts = []
    for batch in range(grid.batch_count(n_balls, size)):
        ball_seed = seeds.batch_seed(cfg["seed"], "dem3d", bed_name, grid.fmt(D_mm), grid.fmt(theta),
                                     grid.fmt(Xi_cm), batch)
        ds = batches.simulate("dem3d", bed, where["D"], where["theta"], where["Xi"], batch, size, settings,
                              ball_seed)
        parts.append((ds["stop_distance"].values.ravel(), ds["status"].values.ravel()))
    L = np.concatenate([p[0] for p in parts])[:n_balls]
    status = np.concatenate([p[1] for p in parts])[:n_balls]
    return bed.sizes["grain"], int(bed.attrs.get("n_holes", 0)), L, status != records.TRAPPED


def summary(L, censored, D):
    fit = tails.exponential_tail(L, censored, L0="auto", n_boot=200, seed=0)
    trapped = L[~censored]
    counts = np.bincount(np.floor(trapped / SPOT_BIN_M).astype(int)) if trapped.size else np.zeros(1)
    spots = np.sort(counts)[-3:].sum() / max(trapped.size, 1)
    return {"trapped": trapped.size / L.size, "median_mm": 1e3 * np.median(L), "peak_D": fit.L0 / D,
            "alpha": fit.alpha / 100, "ci": tuple(c / 100 for c in fit.alpha_ci), "p": fit.pvalue,
            "spots": spots}


def row(label, grains, holes, s):
    return (f"| {label} | {grains} | {holes} | {s['trapped']:.2f} | {s['median_mm']:.2f} | {s['peak_D']:.2f} | "
            f"{s['alpha']:.2f} [{s['ci'][0]:.2f}, {s['ci'][1]:.2f}] | {s['p']:.2g} | {s['spots']:.2f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--bed", default="sand")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    ap.add_argument("--D-mm", type=float, default=2.0)
    ap.add_argument("--theta", type=float, default=3.5)
    ap.add_argument("--Xi-cm", type=float, default=0.2)
    ap.add_argument("--balls", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    cfg = yaml.safe_load(open(args.config))
    D = args.D_mm / 1000
    with ProcessPoolExecutor(args.jobs) as pool:
        n = len(args.seeds)
        runs = list(pool.map(one_bed, [cfg] * n, [args.bed] * n, args.seeds, [args.D_mm] * n, [args.theta] * n,
                             [args.Xi_cm] * n, [args.balls] * n))
    print(f"# {args.config}: bed {args.bed} (config seed {cfg['beds'][args.bed]['seed']}), D {args.D_mm:g} mm, "
          f"θ {args.theta:g}°, X_i {args.Xi_cm:g} cm, {args.balls} balls per bed, the same balls on every bed")
    print("| bed seed | grains | holes | trapped | median L (mm) | peak L/D | α cm⁻¹ [95% CI] | tail LR p "
          "| share at 3 commonest stops |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s, (grains, holes, L, c) in zip(args.seeds, runs, strict=True):
        print(row(str(s), grains, holes, summary(L, c, D)))
    L_all = np.concatenate([r[2] for r in runs])
    c_all = np.concatenate([r[3] for r in runs])
    print(row(f"pooled ({len(runs)} beds)", "", "", summary(L_all, c_all, D)))
    samples = [r[2][~r[3]] for r in runs if (~r[3]).sum() >= 5]
    if len(samples) >= 2:
        res = stats.anderson_ksamp(samples, variant="midrank")
        print(f"\nk-sample Anderson–Darling across beds (trapped L): statistic {res.statistic:.3g}, "
              f"p {res.pvalue:.3g} (clipped to [0.001, 0.25])")


if __name__ == "__main__":
    main()
