"""Claims of paper Sec. IV (Figs. 6–9, Table I): narrow shifting distributions, L̃ linear in V_i², the
phenomenological model's K, V_l, a, V_min, the trapping speed threshold, the travel, and the MD's line.

Public: fig06, fig07, table1, thresholds, fig09; each takes the fits by figure id and the paper's values.
"""
import math

import numpy as np

from incline.launch import runup_from_speed

from .rows import abs_ok, at, ci_at, index, rel_ok, row, scaled
from .tolerances import PAPER_A_NOTE, TOLERANCES


def fig06(fits, pv):
    ds, rows = fits.get("fig06"), []
    th = float(pv["energy"]["theta_deg"])
    D = 10.3
    cv, means, n_found = [], [], 0
    for Xi_cm in pv["energy"]["fantasmitas_Xi_cm"]:
        m, sd = at(ds, "L_mean", D_mm=D, theta=th, Xi_cm=Xi_cm), at(ds, "L_std", D_mm=D, theta=th, Xi_cm=Xi_cm)
        if m is None or sd is None:
            continue
        n_found += 1
        means.append(m)
        cv.append(sd / m if m > 0 else math.nan)
    ran = ds is not None and n_found > 0
    worst = float(np.nanmax(cv)) if ran and np.isfinite(cv).any() else (math.nan if ran else None)
    rows.append(row("fig06.narrow", "fig06", f"distributions at {th:g}° are narrow (D = {D:g} mm)",
                    "very small dispersion", worst, "max std/mean over X_i",
                    f"≤ {TOLERANCES['narrow_cv_max']}", ok=worst is not None and worst <= TOLERANCES["narrow_cv_max"]))
    shift = None
    if ran:
        shift = float(np.min(np.diff(means)) * 1e2) if len(means) > 1 else math.nan
    rows.append(row("fig06.shifting", "fig06", "their centres move to larger L as V_i grows",
                    "monotone increase", shift, "cm (smallest step in L̃)", "every step > 0",
                    ok=shift is not None and shift > 0, note=f"{n_found} of 4 X_i found" if ran else ""))
    return rows


def fig07(fits, pv):
    ds, rows = fits.get("fig07"), []
    for entry in pv["energy"]["linear_L_vs_Xi_above_cm"]:
        D = float(entry["D_mm"])
        V = at(ds, "K_linear_from", D_mm=D)
        th = None if ds is None else float(ds["phenom_theta"].values) if "phenom_theta" in ds else 2.0
        Xi = None if V is None else (runup_from_speed(V, th) * 1e2 if math.isfinite(V) else math.nan)
        rows.append(row(f"fig07.linear_from.D{D:g}", "fig07", f"L̃ linear in X_i (∝ V_i²) above X_i (D = {D:g} mm)",
                        float(entry["value"]), Xi, "cm", f"±{TOLERANCES['linear_from_rel']:.0%}",
                        ok=rel_ok(Xi, float(entry["value"]), TOLERANCES["linear_from_rel"]),
                        note="ours: lowest X_i of the linear range chosen by the fit"))
    return rows


def table1(fits, pv):
    ds, t1, rows = fits.get("fig08"), pv["table1"], []
    for entry in t1["rows"]:
        D = float(entry["D_mm"])
        K = at(ds, "K", D_mm=D)
        rows.append(row(f"table1.K.D{D:g}", "fig08", f"K (D = {D:g} mm)", float(entry["K_m_s2"]), K, "m/s²",
                        f"±{TOLERANCES['K_rel']:.0%}", ok=rel_ok(K, float(entry["K_m_s2"]), TOLERANCES["K_rel"]),
                        ci=ci_at(ds, "K", 1.0, D_mm=D)))
        Vl = scaled(at(ds, "V_l", D_mm=D), 1e2)
        rows.append(row(f"table1.V_l.D{D:g}", "fig08", f"V_l (D = {D:g} mm)", float(entry["V_l_cm_s"]), Vl,
                        "cm/s", f"±{TOLERANCES['V_l_rel']:.0%}",
                        ok=rel_ok(Vl, float(entry["V_l_cm_s"]), TOLERANCES["V_l_rel"]),
                        ci=ci_at(ds, "V_l", 1e2, D_mm=D)))
    Dmax = max(float(e["D_mm"]) for e in t1["rows"])
    a = at(ds, "a", D_mm=Dmax)
    rows.append(row("table1.a", "fig08", f"viscous coefficient a (D = {Dmax:g} mm)", float(t1["a_per_s"]["value"]),
                    a, "s⁻¹", "none: paper inconsistent", ci=ci_at(ds, "a", 1.0, D_mm=Dmax),
                    status="not run" if a is None else "n/a", note=PAPER_A_NOTE))
    vmin = scaled(at(ds, "V_min", D_mm=Dmax), 1e2)
    ci = ci_at(ds, "V_min", 1e2, D_mm=Dmax)
    zero = vmin is not None and (abs(vmin) <= TOLERANCES["V_min_zero_cm_s"] or (ci is not None and ci[0] <= 0 <= ci[1]))
    rows.append(row("table1.V_min", "fig08", f"V_min consistent with zero (D = {Dmax:g} mm)", 0.0, vmin, "cm/s",
                    f"|V_min| ≤ {TOLERANCES['V_min_zero_cm_s']} cm/s or 0 in the CI", ok=zero, ci=ci))
    Vl = at(ds, "V_l", D_mm=Dmax)
    decel = None if a is None or Vl is None else a * Vl * 1e2
    paper_decel = float(t1["max_viscous_deceleration_cm_s2"]["value"])
    rows.append(row("table1.max_viscous_deceleration", "fig08", f"maximum viscous deceleration a V_l (D = {Dmax:g} mm)",
                    paper_decel, decel, "cm/s²", "none: paper inconsistent",
                    status="not run" if decel is None else "n/a",
                    note="the paper's value is its inconsistent a times V_l (see table1.a)"))
    ex = t1["example"]
    K = scaled(at(ds, "K", D_mm=float(ex["D_mm"])), 1e2)
    rows.append(row("table1.example.deceleration", "fig08",
                    f"constant deceleration at V > V_l (D = {ex['D_mm']} mm, V_0 = {ex['V0_cm_s']} cm/s)",
                    float(ex["constant_deceleration_cm_s2"]), K, "cm/s²", f"±{TOLERANCES['K_rel']:.0%}",
                    ok=rel_ok(K, float(ex["constant_deceleration_cm_s2"]), TOLERANCES["K_rel"]),
                    ci=ci_at(ds, "K", 1e2, D_mm=float(ex["D_mm"])), note=f"the K of table1.K.D{float(ex['D_mm']):g}"))
    Vl = scaled(at(ds, "V_l", D_mm=float(ex["D_mm"])), 1e2)
    rows.append(row("table1.example.until", "fig08", f"the friction turns viscous at V_l (D = {ex['D_mm']} mm)",
                    float(ex["until_cm_s"]), Vl, "cm/s", f"±{TOLERANCES['V_l_rel']:.0%}",
                    ok=rel_ok(Vl, float(ex["until_cm_s"]), TOLERANCES["V_l_rel"]),
                    ci=ci_at(ds, "V_l", 1e2, D_mm=float(ex["D_mm"]))))
    return rows


