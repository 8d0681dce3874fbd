"""The scorecard: every number and claim of the paper beside ours, with a stated tolerance and a verdict.

Public: TOLERANCES, PAPER_A_NOTE, build.
Tolerances are fixed here, before any result is seen, and are never tuned to a result. A row is
"pass" or "fail" against its tolerance, "not run" when the figure's fit (or the point) is missing,
"input" for a setting we choose rather than measure, and "n/a" where the paper contradicts itself.
Values are shown in the paper's units (mm, cm, cm/s, degree).
"""
import json
import math

import numpy as np

from .launch import runup_from_speed

TOLERANCES = {
    "alpha_rel": 0.30,            # α (cm⁻¹) of Fig. 1, relative
    "tail_pvalue_min": 0.01,      # an exponential tail is rejected below this LR-test p-value
    "peak_over_D": (0.5, 2.0),    # "distributions peak at L of the order of D": L0/D in this range
    "theta_deg": 0.5,             # θ_T and θ_AB, absolute (degree)
    "branch_slack_deg": 0.5,      # linear below 4°, exponential above 5°: split in [4 − s, 5 + s]
    "exponent_abs": 0.5,          # L* ∝ |θ − θ_T|^−p with p = 1
    "theta_T_spread_deg": 0.5,    # θ_T at the two launch speeds of Fig. 5 may differ by this
    "V_i_rel": 0.20,              # the launch speeds 5 and 45 cm/s of Fig. 5
    "narrow_cv_max": 0.5,         # "dispersion very small": std/mean of L at 2° at most this
    "linear_from_rel": 0.5,       # the X_i where L̃ turns linear in V_i² (Fig. 7), relative
    "K_rel": 0.30,                # Table I K, relative
    "V_l_rel": 0.30,              # Table I V_l, relative
    "V_min_zero_cm_s": 1.0,       # "V_min consistent with zero": |V_min| below this, or 0 in the CI
    "threshold_abs_cm_s": 2.0,    # trapping speed threshold (3 and 6.5 cm/s), absolute
    "travel_rel": 0.5,            # "travel about 15 cm before trapping", relative
    "D_match_mm": 0.05,           # a fitted D stands for the paper's D when this close
    "D_near_mm": 0.5,             # looser, for the D = 6 mm video claims, matched to our nearest D (6.3 mm)
    "theta_match_deg": 0.1,       # a fitted θ stands for the paper's θ when this close
    "rolling_onset_abs_cm_s": 3.5,  # rolling onset ~7 cm/s (Sec. V), absolute
    "onset_spread_cm_s": 3.0,     # the onset speed is independent of V_i: max − min at most this
    "jump_ratio_min": 2.0,        # long jumps first: mean early jump / mean late jump at least this
}

PAPER_A_NOTE = (
    "The paper's a = 0.03 s⁻¹ (Sec. IV.B) contradicts its own distances: below V_l the model's "
    "viscous travel is (V_l − V_min)/a, which for D = 10.3 mm (V_l = 20.7 cm/s, V_min ≈ 0) is "
    "≈ 690 cm, whereas its balls travel ~15 cm before trapping. Its 'maximum viscous deceleration "
    "0.6 cm/s²' is the same a times V_l. We fit a rather than copy it; the rows that rest on it are "
    "marked n/a or carry this note."
)


def _f(x):
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x


def _index(coord, value, tol):
    if value is None:
        return 0
    d = np.abs(np.asarray(coord, dtype=np.float64) - value)
    i = int(np.argmin(d))
    return i if d[i] <= tol else None


def _at(ds, var, D_mm=None, theta=None, Xi_cm=None, D_tol_mm=None):
    """ds[var] at the nearest matching point (SI value), or None if the fit or the point is missing.

    An unspecified dim takes its first entry (the smallest, e.g. the smallest X_i)."""
    if ds is None or var not in ds:
        return None
    da = ds[var]
    D_tol = TOLERANCES["D_match_mm"] if D_tol_mm is None else D_tol_mm
    want = {"D": (None if D_mm is None else D_mm * 1e-3, D_tol * 1e-3),
            "theta": (theta, TOLERANCES["theta_match_deg"]),
            "Xi": (None if Xi_cm is None else Xi_cm * 1e-2, 0.05 * (Xi_cm or 0) * 1e-2 + 1e-6)}
    sel = {}
    for dim in da.dims:
        value, tol = want.get(dim, (None, 0))
        i = _index(ds[dim].values, value, tol)
        if i is None:
            return None
        sel[dim] = i
    return float(da.isel(sel).values)


