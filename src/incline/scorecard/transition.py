"""Claims of paper Sec. III and IV.A (Figs. 1–5): exponential tails, α(θ), θ_T, θ_AB, L*, V_i independence.

Public: fig01, fig02, fig03, fig04, fig05; each takes the fits by figure id and the paper's values and
returns its rows.
"""
import math

import numpy as np

from .rows import abs_ok, at, ci_at, rel_ok, row, scaled
from .tolerances import THETA_AB_BRACKET, TOLERANCES


def fig01(fits, pv):
    ds, rows, h = fits.get("fig01"), [], pv["histograms"]
    D = float(h["D_mm"])
    for entry in h["alpha_per_cm"]:
        th = float(entry["theta_deg"])
        p = at(ds, "tail_pvalue", D_mm=D, theta=th)
        rows.append(row(f"fig01.exponential_tail.theta{th:g}", "fig01",
                        f"the tail of L is exponential (D = {D:g} mm, θ = {th:g}°)", "exponential",
                        p, "LR-test p vs Weibull", f"p ≥ {TOLERANCES['tail_pvalue_min']}",
                        ok=p is not None and p >= TOLERANCES["tail_pvalue_min"]))
        a = scaled(at(ds, "alpha", D_mm=D, theta=th), 1e-2)
        rows.append(row(f"fig01.alpha.theta{th:g}", "fig01", f"α (D = {D:g} mm, θ = {th:g}°)",
                        float(entry["value"]), a, "cm⁻¹", f"±{TOLERANCES['alpha_rel']:.0%}",
                        ok=rel_ok(a, float(entry["value"]), TOLERANCES["alpha_rel"]),
                        ci=ci_at(ds, "alpha", 1e-2, D_mm=D, theta=th), note=entry.get("note", "")))
    lo, hi = TOLERANCES["peak_over_D"]
    auto = ds is not None and "'L0': 'auto'" in str(ds.attrs.get("fit_settings", ""))
    for entry in h["alpha_per_cm"]:
        th = float(entry["theta_deg"])
        L0 = scaled(at(ds, "L0", D_mm=D, theta=th), 1e3)
        ratio = None if L0 is None else L0 / D
        if ds is not None and not auto:
            rows.append(row(f"fig01.peak.theta{th:g}", "fig01", "the distribution peaks at L ≈ D",
                            "about D", None, "L_peak / D", f"in [{lo}, {hi}]", status="not run",
                            note="L0 was set, not located at the peak (settings L0 ≠ 'auto')"))
            continue
        rows.append(row(f"fig01.peak.theta{th:g}", "fig01", f"the distribution peaks at L ≈ D (θ = {th:g}°)",
                        "about D", ratio, "L_peak / D", f"in [{lo}, {hi}]",
                        ok=ratio is not None and lo <= ratio <= hi, note="L_peak is the KDE mode (L0='auto')"))
    return rows


def _theta_T_row(rid, fig, claim, ds, D, paper, Xi_cm=None, note=""):
    t = at(ds, "theta_T", D_mm=D, Xi_cm=Xi_cm)
    return row(rid, fig, claim, paper, t, "degree", f"±{TOLERANCES['theta_deg']}°",
               ok=paper is not None and abs_ok(t, paper, TOLERANCES["theta_deg"]),
               ci=ci_at(ds, "theta_T", 1.0, D_mm=D, Xi_cm=Xi_cm), note=note)


def fig02(fits, pv):
    ds, tr, rows = fits.get("fig02"), pv["transition"], []
    for entry in tr["theta_T_deg"]:
        D = float(entry["D_mm"])
        rows.append(_theta_T_row(f"fig02.theta_T.D{D:g}", "fig02",
                                 f"θ_T where α falls linearly to zero (D = {D:g} mm)", ds, D, float(entry["value"])))
    D = float(tr["theta_T_deg"][0]["D_mm"])
    s = TOLERANCES["branch_slack_deg"]
    lin, exp_ = float(tr["alpha_linear_below_deg"]["value"]), float(tr["alpha_exponential_above_deg"]["value"])
    br = at(ds, "branch_theta", D_mm=D)
    ap = at(ds, "alpha_a_prime", D_mm=D)
    rows.append(row("fig02.linear_below", "fig02", f"α linear in sin θ (falling) below {lin:g}° (D = {D:g} mm)",
                    lin, br, "degree (split)", f"split ≥ {lin - s:g}° and a′ > 0",
                    ok=br is not None and br >= lin - s and ap is not None and ap > 0,
                    note="ours is the split chosen by the data (midpoint between branches)"))
    n_high = at(ds, "alpha_n_high", D_mm=D)
    a_exp = at(ds, "alpha_a_exp", D_mm=D)
    rows.append(row("fig02.exponential_above", "fig02",
                    f"α = exp(−a D³ sin²θ) above {exp_:g}° (D = {D:g} mm)", exp_, br, "degree (split)",
                    f"split ≤ {exp_ + s:g}°, ≥ 2 angles on the branch, a > 0",
                    ok=br is not None and br <= exp_ + s and (n_high or 0) >= 2 and (a_exp or 0) > 0,
                    note="" if a_exp is None or not math.isfinite(a_exp) else f"a = {a_exp:.3g} m⁻³",
                    status="not run" if ds is None else None))
    return rows


def fig03(fits, pv):
    ds = fits.get("fig03")
    t = at(ds, "theta_T")
    return [row("fig03.same_form", "fig03", "the 2D stochastic model gives α(θ) of the same form",
                "linear fall to θ_T", t, "degree (θ_T)", "a θ_T exists (a′ > 0, zero crossing)",
                ok=t is not None and math.isfinite(t), ci=ci_at(ds, "theta_T", 1.0),
                note="values differ from the experiment's in the paper too")]


