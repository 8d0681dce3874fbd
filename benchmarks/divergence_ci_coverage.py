"""Coverage of θ_AB's 95% CI (fit.divergence_angle) on synthetic L* of the right form, L* = A/(θ_AB − θ).

Run:  python benchmarks/divergence_ci_coverage.py [--sets 200]
      PYTHONPATH=<another tree>/src python benchmarks/divergence_ci_coverage.py   (that tree's CI, e.g.
      6ef388e's bootstrap over the L* errors, whose defaults the call below also uses)

Three designs: 5 angles below θ_AB = 2.6° with 15% log-normal scatter (tests/fit/test_transition.py's
coverage test), 7 below 4.4° with 10%, and 15 from 1.5° to 5° below 5.2° with 10%; each L*'s 95% band is
its scatter's. Prints the fraction of the sets whose CI covers the true θ_AB, and the CI's median width.
"""
import argparse

import numpy as np

from incline import fit

DESIGNS = {   # name: (angles, A in m·degree, θ_AB, relative scatter)
    "5 angles, 15%": (np.array([1.5, 1.75, 2.0, 2.25, 2.4]), 0.05, 2.6, 0.15),
    "7 angles, 10%": (np.array([2.5, 3.0, 3.25, 3.5, 3.75, 4.0, 4.2]), 0.01, 4.4, 0.10),
    "15 angles, 10%": (np.arange(1.5, 5.01, 0.25), 0.02, 5.2, 0.10),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sets", type=int, default=200)
    args = ap.parse_args()
    for name, (theta, A, theta_AB, sigma) in DESIGNS.items():
        rng = np.random.default_rng(11)
        hits, widths = 0, []
        for _ in range(args.sets):
            L = A / (theta_AB - theta) * np.exp(sigma * rng.standard_normal(theta.size))
            low, high = fit.divergence_angle(theta, L, L * np.exp(-1.96 * sigma), L * np.exp(1.96 * sigma)).theta_AB_ci
            hits += low <= theta_AB <= high
            widths.append(high - low)
        print(f"{name}: coverage {hits / args.sets:.3f}, median width {np.nanmedian(widths):.3f}°")


if __name__ == "__main__":
    main()