def _row(rid, fig, claim, paper, ours, units, tolerance, ok=None, ci=None, note="", status=None):
    if status is None:
        if ours is None:
            status = "not run"
        elif isinstance(ours, float) and not math.isfinite(ours):
            status, note = "fail", (note + "; " if note else "") + "no value (NaN) from the fit"
        else:
            status = "pass" if ok else "fail"
    if ci is not None and not all(c is not None and math.isfinite(c) for c in ci):
        ci = None
    return {"id": rid, "figure": fig, "claim": claim, "paper": paper, "ours": ours, "ci": ci,
            "units": units, "tolerance": tolerance, "status": status, "note": note}


def _scaled(x, k):
    return None if x is None else x * k


def _ci_at(ds, var, k, **where):
    if ds is None:
        return None
    lo, hi = _at(ds, var + "_ci_low", **where), _at(ds, var + "_ci_high", **where)
    return None if lo is None or hi is None else (lo * k, hi * k)


def _rel_ok(ours, paper, rel):
    return ours is not None and math.isfinite(ours) and abs(ours - paper) <= rel * abs(paper)


def _abs_ok(ours, paper, tol):
    return ours is not None and math.isfinite(ours) and abs(ours - paper) <= tol


# ---------------------------------------------------------------- rows by figure
def _fig01(fits, pv):
    ds, rows, h = fits.get("fig01"), [], pv["histograms"]
    D = float(h["D_mm"])
    for entry in h["alpha_per_cm"]:
        th = float(entry["theta_deg"])
        p = _at(ds, "tail_pvalue", D_mm=D, theta=th)
        rows.append(_row(f"fig01.exponential_tail.theta{th:g}", "fig01",
                         f"the tail of L is exponential (D = {D:g} mm, θ = {th:g}°)", "exponential",
                         p, "LR-test p vs Weibull", f"p ≥ {TOLERANCES['tail_pvalue_min']}",
                         ok=p is not None and p >= TOLERANCES["tail_pvalue_min"]))
        a = _scaled(_at(ds, "alpha", D_mm=D, theta=th), 1e-2)
        rows.append(_row(f"fig01.alpha.theta{th:g}", "fig01", f"α (D = {D:g} mm, θ = {th:g}°)",
                         float(entry["value"]), a, "cm⁻¹", f"±{TOLERANCES['alpha_rel']:.0%}",
                         ok=_rel_ok(a, float(entry["value"]), TOLERANCES["alpha_rel"]),
                         ci=_ci_at(ds, "alpha", 1e-2, D_mm=D, theta=th), note=entry.get("note", "")))
    lo, hi = TOLERANCES["peak_over_D"]
    auto = ds is not None and "'L0': 'auto'" in str(ds.attrs.get("fit_settings", ""))
    for entry in h["alpha_per_cm"]:
        th = float(entry["theta_deg"])
        L0 = _scaled(_at(ds, "L0", D_mm=D, theta=th), 1e3)
        ratio = None if L0 is None else L0 / D
        if ds is not None and not auto:
            rows.append(_row(f"fig01.peak.theta{th:g}", "fig01", "the distribution peaks at L ≈ D",
                             "about D", None, "L_peak / D", f"in [{lo}, {hi}]", status="not run",
                             note="L0 was set, not located at the peak (settings L0 ≠ 'auto')"))
            continue
        rows.append(_row(f"fig01.peak.theta{th:g}", "fig01", f"the distribution peaks at L ≈ D (θ = {th:g}°)",
                         "about D", ratio, "L_peak / D", f"in [{lo}, {hi}]",
                         ok=ratio is not None and lo <= ratio <= hi, note="L_peak is the KDE mode (L0='auto')"))
    return rows


