"""Behaviour of the bds2d model over a θ sweep at D = 2 mm (a report, not a test).

Usage: python benchmarks/bds2d_behaviour.py [--balls N] [--length M] [--theta DEG ...] [--json PATH]

For each θ (sand line: r 0.20-0.25 mm, fraction 0.8; launch from X_i = 0.2 cm, as config's Fig. 3):
- the trapped / escaped fractions and the stopping distances L;
- an exponential tail above L0 (the 25% quantile of L): maximum likelihood with the escaped balls as
  right-censored at the line's end, α and its SE; a KS test of the trapped tail against the fitted
  exponential with a parametric-bootstrap p-value (the parameter is fitted, so the plain KS p-value
  would be too kind);
- α(θ): a linear fit α = b - a' sin θ over the low-θ branch, its zero crossing θ_T, and the tail;
- the steady-velocity regime: for escaped balls (traced until 8 escape, at most 80), the mean speed
  over [0.1, 0.5] and [0.5, 1] of the line; steady where they agree within 5%;
- the mean velocity vs sin θ there, and its independence from V_i.
"""
import argparse
import json
import math

import numba
import numpy as np
from scipy import stats

from incline import bds2d, launch, records

D = 2e-3
XI = 0.002


def tail_fit(L, censored, L_end, rng, n_boot=300):
    """MLE exponential tail above the 25% quantile, escaped balls censored at L_end."""
    allL = np.concatenate([L, np.full(censored, L_end)])
    L0 = float(np.quantile(allL, 0.25))
    x = L[L >= L0] - L0
    n_c = censored if L_end >= L0 else 0
    exposure = x.sum() + n_c * (L_end - L0)
    if x.size < 10 or exposure <= 0:
        return dict(L0=L0, alpha=float("nan"), alpha_se=float("nan"), n_tail=int(x.size), ks_D=float("nan"),
                    ks_p=float("nan"))
    alpha = x.size / exposure
    se = alpha / math.sqrt(x.size)
    # KS on the trapped tail, against the exponential truncated at the censoring point
    cap = L_end - L0
    def cdf(v, a):
        return (1 - np.exp(-a * v)) / (1 - np.exp(-a * cap))
    d_obs = stats.kstest(x, lambda v: cdf(v, alpha)).statistic
    n_tot = x.size + n_c
    d_boot = []
    for _ in range(n_boot):
        s = rng.exponential(1 / alpha, n_tot)
        xs = s[s < cap]
        nc = n_tot - xs.size
        if xs.size < 5:
            continue
        a = xs.size / (xs.sum() + nc * cap)
        d_boot.append(stats.kstest(xs, cdf, args=(a,)).statistic)
    p = float(np.mean(np.asarray(d_boot) >= d_obs)) if d_boot else float("nan")
    return dict(L0=L0, alpha=float(alpha), alpha_se=float(se), n_tail=int(x.size), ks_D=float(d_obs), ks_p=p)


