"""Calibrate the rough bed's roughness against the paper's trapping numbers (docs/physics.md, "Roughness
and dissipation").

Run:  python benchmarks/roughness_calibration.py sand [--jitter-mm 0 0.05 0.1 0.15 0.2]
          [--layer 0 0.02 0.05 0.1] [--radii-mm 0.20 0.25] [--bed-seed 1] [--balls 100] [--length-cm 30]
      python benchmarks/roughness_calibration.py md [--jitter-mm 0 0.05 0.1 0.2] [--balls 30] [--traces 2]
Writes benchmarks/out/roughness_calibration.csv (one row per bed setting and reference point; appended,
so that several invocations build one table), roughness_calibration_summary.csv (one row per sand
bed setting: α(3.5°), α(5°), θ_T, the loss below) and roughness_calibration_md.csv. One numba thread.

The engine is fixed (e_n 0.6, μ 0.13, t_c 5e-5 s, dt t_c/50, clipped linear law, v_stop 0.5 cm/s,
t_rest 0.05 s: config/config.yaml); only the bed changes. Launch positions y are drawn from a seed
fixed per reference point, the same for every bed (common random numbers across settings).

Loss, fixed before the sweep (priority order of the brief, terms scaled to be comparable):
    loss = ln²(α(3.5°)/2.9 cm⁻¹) + ln²(α(5°)/0.5 cm⁻¹)
           + 0.5 · min(((θ_T − 4.6°)/0.5°)², 4) + 0.25 · (1 − f_trap(10.3 mm, 2°, X_i 10.5 cm))²
α from incline.fit.exponential_tail (censoring-aware MLE, L0 "auto"). An α that cannot be estimated
because (almost) every ball escapes counts as 1/strip length (an upper bound of sorts); a missing θ_T
counts as the cap (4, i.e. ≥ 1° off). A factor 2 off in α costs 0.48, θ_T 0.5° off costs 0.5.
"""
import argparse
import csv
import math
import os
import time

import numba
import numpy as np

from incline import beds, dem3d, fit, launch, records

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "out")

# (D m, θ degree, X_i m) — the paper's reference points (Sec. III, IV)
SAND_POINTS = ([(2e-3, th, 0.2e-2) for th in (2, 3, 3.5, 4, 4.5, 5, 6)]
               + [(3e-3, th, 0.2e-2) for th in (3, 4, 5)]
               + [(10.3e-3, 2, 0.5e-2), (10.3e-3, 2, 10.5e-2)])
MD_POINTS = [(5e-3, 1, v) for v in (0.10, 0.20, 0.30, 0.40)]   # (D, θ, V_i m/s)

ALPHA_35, ALPHA_5, THETA_T = 290.0, 50.0, 4.6    # m-1, m-1, degree (config/paper_values.yaml)

FIELDS = ["bed", "r_min_mm", "r_max_mm", "height_jitter_mm", "second_layer_fraction", "bed_seed",
          "length_cm", "sheet_drop_mm", "D_mm", "theta_deg", "Xi_cm", "V_i_cm_s", "n_balls", "n_trapped",
          "n_escaped", "n_timeout", "n_error", "trapped_fraction", "alpha_per_cm", "alpha_se_per_cm",
          "alpha_ci_lo", "alpha_ci_hi", "L0_cm", "n_tail_events", "alpha_reason", "mean_L_trapped_cm",
          "median_L_trapped_cm", "airborne_fraction", "airborne_fraction_trapped", "n_collisions_mean",
          "wall_s"]


def engine_params(length):
    return dem3d.Params(e_n=0.6, mu=0.13, t_c=5e-5, dt=5e-5 / 50, v_stop=0.5e-2, t_rest=0.05, t_max=20.0,
                        contact_law="linear", clip_normal=True, plane_length=length)


def point_seed(D, theta, x):
    """The launch positions' seed: a function of the reference point only, not of the bed."""
    return np.random.SeedSequence(19980501, spawn_key=(int(round(D * 1e6)), int(round(theta * 100)),
                                                       int(round(x * 1e5))))


def sheet_drop(bed):
    """How far the sheet (at the highest grain top) sits above the base layer's median grain top."""
    z, r = bed["z"].values, bed["r"].values
    base = z <= r + 1e-12
    return float(bed.attrs["top_height"] - np.median((z + r)[base]))