def _theta_T_row(rid, fig, claim, ds, D, paper, Xi_cm=None, note=""):
    t = _at(ds, "theta_T", D_mm=D, Xi_cm=Xi_cm)
    return _row(rid, fig, claim, paper, t, "degree", f"±{TOLERANCES['theta_deg']}°",
                ok=paper is not None and _abs_ok(t, paper, TOLERANCES["theta_deg"]), ci=_ci_at(ds, "theta_T", 1.0, D_mm=D, Xi_cm=Xi_cm),
                note=note)


def _fig02(fits, pv):
    ds, tr, rows = fits.get("fig02"), pv["transition"], []
    for entry in tr["theta_T_deg"]:
        D = float(entry["D_mm"])
        rows.append(_theta_T_row(f"fig02.theta_T.D{D:g}", "fig02",
                                 f"θ_T where α falls linearly to zero (D = {D:g} mm)", ds, D, float(entry["value"])))
    D = float(tr["theta_T_deg"][0]["D_mm"])
    s = TOLERANCES["branch_slack_deg"]
    lin, exp_ = float(tr["alpha_linear_below_deg"]["value"]), float(tr["alpha_exponential_above_deg"]["value"])
    br = _at(ds, "branch_theta", D_mm=D)
    ap = _at(ds, "alpha_a_prime", D_mm=D)
    rows.append(_row("fig02.linear_below", "fig02", f"α linear in sin θ (falling) below {lin:g}° (D = {D:g} mm)",
                     lin, br, "degree (split)", f"split ≥ {lin - s:g}° and a′ > 0",
                     ok=br is not None and br >= lin - s and ap is not None and ap > 0,
                     note="ours is the split chosen by the data (midpoint between branches)"))
    n_high = _at(ds, "alpha_n_high", D_mm=D)
    a_exp = _at(ds, "alpha_a_exp", D_mm=D)
    rows.append(_row("fig02.exponential_above", "fig02",
                     f"α = exp(−a D³ sin²θ) above {exp_:g}° (D = {D:g} mm)", exp_, br, "degree (split)",
                     f"split ≤ {exp_ + s:g}°, ≥ 2 angles on the branch, a > 0",
                     ok=br is not None and br <= exp_ + s and (n_high or 0) >= 2 and (a_exp or 0) > 0,
                     note="" if a_exp is None or not math.isfinite(a_exp) else f"a = {a_exp:.3g} m⁻³",
                     status="not run" if ds is None else None))
    return rows


def _fig03(fits, pv):
    ds = fits.get("fig03")
    t = _at(ds, "theta_T")
    return [_row("fig03.same_form", "fig03", "the 2D stochastic model gives α(θ) of the same form",
                 "linear fall to θ_T", t, "degree (θ_T)", "a θ_T exists (a′ > 0, zero crossing)",
                 ok=t is not None and math.isfinite(t), ci=_ci_at(ds, "theta_T", 1.0),
                 note="values differ from the experiment's in the paper too")]


def _fig04(fits, pv):
    ds, tr, rows = fits.get("fig04"), pv["transition"], []
    for entry in tr["theta_AB_deg"]:
        D = float(entry["D_mm"])
        rows.append(_theta_T_row(f"fig04.theta_AB.D{D:g}", "fig04", f"A–B transition angle (D = {D:g} mm)",
                                 ds, D, float(entry["value"]), note="ours: θ_T of α(θ), where L* diverges"))
    p_paper = float(tr["L_star_exponent"]["value"])
    Ds = [] if ds is None else [float(d) * 1e3 for d in ds["D"].values]
    for D in Ds or [float(e["D_mm"]) for e in tr["theta_AB_deg"]]:
        p = _at(ds, "L_star_exponent", D_mm=D)
        rows.append(_row(f"fig04.L_star_exponent.D{D:g}", "fig04", f"L* ∝ 1/|θ − θ_T| (D = {D:g} mm)",
                         p_paper, p, "exponent", f"±{TOLERANCES['exponent_abs']}",
                         ok=_abs_ok(p, p_paper, TOLERANCES["exponent_abs"]),
                         ci=_ci_at(ds, "L_star_exponent", 1.0, D_mm=D)))
    return rows


