"""How far each row of the sensitivity map moves between draws of the same bed (config/realisations.yaml).

Run:  python benchmarks/realisation_spread.py [--config config/config.yaml] results/sensitivity/jacobian.nc \
          results/sensitivity/points/base.nc results/realisations/points/*.nc
The map's base point and the realisation points share conditions, balls and ball seeds (common random
numbers), so a row's spread across them is the bed realisation's alone. Prints a markdown table: each
row's value per bed seed, the mean, the standard deviation over beds, and that deviation in units of the
scorecard tolerance (the jacobian's `tolerance`: the same scale the map's ×tol columns use). Then the
calibration's loss (config calibration.gauss_newton: its targets, σ and missing penalty) on each bed.
"""
import argparse
import json

import numpy as np
import xarray as xr
import yaml

from incline.calibration import gauss_newton


def bed_seed(point):
    return json.loads(point.attrs["bed_settings"])["seed"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("jacobian")
    ap.add_argument("points", nargs="+")
    args = ap.parse_args()
    jac = xr.load_dataset(args.jacobian)
    points = sorted((xr.load_dataset(p) for p in args.points), key=bed_seed)
    seeds = [bed_seed(p) for p in points]
    print("| row | role | paper | tolerance | " + " | ".join(f"seed {s}" for s in seeds)
          + " | mean | SD over beds | SD / tolerance |")
    print("|---" * (len(seeds) + 7) + "|")
    for row in jac["row"].values:
        values = np.array([float(p[row]) if row in p else np.nan for p in points])
        tol = float(jac["tolerance"].sel(row=row))
        ok = values[np.isfinite(values)]
        mean, sd = (ok.mean(), ok.std(ddof=1)) if ok.size >= 2 else (np.nan, np.nan)
        cells = " | ".join("—" if not np.isfinite(v) else f"{v:.3g}" for v in values)
        print(f"| {row} | {str(jac['role'].sel(row=row).values)} | {float(jac['paper'].sel(row=row)):.3g} | "
              f"{tol:.3g} | {cells} | {mean:.3g} | {sd:.2g} | {sd / tol:.2f} |")
    protocol = yaml.safe_load(open(args.config))["calibration"]["gauss_newton"]
    losses = [gauss_newton.loss({row: float(p[row]) for row in protocol["targets"] if row in p},
                                protocol["targets"], protocol["missing_penalty"]) for p in points]
    print("\ncalibration loss per bed: " + ", ".join(f"seed {s} {v:.2f}" for s, v in zip(seeds, losses, strict=True)))


if __name__ == "__main__":
    main()