def _trapped_fraction(fits, D_mm, theta):
    """(n_trapped / n, n, figure) at (D, θ) and the smallest X_i, from the first fit that has the point."""
    for fig in ("fig04", "fig06", "fig07", "fig08"):
        n = at(fits.get(fig), "n", D_mm=D_mm, theta=theta)
        k = at(fits.get(fig), "n_trapped", D_mm=D_mm, theta=theta)
        if n and k is not None:
            return k / n, int(n), fig
    return None, 0, None


def _bracket(fits):
    """θ_AB(10.3 mm) as the calibration protocol states it: trapped at its lower angle, moving at its upper."""
    D = THETA_AB_BRACKET["D_mm"]
    rows = []
    for kind, th in (("trapped", THETA_AB_BRACKET["trapped_deg"]), ("moving", THETA_AB_BRACKET["moving_deg"])):
        frac, n, fig = _trapped_fraction(fits, D, th)
        if kind == "trapped":
            tol, ok = f"≥ {TOLERANCES['trapped_min']}", frac is not None and frac >= TOLERANCES["trapped_min"]
            claim, paper = f"balls are trapped below θ_AB (D = {D:g} mm, θ = {th:g}°)", "trapped"
        else:
            tol = f"≤ {TOLERANCES['moving_trapped_max']}"
            ok = frac is not None and frac <= TOLERANCES["moving_trapped_max"]
            claim, paper = f"balls keep moving above θ_AB (D = {D:g} mm, θ = {th:g}°)", "moving"
        rows.append(row(f"fig04.{kind}.D{D:g}.theta{th:g}", "fig04", claim, paper, frac,
                        "trapped fraction", tol, ok=ok,
                        note="" if fig is None else f"{n} balls of {fig}'s campaign at its smallest X_i"))
    return rows


def fig04(fits, pv):
    ds, tr, rows = fits.get("fig04"), pv["transition"], []
    for entry in tr["theta_AB_deg"]:
        D, paper = float(entry["D_mm"]), float(entry["value"])
        t = at(ds, "theta_AB", D_mm=D)
        rows.append(row(f"fig04.theta_AB.D{D:g}", "fig04", f"A–B transition angle (D = {D:g} mm)", paper, t,
                        "degree", f"±{TOLERANCES['theta_deg']}°", ok=abs_ok(t, paper, TOLERANCES["theta_deg"]),
                        ci=ci_at(ds, "theta_AB", 1.0, D_mm=D),
                        note="ours: where a fit of L* = A/(θ_AB − θ) diverges (Sec. III, Fig. 4)"))
    rows += _bracket(fits)
    p_paper = float(tr["L_star_exponent"]["value"])
    Ds = [] if ds is None else [float(d) * 1e3 for d in ds["D"].values]
    for D in Ds or [float(e["D_mm"]) for e in tr["theta_AB_deg"]]:
        p = at(ds, "L_star_exponent", D_mm=D)
        rows.append(row(f"fig04.L_star_exponent.D{D:g}", "fig04", f"L* ∝ 1/|θ − θ_T| (D = {D:g} mm)",
                        p_paper, p, "exponent", f"±{TOLERANCES['exponent_abs']}",
                        ok=abs_ok(p, p_paper, TOLERANCES["exponent_abs"]),
                        ci=ci_at(ds, "L_star_exponent", 1.0, D_mm=D)))
    return rows


def fig05(fits, pv):
    ds, spec = fits.get("fig05"), pv["transition"]["theta_T_independent_of_Vi"]
    D = float(spec["D_mm"])
    rows, thetas = [], []
    paper_T = next((float(e["value"]) for e in pv["transition"]["theta_AB_deg"] if float(e["D_mm"]) == D), None)
    mid = 0.5 * (spec["theta_deg"]["min"] + spec["theta_deg"]["max"])
    for V_cm, Xi_cm in zip(spec["Vi_cm_s"], spec["Xi_cm"], strict=True):
        Xi_cm = float(Xi_cm)
        t = at(ds, "theta_T", D_mm=D, Xi_cm=Xi_cm)
        thetas.append(t)
        rows.append(_theta_T_row(f"fig05.theta_T.Xi{Xi_cm:g}", "fig05",
                                 f"θ_T at V_i ≈ {V_cm} cm/s (D = {D:g} mm, X_i = {Xi_cm:g} cm)", ds, D, paper_T,
                                 Xi_cm=Xi_cm, note="paper value: θ_AB for this D (Sec. III)"))
        V = None
        if ds is not None and "V_i" in ds:
            it = int(np.argmin(np.abs(ds["theta"].values - mid)))
            V = at(ds.isel(theta=[it]), "V_i", D_mm=D, Xi_cm=Xi_cm)
        V = scaled(V, 1e2)
        rows.append(row(f"fig05.V_i.Xi{Xi_cm:g}", "fig05", f"launch speed from X_i = {Xi_cm:g} cm (θ ≈ {mid:g}°)",
                        float(V_cm), V, "cm/s", f"±{TOLERANCES['V_i_rel']:.0%}",
                        ok=rel_ok(V, float(V_cm), TOLERANCES["V_i_rel"])))
    diff = None if any(t is None for t in thetas) else abs(thetas[1] - thetas[0])
    rows.append(row("fig05.theta_T_independent_of_Vi", "fig05", "θ_T does not depend on V_i",
                    0.0, diff, "degree (|Δθ_T|)", f"≤ {TOLERANCES['theta_T_spread_deg']}°",
                    ok=diff is not None and diff <= TOLERANCES["theta_T_spread_deg"]))
    return rows