def thresholds(fits, pv):
    """The 6 mm video claims: the trapping speed threshold at 2° and 2.85°, and the ~15 cm travel."""
    en, rows = pv["energy"], []
    near = TOLERANCES["D_near_mm"]
    for entry in en["trapping_speed_threshold_cm_s"]:
        D, th = float(entry["D_mm"]), float(entry["theta_deg"])
        ds = next((d for d in fits.values() if d is not None and "phenom_theta" in d
                   and abs(float(d["phenom_theta"].values) - th) <= TOLERANCES["theta_match_deg"]
                   and at(d, "V_min", D_mm=D, D_tol_mm=near) is not None), None)
        v = scaled(at(ds, "V_min", D_mm=D, D_tol_mm=near), 1e2)
        D_ours = None if ds is None else float(ds["D"].values[index(ds["D"].values, D * 1e-3, near * 1e-3)]) * 1e3
        rows.append(row(f"energy.threshold.D{D:g}.theta{th:g}", "fig08",
                        f"no trapping above a speed threshold (D = {D:g} mm, θ = {th:g}°)", float(entry["value"]),
                        v, "cm/s", f"±{TOLERANCES['threshold_abs_cm_s']} cm/s",
                        ok=abs_ok(v, float(entry["value"]), TOLERANCES["threshold_abs_cm_s"]),
                        ci=ci_at(ds, "V_min", 1e2, D_mm=D, D_tol_mm=near),
                        note="ours: the model's V_min" + ("" if D_ours is None else f" at D = {D_ours:g} mm")
                        + "; the paper's is a video measurement"))
    tr = en["travel_before_trapping_cm"]
    ds = fits.get("fig08")
    travel = None
    if ds is not None and "L_mean" in ds:
        iD = index(ds["D"].values, float(tr["D_mm"]) * 1e-3, near * 1e-3)
        it = int(np.argmin(np.abs(ds["theta"].values - float(en["theta_deg"]))))
        if iD is not None:
            travel = float(np.nanmedian(ds["L_mean"].values[iD, it])) * 1e2
    rows.append(row("energy.travel_before_trapping", "fig08", f"balls travel about 15 cm before trapping "
                    f"(D = {tr['D_mm']} mm, 0.5 ≤ X_i ≤ 18.5 cm)", float(tr["value"]), travel, "cm (median L̃)",
                    f"±{TOLERANCES['travel_rel']:.0%}",
                    ok=rel_ok(travel, float(tr["value"]), TOLERANCES["travel_rel"])))
    return rows


def fig09(fits, pv):
    ds = fits.get("fig09")
    K = at(ds, "K")
    V0 = at(ds, "K_linear_from")
    n_lin = None
    if ds is not None and V0 is not None and math.isfinite(V0):
        n_lin = int(np.sum(ds["V_i"].values[0, 0] >= V0 - 1e-12))
    return [row("fig09.linear_at_high_energy", "fig09", "MD: L̃ linear in the kinetic energy at high speeds",
                "linear region", K, "m/s² (K of the linear part)", "K > 0 on ≥ 3 speeds",
                ok=K is not None and K > 0 and (n_lin or 0) >= 3, ci=ci_at(ds, "K", 1.0),
                note="" if n_lin is None else f"{n_lin} speeds on the linear part")]