def measure(bed, D, theta, V_i, n, seed, params):
    t0 = time.perf_counter()
    ds = dem3d.run_batch(bed, D, theta, V_i, n, seed, params)
    wall = time.perf_counter() - t0
    status = ds["status"].values
    L = ds["stop_distance"].values
    trapped = status == records.TRAPPED
    censored = (status == records.ESCAPED) | (status == records.TIMEOUT)
    ok = trapped | censored
    tail = fit.exponential_tail(L[ok], censored[ok], L0="auto", n_boot=200, seed=0)
    mean_L = fit.mean_trapped(L[ok], censored[ok])[0]
    air = ds["airborne_fraction"].values
    row = dict(n_balls=n, n_trapped=int(trapped.sum()), n_escaped=int((status == records.ESCAPED).sum()),
               n_timeout=int((status == records.TIMEOUT).sum()), n_error=int((status == records.ERROR).sum()),
               trapped_fraction=float(trapped.sum() / max(ok.sum(), 1)),
               alpha_per_cm=tail.alpha / 100, alpha_se_per_cm=tail.alpha_se / 100,
               alpha_ci_lo=tail.alpha_ci[0] / 100, alpha_ci_hi=tail.alpha_ci[1] / 100, L0_cm=tail.L0 * 100,
               n_tail_events=tail.n_events, alpha_reason=tail.reason, mean_L_trapped_cm=mean_L * 100,
               median_L_trapped_cm=float(np.median(L[trapped]) * 100) if trapped.any() else np.nan,
               airborne_fraction=float(np.nanmean(air)),
               airborne_fraction_trapped=float(np.nanmean(air[trapped])) if trapped.any() else np.nan,
               n_collisions_mean=float(np.mean(ds["n_collisions"].values)), wall_s=wall)
    return row, tail


def append_rows(path, rows, fields):
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        if new:
            w.writeheader()
        w.writerows(rows)


def fmt(v, spec=".3g"):
    return format(v, spec) if isinstance(v, float) else str(v)


def loss_terms(alpha35, alpha5, theta_T, f_big, length):
    floor = 1.0 / length                       # m-1: "α ≲ 1/strip" when nothing is trapped in the tail
    a35 = alpha35 if np.isfinite(alpha35) else floor
    a5 = alpha5 if np.isfinite(alpha5) else floor
    t = min(((theta_T - THETA_T) / 0.5) ** 2, 4.0) if np.isfinite(theta_T) else 4.0
    terms = (math.log(a35 / ALPHA_35) ** 2, math.log(a5 / ALPHA_5) ** 2, 0.5 * t, 0.25 * (1.0 - f_big) ** 2)
    return sum(terms), terms


def sand(args):
    length = args.length_cm / 100
    params = engine_params(length)
    r_min, r_max = args.radii_mm[0] * 1e-3, args.radii_mm[1] * 1e-3
    path = os.path.join(OUT, "roughness_calibration.csv")
    for seed in args.bed_seed:
        for layer in args.layer:
            for jit in args.jitter_mm:
                t0 = time.perf_counter()
                bed = beds.generate(length, 0.02, r_min, r_max, 0.8, seed, height_jitter=jit * 1e-3,
                                    second_layer_fraction=layer)
                base = dict(bed="sand", r_min_mm=args.radii_mm[0], r_max_mm=args.radii_mm[1],
                            height_jitter_mm=jit, second_layer_fraction=layer, bed_seed=seed,
                            length_cm=args.length_cm, sheet_drop_mm=sheet_drop(bed) * 1e3)
                print(f"# sand r {args.radii_mm[0]}-{args.radii_mm[1]} mm, jitter {jit} mm, layer {layer}, "
                      f"seed {seed}: {bed.sizes['grain']} grains, sheet {base['sheet_drop_mm']:.3f} mm above "
                      f"the base layer's median top ({time.perf_counter() - t0:.1f} s)", flush=True)
                rows, tails = [], {}
                for D, th, Xi in SAND_POINTS:
                    V_i = launch.speed_from_runup(Xi, th)
                    row, tail = measure(bed, D, th, V_i, args.balls, point_seed(D, th, Xi), params)
                    row.update(base, D_mm=D * 1e3, theta_deg=th, Xi_cm=Xi * 100, V_i_cm_s=V_i * 100)
                    rows.append(row)
                    tails[(D, th, Xi)] = (tail, row)
                    print(f"  D {D * 1e3:5.1f} mm θ {th:4.1f}° X_i {Xi * 100:4.1f} cm: trapped "
                          f"{row['n_trapped']:3d}/{args.balls} α {fmt(row['alpha_per_cm'])} cm⁻¹ "
                          f"mean L {fmt(row['mean_L_trapped_cm'])} cm air {row['airborne_fraction']:.3f} "
                          f"({row['wall_s']:.1f} s)", flush=True)
                append_rows(path, rows, FIELDS)
                summarize(base, tails, length)