def _fig05(fits, pv):
    ds, spec = fits.get("fig05"), pv["transition"]["theta_T_independent_of_Vi"]
    D = float(spec["D_mm"])
    rows, thetas = [], []
    paper_T = next((float(e["value"]) for e in pv["transition"]["theta_AB_deg"] if float(e["D_mm"]) == D), None)
    mid = 0.5 * (spec["theta_deg"]["min"] + spec["theta_deg"]["max"])
    for V_cm, Xi_cm in zip(spec["Vi_cm_s"], spec["Xi_cm"]):
        Xi_cm = float(Xi_cm)
        t = _at(ds, "theta_T", D_mm=D, Xi_cm=Xi_cm)
        thetas.append(t)
        rows.append(_theta_T_row(f"fig05.theta_T.Xi{Xi_cm:g}", "fig05",
                                 f"θ_T at V_i ≈ {V_cm} cm/s (D = {D:g} mm, X_i = {Xi_cm:g} cm)", ds, D, paper_T,
                                 Xi_cm=Xi_cm, note="paper value: θ_AB for this D (Sec. III)"))
        V = None
        if ds is not None and "V_i" in ds:
            it = int(np.argmin(np.abs(ds["theta"].values - mid)))
            V = _at(ds.isel(theta=[it]), "V_i", D_mm=D, Xi_cm=Xi_cm)
        V = _scaled(V, 1e2)
        rows.append(_row(f"fig05.V_i.Xi{Xi_cm:g}", "fig05", f"launch speed from X_i = {Xi_cm:g} cm (θ ≈ {mid:g}°)",
                         float(V_cm), V, "cm/s", f"±{TOLERANCES['V_i_rel']:.0%}",
                         ok=_rel_ok(V, float(V_cm), TOLERANCES["V_i_rel"])))
    if any(t is None for t in thetas):
        diff = None
    else:
        diff = abs(thetas[1] - thetas[0])
    rows.append(_row("fig05.theta_T_independent_of_Vi", "fig05", "θ_T does not depend on V_i",
                     0.0, diff, "degree (|Δθ_T|)", f"≤ {TOLERANCES['theta_T_spread_deg']}°",
                     ok=diff is not None and diff <= TOLERANCES["theta_T_spread_deg"]))
    return rows


def _fig06(fits, pv):
    ds, rows = fits.get("fig06"), []
    th = float(pv["energy"]["theta_deg"])
    D = 10.3
    cv, means, n_found = [], [], 0
    for Xi_cm in pv["energy"]["fantasmitas_Xi_cm"]:
        m, sd = _at(ds, "L_mean", D_mm=D, theta=th, Xi_cm=Xi_cm), _at(ds, "L_std", D_mm=D, theta=th, Xi_cm=Xi_cm)
        if m is None or sd is None:
            continue
        n_found += 1
        means.append(m)
        cv.append(sd / m if m > 0 else math.nan)
    ran = ds is not None and n_found > 0
    worst = float(np.nanmax(cv)) if ran and np.isfinite(cv).any() else (math.nan if ran else None)
    rows.append(_row("fig06.narrow", "fig06", f"distributions at {th:g}° are narrow (D = {D:g} mm)",
                     "very small dispersion", worst, "max std/mean over X_i",
                     f"≤ {TOLERANCES['narrow_cv_max']}", ok=worst is not None and worst <= TOLERANCES["narrow_cv_max"]))
    shift = None
    if ran:
        shift = float(np.min(np.diff(means)) * 1e2) if len(means) > 1 else math.nan
    rows.append(_row("fig06.shifting", "fig06", "their centres move to larger L as V_i grows",
                     "monotone increase", shift, "cm (smallest step in L̃)", "every step > 0",
                     ok=shift is not None and shift > 0, note=f"{n_found} of 4 X_i found" if ran else ""))
    return rows