def speeds(line, theta, V_i, n=8, seed=3, max_traced=80):
    """Mean speed over the line's first and second half, for up to n escaped balls (from traces)."""
    first, second = [], []
    half = 0.5 * line.length
    for b in range(max_traced):
        if len(first) >= n:
            break
        tr = bds2d.trace(line, D, theta, V_i, seed=seed, ball=b, max_records=2_000_000)
        if tr.attrs["status"] != records.ESCAPED:
            continue
        x, t = tr.x.values, tr.time.values
        t_half = np.interp(half, x, t) if np.all(np.diff(x) > -1e-3) else t[np.argmax(x >= half)]
        t_q = t[np.argmax(x >= 0.1 * line.length)]
        first.append((half - 0.1 * line.length) / (t_half - t_q))
        second.append(half / (tr.attrs["stop_time"] - t_half))
    return (float(np.mean(first)) if first else float("nan"), float(np.mean(second)) if second else float("nan"),
            len(first))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=2000)
    ap.add_argument("--length", type=float, default=0.5)
    ap.add_argument("--theta", type=float, nargs="*",
                    default=[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16, 18, 20])
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    if a.threads:
        numba.set_num_threads(a.threads)
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, a.length)
    rng = np.random.default_rng(0)
    rows = []
    print(f"D = 2 mm, sand line (r 0.20-0.25 mm, fraction 0.8, length {a.length} m), X_i = 0.2 cm, "
          f"{a.balls} balls per θ")
    print(f"{'θ':>5} {'V_i cm/s':>8} {'trapped':>8} {'L* mm':>7} {'L0 mm':>6} {'α 1/cm':>8} {'±':>6} "
          f"{'KS D':>6} {'KS p':>5} {'v_esc cm/s':>10}")
    for th in a.theta:
        V_i = launch.speed_from_runup(XI, th)
        ds = bds2d.run_batch(line, D, th, V_i, a.balls, 12345)
        st = ds.status.values
        L = ds.stop_distance.values[st == records.TRAPPED]
        n_esc = int((st == records.ESCAPED).sum())
        fit = tail_fit(L, n_esc, a.length, rng)
        allL = np.sort(np.concatenate([L, np.full(n_esc, np.inf)]))
        L_star = float(allL[allL.size // 2])
        v_esc = float(ds.mean_speed.values[st == records.ESCAPED].mean()) if n_esc else float("nan")
        row = dict(theta=th, V_i=V_i, trapped=float((st == records.TRAPPED).mean()),
                   n_error=int((st == records.ERROR).sum()), n_timeout=int((st == records.TIMEOUT).sum()),
                   L_star=L_star, v_escaped=v_esc, **fit)
        rows.append(row)
        print(f"{th:5.1f} {100 * V_i:8.2f} {row['trapped']:8.3f} {1e3 * L_star:7.2f} {1e3 * fit['L0']:6.2f} "
              f"{fit['alpha'] / 100:8.3f} {fit['alpha_se'] / 100:6.3f} {fit['ks_D']:6.3f} {fit['ks_p']:5.2f} "
              f"{100 * v_esc:10.2f}")
    # α(θ): linear branch from the smallest θ while α stays well measured, then the tail
    th = np.array([r["theta"] for r in rows])
    al = np.array([r["alpha"] for r in rows])
    ok = np.isfinite(al)
    s = np.sin(np.radians(th))
    best = None
    for k in range(3, ok.sum() - 1):
        idx = np.nonzero(ok)[0][:k]
        coef, res, *_ = np.polyfit(s[idx], al[idx], 1, full=True)
        resid = al[idx] - np.polyval(coef, s[idx])
        rel = float(np.sqrt(np.mean(resid**2)) / np.mean(al[idx]))
        if rel < 0.1:
            best = (k, coef, rel)
    print()
    if best:
        k, coef, rel = best
        theta_T = math.degrees(math.asin(min(1.0, -coef[1] / coef[0]))) if coef[0] < 0 else float("nan")
        print(f"linear branch α = b - a' sin θ over θ <= {th[ok][k - 1]:.1f}°: b = {coef[1] / 100:.2f} 1/cm, "
              f"a' = {-coef[0] / 100:.1f} 1/cm, rms {100 * rel:.1f}%, zero crossing θ_T = {theta_T:.2f}°")
        tail = al[ok][k:]
        pairs = zip(th[ok][k:], tail, strict=True)
        print("beyond it α(θ) [1/cm]:", ", ".join(f"{t:.0f}°: {v / 100:.3f}" for t, v in pairs))
    # steady velocity: escaped balls' speed over the two halves of the line
    print()
    print(f"{'θ':>5} {'v 1st half':>10} {'v 2nd half':>10} {'n':>3} {'ratio':>6}   (cm/s, escaped balls)")
    steady = []
    for r in rows:
        if r["trapped"] >= 0.999:
            continue
        v1, v2, n = speeds(line, r["theta"], r["V_i"])
        r.update(v_first_half=v1, v_second_half=v2, n_traced=n)
        ratio = v2 / v1 if n else float("nan")
        print(f"{r['theta']:5.1f} {100 * v1:10.2f} {100 * v2:10.2f} {n:3d} {ratio:6.3f}")
        if n >= 2 and abs(ratio - 1) < 0.05:
            steady.append((r["theta"], r["v_escaped"]))
    if steady:
        ts = np.array([t for t, _ in steady])
        vs = np.array([v for _, v in steady])
        print(f"\nsteady (halves within 5%, >= 2 escaped traces) from θ = {ts.min():.1f}°")
        if ts.size >= 2:
            c = np.polyfit(np.sin(np.radians(ts)), vs, 1)
            print(f"escaped balls' mean speed v = {100 * c[0]:.1f} sin θ + {100 * c[1]:.2f} cm/s over "
                  f"θ = {ts.min():.1f}-{ts.max():.1f}°; v / sin θ (cm/s): "
                  + ", ".join(f"{t:.1f}°: {100 * v / math.sin(math.radians(t)):.1f}" for t, v in steady))
        # independence from the launch speed
        t_mid = float(np.median(ts))
        vv = []
        for V_i in (0.02, 0.3):
            v1, v2, n = speeds(line, t_mid, V_i)
            vv.append(v2)
        print(f"at θ = {t_mid:.1f}°, second-half speed for V_i = 2 and 30 cm/s: "
              f"{100 * vv[0]:.2f}, {100 * vv[1]:.2f} cm/s")
    else:
        print("\nno θ of the sweep reached a steady velocity over the line")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