def summarize(base, tails, length):
    D2 = [(k, v) for k, v in tails.items() if k[0] == 2e-3]
    thetas = np.array([k[1] for k, _ in D2], dtype=float)
    alpha = np.array([v[0].alpha for _, v in D2])
    se = np.array([v[0].alpha_se for _, v in D2])
    boot = np.full((thetas.size, 200), np.nan)
    for i, (_, v) in enumerate(D2):
        if v[0].alpha_boot is not None and v[0].alpha_boot.size == 200:
            boot[i] = v[0].alpha_boot
    tr = fit.transition_angle(thetas, alpha, se, D=2e-3, alpha_boot=boot)
    a35 = tails[(2e-3, 3.5, 0.2e-2)][0].alpha
    a5 = tails[(2e-3, 5, 0.2e-2)][0].alpha
    big = tails[(10.3e-3, 2, 10.5e-2)][1]
    big_low = tails[(10.3e-3, 2, 0.5e-2)][1]
    total, terms = loss_terms(a35, a5, tr.theta_T, big["trapped_fraction"], length)
    row = dict(base, alpha35_per_cm=a35 / 100, alpha5_per_cm=a5 / 100, theta_T=tr.theta_T,
               theta_T_lo=tr.theta_T_ci[0], theta_T_hi=tr.theta_T_ci[1], theta_T_reason=tr.reason,
               D3_trapped_3=tails[(3e-3, 3, 0.2e-2)][1]["trapped_fraction"],
               D3_trapped_4=tails[(3e-3, 4, 0.2e-2)][1]["trapped_fraction"],
               D3_trapped_5=tails[(3e-3, 5, 0.2e-2)][1]["trapped_fraction"],
               D10_Xi05_trapped=big_low["trapped_fraction"], D10_Xi05_mean_L_cm=big_low["mean_L_trapped_cm"],
               D10_Xi105_trapped=big["trapped_fraction"], D10_Xi105_mean_L_cm=big["mean_L_trapped_cm"],
               loss=total, loss_alpha35=terms[0], loss_alpha5=terms[1], loss_theta_T=terms[2],
               loss_big=terms[3])
    fields = list(row)
    append_rows(os.path.join(OUT, "roughness_calibration_summary.csv"), [row], fields)
    print(f"  => α(3.5°) {fmt(a35 / 100)} α(5°) {fmt(a5 / 100)} cm⁻¹, θ_T {fmt(tr.theta_T)}° "
          f"[{fmt(tr.theta_T_ci[0])}, {fmt(tr.theta_T_ci[1])}] {tr.reason}; D3 trapped "
          f"{row['D3_trapped_3']:.2f}/{row['D3_trapped_4']:.2f}/{row['D3_trapped_5']:.2f} at 3/4/5°; "
          f"D10.3 2° trapped {big_low['trapped_fraction']:.2f} (X_i 0.5) {big['trapped_fraction']:.2f} "
          f"(X_i 10.5); loss {total:.2f} = " + " + ".join(f"{t:.2f}" for t in terms), flush=True)