def _linear_from_rows(fits, pv, key, fig):
    ds, rows = fits.get(key), []
    for entry in pv["energy"]["linear_L_vs_Xi_above_cm"]:
        D = float(entry["D_mm"])
        V = _at(ds, "K_linear_from", D_mm=D)
        th = None if ds is None else float(ds["phenom_theta"].values) if "phenom_theta" in ds else 2.0
        Xi = None if V is None else (runup_from_speed(V, th) * 1e2 if math.isfinite(V) else math.nan)
        rows.append(_row(f"{fig}.linear_from.D{D:g}", fig, f"L̃ linear in X_i (∝ V_i²) above X_i (D = {D:g} mm)",
                         float(entry["value"]), Xi, "cm", f"±{TOLERANCES['linear_from_rel']:.0%}",
                         ok=_rel_ok(Xi, float(entry["value"]), TOLERANCES["linear_from_rel"]),
                         note="ours: lowest X_i of the linear range chosen by the fit"))
    return rows


def _table1(fits, pv):
    ds, t1, rows = fits.get("fig08"), pv["table1"], []
    for entry in t1["rows"]:
        D = float(entry["D_mm"])
        K = _at(ds, "K", D_mm=D)
        rows.append(_row(f"table1.K.D{D:g}", "fig08", f"K (D = {D:g} mm)", float(entry["K_m_s2"]), K, "m/s²",
                         f"±{TOLERANCES['K_rel']:.0%}", ok=_rel_ok(K, float(entry["K_m_s2"]), TOLERANCES["K_rel"]),
                         ci=_ci_at(ds, "K", 1.0, D_mm=D)))
        Vl = _scaled(_at(ds, "V_l", D_mm=D), 1e2)
        rows.append(_row(f"table1.V_l.D{D:g}", "fig08", f"V_l (D = {D:g} mm)", float(entry["V_l_cm_s"]), Vl,
                         "cm/s", f"±{TOLERANCES['V_l_rel']:.0%}",
                         ok=_rel_ok(Vl, float(entry["V_l_cm_s"]), TOLERANCES["V_l_rel"]),
                         ci=_ci_at(ds, "V_l", 1e2, D_mm=D)))
    Dmax = max(float(e["D_mm"]) for e in t1["rows"])
    a = _at(ds, "a", D_mm=Dmax)
    rows.append(_row("table1.a", "fig08", f"viscous coefficient a (D = {Dmax:g} mm)", float(t1["a_per_s"]["value"]),
                     a, "s⁻¹", "none: paper inconsistent", ci=_ci_at(ds, "a", 1.0, D_mm=Dmax),
                     status="not run" if a is None else "n/a", note=PAPER_A_NOTE))
    vmin = _scaled(_at(ds, "V_min", D_mm=Dmax), 1e2)
    ci = _ci_at(ds, "V_min", 1e2, D_mm=Dmax)
    zero = vmin is not None and (abs(vmin) <= TOLERANCES["V_min_zero_cm_s"] or (ci is not None and ci[0] <= 0 <= ci[1]))
    rows.append(_row("table1.V_min", "fig08", f"V_min consistent with zero (D = {Dmax:g} mm)", 0.0, vmin, "cm/s",
                     f"|V_min| ≤ {TOLERANCES['V_min_zero_cm_s']} cm/s or 0 in the CI", ok=zero, ci=ci))
    Vl = _at(ds, "V_l", D_mm=Dmax)
    decel = None if a is None or Vl is None else a * Vl * 1e2
    paper_decel = float(t1["max_viscous_deceleration_cm_s2"]["value"])
    rows.append(_row("table1.max_viscous_deceleration", "fig08", f"maximum viscous deceleration a V_l (D = {Dmax:g} mm)",
                     paper_decel, decel, "cm/s²", "none: paper inconsistent",
                     status="not run" if decel is None else "n/a",
                     note="the paper's value is its inconsistent a times V_l (see table1.a)"))
    ex = t1["example"]
    K = _scaled(_at(ds, "K", D_mm=float(ex["D_mm"])), 1e2)
    rows.append(_row("table1.example.deceleration", "fig08",
                     f"constant deceleration at V > V_l (D = {ex['D_mm']} mm, V_0 = {ex['V0_cm_s']} cm/s)",
                     float(ex["constant_deceleration_cm_s2"]), K, "cm/s²", f"±{TOLERANCES['K_rel']:.0%}",
                     ok=_rel_ok(K, float(ex["constant_deceleration_cm_s2"]), TOLERANCES["K_rel"]),
                     ci=_ci_at(ds, "K", 1e2, D_mm=float(ex["D_mm"]))))
    Vl = _scaled(_at(ds, "V_l", D_mm=float(ex["D_mm"])), 1e2)
    rows.append(_row("table1.example.until", "fig08", f"the friction turns viscous at V_l (D = {ex['D_mm']} mm)",
                     float(ex["until_cm_s"]), Vl, "cm/s", f"±{TOLERANCES['V_l_rel']:.0%}",
                     ok=_rel_ok(Vl, float(ex["until_cm_s"]), TOLERANCES["V_l_rel"]),
                     ci=_ci_at(ds, "V_l", 1e2, D_mm=float(ex["D_mm"]))))
    return rows


