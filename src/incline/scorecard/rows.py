"""A scorecard row, and the lookup of a fit's value at one of the paper's points.

Public: row, at, ci_at, index, scaled, rel_ok, abs_ok, as_float.
Fit values are SI; `at` takes the point in the paper's units (mm, degree, cm) and returns None when the
fit or the point is missing, so the row says "not run" rather than guessing.
"""
import math

import numpy as np

from .tolerances import TOLERANCES


def as_float(x):
    """x as a float, or None when it is not a number."""
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def index(coord, value, tol):
    """Index of the coordinate nearest to value if within tol; 0 when value is None."""
    if value is None:
        return 0
    d = np.abs(np.asarray(coord, dtype=np.float64) - value)
    i = int(np.argmin(d))
    return i if d[i] <= tol else None


def at(ds, var, D_mm=None, theta=None, Xi_cm=None, D_tol_mm=None):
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
        i = index(ds[dim].values, value, tol)
        if i is None:
            return None
        sel[dim] = i
    return float(da.isel(sel).values)


def scaled(x, k):
    return None if x is None else x * k


def ci_at(ds, var, k, **where):
    """The 95% CI of var at the point, times k, or None."""
    if ds is None:
        return None
    lo, hi = at(ds, var + "_ci_low", **where), at(ds, var + "_ci_high", **where)
    return None if lo is None or hi is None else (lo * k, hi * k)


def rel_ok(ours, paper, rel):
    return ours is not None and math.isfinite(ours) and abs(ours - paper) <= rel * abs(paper)


def abs_ok(ours, paper, tol):
    return ours is not None and math.isfinite(ours) and abs(ours - paper) <= tol


def row(rid, fig, claim, paper, ours, units, tolerance, ok=None, ci=None, note="", status=None):
    """One row. Without an explicit status: "not run" when ours is None, "fail" when it is NaN, else
    "pass" or "fail" by ok."""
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
