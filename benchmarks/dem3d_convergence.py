"""dem3d: does the stop-distance distribution depend on t_c or dt? (issue 3; docs/physics.md, "dem3d")

Run:  python benchmarks/dem3d_convergence.py [--balls 200] [--theta 2.0] [--D 2e-3] [--Xi 0.002]
                                            [--radii-mm 0.20 0.25] [--jitter-mm 0] [--t-c 5e-5]
                                            [--mu-roll 0] [--e-n 0.6] [--t-hold 0] [--dt-per-t-c 0.02]
                                            [--holes-per-cm2 0] [--hole-radius-mm 0.8] [--seed 100]
Three batches at one reference point on a sand bed (beds.generate: r 0.20–0.25 mm by default, fraction
0.8, 0.3 m × 0.02 m, seed 1): the candidate t_c and dt = t_c × dt_per_t_c, t_c halved (dt following it),
and dt halved (t_c kept). The largest t_c whose results cannot be told from t_c/2 at a campaign's ball count
is the one to use: each halving of t_c doubles the steps per ball. Each batch draws its launch positions from its own seed, so the samples are
independent, as the two-sample Kolmogorov–Smirnov and Anderson–Darling tests assume. Escaped balls
are censored at the plane's end in every batch alike, which leaves both tests valid.
A p-value above 0.05 says the change is invisible at this sample size.
"""
import argparse
import time
import warnings

import numpy as np
from scipy import stats

from incline import beds, dem3d, launch


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=200)
    ap.add_argument("--theta", type=float, default=2.0)
    ap.add_argument("--D", type=float, default=2e-3)
    ap.add_argument("--Xi", type=float, default=0.002)
    ap.add_argument("--radii-mm", type=float, nargs=2, default=(0.20, 0.25))
    ap.add_argument("--jitter-mm", type=float, default=0.0)
    ap.add_argument("--t-c", type=float, default=5e-5)
    ap.add_argument("--mu-roll", type=float, default=0.0)
    ap.add_argument("--e-n", type=float, default=0.6)
    ap.add_argument("--t-hold", type=float, default=0.0)
    ap.add_argument("--dt-per-t-c", type=float, default=0.02)
    ap.add_argument("--holes-per-cm2", type=float, default=0.0)
    ap.add_argument("--hole-radius-mm", type=float, default=0.8)
    ap.add_argument("--seed", type=int, default=100, help="batch i draws its balls from SeedSequence(seed + i)")
    args = ap.parse_args()
    r_min, r_max = (r / 1000 for r in args.radii_mm)
    bed = beds.generate(0.3, 0.02, r_min, r_max, 0.8, 1, height_jitter=args.jitter_mm / 1000,
                        holes_per_cm2=args.holes_per_cm2, hole_radius=args.hole_radius_mm / 1000)
    V = launch.speed_from_runup(args.Xi, args.theta)
    physics = dict(t_max=20.0, mu_roll=args.mu_roll, e_n=args.e_n, t_hold=args.t_hold)
    f = args.dt_per_t_c
    base = dem3d.Params(t_c=args.t_c, dt=args.t_c * f, **physics)
    variants = {
        f"candidate (t_c={base.t_c:g}, dt=t_c/{1 / f:g})": base,
        f"t_c halved ({base.t_c / 2:g}, dt=t_c/{1 / f:g})": dem3d.Params(t_c=base.t_c / 2, dt=base.t_c / 2 * f,
                                                                     **physics),
        f"dt halved (t_c={base.t_c:g}, dt=t_c/{2 / f:g})": dem3d.Params(t_c=base.t_c, dt=base.time_step / 2,
                                                                     **physics),
    }
    print(f"# D={args.D * 1e3:g} mm, theta={args.theta:g} deg, X_i={args.Xi * 100:g} cm, "
          f"V_i={V * 100:.2f} cm/s, {args.balls} balls per batch, sand bed {bed.sizes['grain']} grains, "
          f"mu_roll={args.mu_roll:g}, e_n={args.e_n:g}, holes {args.holes_per_cm2:g}/cm2 of {args.hole_radius_mm:g} mm")
    samples = {}
    for i, (name, params) in enumerate(variants.items()):
        t0 = time.process_time()
        ds = dem3d.run_batch(bed, args.D, args.theta, V, args.balls, np.random.SeedSequence(args.seed + i), params)
        L = ds.stop_distance.values
        fates = np.bincount(ds.status.values, minlength=4).tolist()
        samples[name] = L
        print(f"{name:34s} median L {np.median(L) * 100:6.2f} cm, mean {np.mean(L) * 100:6.2f} cm, "
              f"sd {np.std(L) * 100:5.2f} cm, trapped/escaped/timeout/error {fates}, {time.process_time() - t0:.0f} CPU-s")
    ref = samples[next(iter(variants))]
    for name in list(variants)[1:]:
        ks = stats.ks_2samp(ref, samples[name])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")     # the capped p-value is reported as capped below
            ad = stats.anderson_ksamp([ref, samples[name]], variant="midrank")
        print(f"candidate vs {name:34s} KS D={ks.statistic:.3f} p={ks.pvalue:.3f};  "
              f"AD stat={ad.statistic:.3f} p~{ad.pvalue:.3f} (capped to [0.001, 0.25])")


if __name__ == "__main__":
    main()