def _energy(fits, pv):
    en, rows = pv["energy"], []
    near = TOLERANCES["D_near_mm"]
    for entry in en["trapping_speed_threshold_cm_s"]:
        D, th = float(entry["D_mm"]), float(entry["theta_deg"])
        ds = next((d for d in fits.values() if d is not None and "phenom_theta" in d
                   and abs(float(d["phenom_theta"].values) - th) <= TOLERANCES["theta_match_deg"]
                   and _at(d, "V_min", D_mm=D, D_tol_mm=near) is not None), None)
        v = _scaled(_at(ds, "V_min", D_mm=D, D_tol_mm=near), 1e2)
        D_ours = None if ds is None else float(ds["D"].values[_index(ds["D"].values, D * 1e-3, near * 1e-3)]) * 1e3
        rows.append(_row(f"energy.threshold.D{D:g}.theta{th:g}", "fig08",
                         f"no trapping above a speed threshold (D = {D:g} mm, θ = {th:g}°)", float(entry["value"]),
                         v, "cm/s", f"±{TOLERANCES['threshold_abs_cm_s']} cm/s",
                         ok=_abs_ok(v, float(entry["value"]), TOLERANCES["threshold_abs_cm_s"]),
                         ci=_ci_at(ds, "V_min", 1e2, D_mm=D, D_tol_mm=near),
                         note="ours: the model's V_min" + ("" if D_ours is None else f" at D = {D_ours:g} mm")
                         + "; the paper's is a video measurement"))
    tr = en["travel_before_trapping_cm"]
    ds = fits.get("fig08")
    travel = None
    if ds is not None and "L_mean" in ds:
        iD = _index(ds["D"].values, float(tr["D_mm"]) * 1e-3, near * 1e-3)
        it = int(np.argmin(np.abs(ds["theta"].values - float(en["theta_deg"]))))
        if iD is not None:
            travel = float(np.nanmedian(ds["L_mean"].values[iD, it])) * 1e2
    rows.append(_row("energy.travel_before_trapping", "fig08", f"balls travel about 15 cm before trapping "
                     f"(D = {tr['D_mm']} mm, 0.5 ≤ X_i ≤ 18.5 cm)", float(tr["value"]), travel, "cm (median L̃)",
                     f"±{TOLERANCES['travel_rel']:.0%}", ok=_rel_ok(travel, float(tr["value"]), TOLERANCES["travel_rel"])))
    return rows


def _fig09(fits, pv):
    ds = fits.get("fig09")
    K = _at(ds, "K")
    V0 = _at(ds, "K_linear_from")
    n_lin = None
    if ds is not None and V0 is not None and math.isfinite(V0):
        n_lin = int(np.sum(ds["V_i"].values[0, 0] >= V0 - 1e-12))
    return [_row("fig09.linear_at_high_energy", "fig09", "MD: L̃ linear in the kinetic energy at high speeds",
                 "linear region", K, "m/s² (K of the linear part)", "K > 0 on ≥ 3 speeds",
                 ok=K is not None and K > 0 and (n_lin or 0) >= 3, ci=_ci_at(ds, "K", 1.0),
                 note="" if n_lin is None else f"{n_lin} speeds on the linear part")]