def md(args):
    length = args.length_cm / 100
    params = engine_params(length)
    r = 0.5e-3
    path = os.path.join(OUT, "roughness_calibration_md.csv")
    for seed in args.bed_seed:
        for layer in args.layer:
            for jit in args.jitter_mm:
                bed = beds.generate(length, 0.02, r, r, 0.8, seed, height_jitter=jit * 1e-3,
                                    second_layer_fraction=layer)
                base = dict(bed="md", r_min_mm=0.5, r_max_mm=0.5, height_jitter_mm=jit,
                            second_layer_fraction=layer, bed_seed=seed, length_cm=args.length_cm,
                            sheet_drop_mm=sheet_drop(bed) * 1e3)
                print(f"# md jitter {jit} mm, layer {layer}, seed {seed}: {bed.sizes['grain']} grains", flush=True)
                rows = []
                for D, th, V_i in MD_POINTS:
                    row, _ = measure(bed, D, th, V_i, args.balls, point_seed(D, th, V_i), params)
                    row.update(base, D_mm=D * 1e3, theta_deg=th, Xi_cm=launch.runup_from_speed(V_i, th) * 100,
                               V_i_cm_s=V_i * 100)
                    rows.append(row)
                    print(f"  V_i {V_i * 100:4.0f} cm/s: trapped {row['n_trapped']:3d}/{args.balls} "
                          f"mean L {fmt(row['mean_L_trapped_cm'])} cm air {row['airborne_fraction']:.3f} "
                          f"(trapped {fmt(row['airborne_fraction_trapped'])}) coll {row['n_collisions_mean']:.0f} "
                          f"({row['wall_s']:.1f} s)", flush=True)
                v2 = np.array([r_["V_i_cm_s"] ** 2 for r_ in rows])
                mL = np.array([r_["mean_L_trapped_cm"] for r_ in rows])
                use = np.isfinite(mL)
                if use.sum() >= 3:
                    slope, icpt = np.polyfit(v2[use], mL[use], 1)
                    rr = np.corrcoef(v2[use], mL[use])[0, 1] ** 2
                    print(f"  => mean L = {slope:.4g} cm/(cm/s)² · V_i² + {icpt:.3g} cm, R² {rr:.3f} "
                          f"(K_eff = 1/(2 slope) = {1 / (2 * slope) / 100:.3g} m/s²)", flush=True)
                append_rows(path, rows, FIELDS)
                if args.traces:
                    jumps_then_rolling(bed, params, args.traces)


def jumps_then_rolling(bed, params, n):
    """The paper's Sec. V picture from traces: most of L in long early jumps, then small bounces/rolling.

    Per ball: the longest flight (in D), the share of L flown in flights longer than R, the share of L
    covered before small_bounce_time (the end of the last flight >= R) and the speed then (paper: ~7 cm/s).
    """
    rng = np.random.default_rng(5)
    for D, th, V_i in MD_POINTS[1:]:
        out = []
        for y in rng.uniform(0.0, float(bed.attrs["width"]), n):
            p0, v0, w0 = dem3d.launch_state(bed, D, V_i, y, params, th)
            tr = dem3d.trace(bed, D, th, p0, v0, w0, params, sample_dt=1e-3)
            L = tr.attrs["stop_distance"]
            fl = tr["flight_length"].values
            tsb = tr.attrs["small_bounce_time"]
            x_sb = float(tr["x"].interp(time=tsb)) if np.isfinite(tsb) else np.nan
            v_sb = float(np.hypot(tr["vx"].interp(time=tsb), tr["vz"].interp(time=tsb))) if np.isfinite(tsb) else np.nan
            out.append((tr.attrs["status_name"], L, fl.max() / D if fl.size else 0.0,
                        fl[fl >= D / 2].sum() / L if L > 0 else np.nan, x_sb / L if L > 0 else np.nan, v_sb))
        print(f"  trace V_i {V_i * 100:.0f} cm/s: " + "; ".join(
            f"{st} L {L * 100:.1f} cm, longest flight {mf:.1f} D, flown in flights >= R {fr:.2f}, "
            f"L covered before small bounces {xs:.2f}, speed then {vs * 100:.1f} cm/s"
            for st, L, mf, fr, xs, vs in out), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bed", choices=("sand", "md"))
    ap.add_argument("--jitter-mm", type=float, nargs="+", default=None)
    ap.add_argument("--layer", type=float, nargs="+", default=[0.0])
    ap.add_argument("--radii-mm", type=float, nargs=2, default=[0.20, 0.25])
    ap.add_argument("--bed-seed", type=int, nargs="+", default=None)
    ap.add_argument("--balls", type=int, default=None)
    ap.add_argument("--length-cm", type=float, default=None)
    ap.add_argument("--traces", type=int, default=0, help="md only: traced balls per V_i for the jump picture")
    args = ap.parse_args()
    numba.set_num_threads(1)
    os.makedirs(OUT, exist_ok=True)
    if args.bed == "sand":
        args.jitter_mm = args.jitter_mm or [0.0, 0.05, 0.1, 0.15, 0.2]
        args.bed_seed = args.bed_seed or [1]
        args.balls = args.balls or 100
        args.length_cm = args.length_cm or 30.0
        sand(args)
    else:
        args.jitter_mm = args.jitter_mm or [0.0, 0.05, 0.1, 0.2]
        args.bed_seed = args.bed_seed or [2]
        args.balls = args.balls or 30
        args.length_cm = args.length_cm or 50.0
        md(args)


if __name__ == "__main__":
    main()