def _trace_numbers(traces):
    out = []
    for tr in traces:
        t = np.asarray(tr["time"].values, dtype=np.float64)
        vx = np.asarray(tr["vx"].values, dtype=np.float64)
        t_sb = _f(tr.attrs.get("small_bounce_time"))
        onset = float(np.interp(t_sb, t, vx)) if t_sb is not None and math.isfinite(t_sb) else math.nan
        v0 = _f(tr.attrs.get("V_i", tr.attrs.get("v_i", vx[0] if vx.size else math.nan)))
        jumps = np.diff(np.asarray(tr["collision_x"].values, dtype=np.float64)) if "collision_x" in tr else np.array([])
        jumps = jumps[np.isfinite(jumps) & (jumps > 0)]
        if jumps.size >= 4:
            q = max(1, jumps.size // 4)
            ratio = float(np.mean(jumps[:q]) / np.mean(jumps[jumps.size // 2:]))
        else:
            ratio = math.nan
        out.append({"v0": v0, "onset": onset, "t_sb": t_sb if t_sb is not None else math.nan, "ratio": ratio})
    return out


def _traces(traces, pv):
    md = pv["md"]
    nums = _trace_numbers(traces or [])
    ran = bool(nums)
    onsets = np.array([n["onset"] for n in nums]) * 1e2
    rows = []
    mean_onset = float(np.nanmean(onsets)) if ran and np.isfinite(onsets).any() else (math.nan if ran else None)
    paper = float(md["rolling_onset_speed_cm_s"]["value"])
    rows.append(_row("traces.rolling_onset_speed", "fig12", "rolling (bounces < R) sets in near 7 cm/s",
                     paper, mean_onset, "cm/s (mean v_x at the onset)", f"±{TOLERANCES['rolling_onset_abs_cm_s']} cm/s",
                     ok=_abs_ok(mean_onset, paper, TOLERANCES["rolling_onset_abs_cm_s"]),
                     note=f"{len(nums)} traces" if ran else ""))
    spread = float(np.nanmax(onsets) - np.nanmin(onsets)) if ran and np.isfinite(onsets).sum() >= 2 else \
        (math.nan if ran else None)
    rows.append(_row("traces.threshold_independent_of_Vi", "fig12", "the trapping/rolling speed does not depend on V_i",
                     0.0, spread, "cm/s (max − min over V_i)", f"≤ {TOLERANCES['onset_spread_cm_s']} cm/s",
                     ok=spread is not None and spread <= TOLERANCES["onset_spread_cm_s"]))
    ratios = np.array([n["ratio"] for n in nums])
    worst = float(np.nanmin(ratios)) if ran and np.isfinite(ratios).any() else (math.nan if ran else None)
    rows.append(_row("traces.long_jumps_then_rolling", "fig10", "long jumps first, then short bounces and rolling",
                     "long jumps then rolling", worst, "mean early jump / mean late jump (min over traces)",
                     f"≥ {TOLERANCES['jump_ratio_min']}", ok=worst is not None and worst >= TOLERANCES["jump_ratio_min"],
                     note="early: first quarter of the collisions; late: second half"))
    order = None
    if ran and len(nums) >= 2:
        v0 = np.array([n["v0"] for n in nums])
        tsb = np.array([n["t_sb"] for n in nums])
        ok = np.isfinite(v0) & np.isfinite(tsb)
        if ok.sum() >= 2:
            order = float(np.corrcoef(np.argsort(np.argsort(v0[ok])), np.argsort(np.argsort(tsb[ok])))[0, 1])
        else:
            order = math.nan
    rows.append(_row("traces.onset_later_for_faster", "fig10", "the onset of rolling comes a bit later for faster balls",
                     "later", order, "rank correlation of onset time with V_i", "> 0",
                     ok=order is not None and order > 0))
    return rows


def _inputs(pv):
    rows = []
    for key, entry in pv.get("setup", {}).items():
        rows.append(_row(f"setup.{key}", "setup", key, _show(entry), "set in config", "", "—", status="input"))
    for key, path in (("histograms.D_mm", ("histograms", "D_mm")), ("histograms.Xi_mm", ("histograms", "Xi_mm")),
                      ("energy.theta_deg", ("energy", "theta_deg")),
                      ("energy.fantasmitas_Xi_cm", ("energy", "fantasmitas_Xi_cm")),
                      ("transition.theta_T_independent_of_Vi", ("transition", "theta_T_independent_of_Vi")),
                      ("table1.theta_deg", ("table1", "theta_deg")), ("md.D", ("md", "D")),
                      ("md.theta_deg", ("md", "theta_deg")), ("md.start_speeds_cm_s", ("md", "start_speeds_cm_s"))):
        v = pv.get(path[0], {}).get(path[1])
        if v is not None:
            rows.append(_row(key, "setup", f"grid: {key}", _show(v), "set in config", "", "—", status="input"))
    return rows


def _show(entry):
    if isinstance(entry, dict):
        return ", ".join(f"{k}: {v}" for k, v in entry.items() if k not in ("where", "note")) or str(entry)
    return str(entry)


def _fmt(x):
    if x is None:
        return "—"
    if isinstance(x, float):
        return "NaN" if not math.isfinite(x) else f"{x:.3g}"
    return str(x)


def _jsonable(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (np.floating, np.integer)):
        return _jsonable(x.item())
    return x


def build(fits, traces, paper_values):
    """The scorecard as (markdown, record); record is JSON-serialisable (NaN → null).

    fits: {"fig01": fit Dataset, ...} for fig01–fig09 (a missing key makes its rows "not run").
    traces: a list of trace Datasets (dims time, collision; attr small_bounce_time), possibly empty.
    paper_values: the parsed config/paper_values.yaml.
    """
    fits = {k: v for k, v in (fits or {}).items() if v is not None}
    pv = paper_values
    rows = (_fig01(fits, pv) + _fig02(fits, pv) + _fig03(fits, pv) + _fig04(fits, pv) + _fig05(fits, pv)
            + _fig06(fits, pv) + _linear_from_rows(fits, pv, "fig07", "fig07") + _table1(fits, pv)
            + _energy(fits, pv) + _fig09(fits, pv) + _traces(traces, pv) + _inputs(pv))
    summary = {}
    for r in rows:
        summary[r["status"]] = summary.get(r["status"], 0) + 1
    record = _jsonable({"rows": rows, "tolerances": {k: list(v) if isinstance(v, tuple) else v
                                                     for k, v in TOLERANCES.items()},
                        "paper_inconsistency": PAPER_A_NOTE, "summary": summary,
                        "fits": sorted(fits), "n_traces": len(traces or [])})
    json.dumps(record)  # fail here, not in the writer, if something is not serialisable

    md = ["# Scorecard: Henrique et al., PRE 57, 4743 (1998), against this reproduction", "",
          "Each row: the paper's value, ours (95% CI in brackets), the tolerance fixed in "
          "`incline.scorecard.TOLERANCES` before any result was seen, and the verdict.", "",
          "Summary: " + ", ".join(f"{v} {k}" for k, v in sorted(summary.items())), "",
          "**The paper's a.** " + PAPER_A_NOTE, "",
          "| id | claim | paper | ours [95% CI] | units | tolerance | status | note |",
          "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ours = _fmt(r["ours"])
        if r["ci"] is not None:
            ours += f" [{_fmt(r['ci'][0])}, {_fmt(r['ci'][1])}]"
        note = r["note"].replace("|", "/").replace("\n", " ")
        md.append(f"| {r['id']} | {r['claim']} | {_fmt(r['paper'])} | {ours} | {r['units']} | "
                  f"{r['tolerance']} | {r['status']} | {note} |")
    md.append("")
    return "\n".join(md), record
