"""The calibration's continuous search: a Gauss–Newton step on the sensitivity map's Jacobian.

Public: jacobian, step, parameter_values.
The map (`snakemake sensitivity`, results/sensitivity/jacobian.nc) gives, for every scorecard row, its
value f0 at the default point and its change per step of each parameter, measured with common random
numbers. With targets y and scales σ fixed beforehand (config `calibration.gauss_newton`), the step Δ
(in units of each parameter's map step) minimises the linearised loss Σ_t ((f0_t + J_t Δ − y_t)/σ_t)²
within the parameters' bounds (scipy.optimize.lsq_linear). A row scored on a log scale (K) uses ln f
with J / f0, its σ a factor (the residual is ln(f/y) / ln σ). The step's covariance (Jᵀ W J)⁻¹ comes
from the targets' σ; carried through J it is the band every other row of the map gets:
f0 + J Δ ± sqrt(diag(J C Jᵀ)).
The linearisation is only as good as the map's steps are small; a proposal is checked by simulating it.
"""
import math

import numpy as np
from scipy.optimize import lsq_linear

from incline.calibration.sensitivity import stepped


def jacobian(ds, rows, parameters):
    """(f0, J) for these rows and parameters from the map: the central difference per step, or where
    one arm could not be measured the other arm's one-sided difference (down counted as minus)."""
    central = ds["change_central"].sel(row=rows, parameter=parameters).values
    up = ds["change_up"].sel(row=rows, parameter=parameters).values
    down = ds["change_down"].sel(row=rows, parameter=parameters).values
    J = np.where(np.isfinite(central), central, np.where(np.isfinite(up), up, -down))
    f0 = ds["default_value"].sel(row=rows).values
    return f0, J


def step(ds, targets, parameters, bounds):
    """The Gauss–Newton step from the map ds for targets {row: {target, sigma, log}} and parameters
    (their map steps; bounds {parameter: (low, high)} in steps, None for open).

    Returns a dict: delta (steps), covariance, loss_before, loss_predicted, and for every row of the
    map its predicted value and band (a row the map could not resolve for some parameter: NaN).
    """
    rows = list(targets)
    f0, J = jacobian(ds, rows, parameters)
    y = np.array([targets[r]["target"] for r in rows], dtype=float)
    sigma = np.array([targets[r]["sigma"] for r in rows], dtype=float)
    log = np.array([bool(targets[r].get("log", False)) for r in rows])
    if not np.all(np.isfinite(f0)):
        missing = [r for r, v in zip(rows, f0, strict=True) if not math.isfinite(v)]
        raise ValueError(f"targets {missing} were not measured at the default point")
    if not np.all(np.isfinite(J)):
        bad = [(rows[i], parameters[k]) for i, k in zip(*np.nonzero(~np.isfinite(J)), strict=True)]
        raise ValueError(f"the map has no change for {bad}")
    # a log row scores ln f with σ a factor: residual ln(f0/y)/ln σ, slope J/(f0 ln σ)
    scale = np.where(log, np.log(np.where(log, sigma, np.e)), sigma)
    residual0 = np.array([math.log(f / t) if lg else f - t for f, t, lg in zip(f0, y, log, strict=True)]) / scale
    A = np.array([J[i] / f0[i] if log[i] else J[i] for i in range(len(rows))]) / scale[:, None]
    lo = np.array([-np.inf if bounds.get(p, (None, None))[0] is None else bounds[p][0] for p in parameters])
    hi = np.array([np.inf if bounds.get(p, (None, None))[1] is None else bounds[p][1] for p in parameters])
    fit = lsq_linear(A, -residual0, bounds=(lo, hi), method="bvls")
    delta = fit.x
    covariance = np.linalg.pinv(A.T @ A)
    all_rows = [str(r) for r in ds["row"].values]
    g0, G = jacobian(ds, all_rows, parameters)
    band = np.sqrt(np.einsum("ij,jk,ik->i", G, covariance, G))
    return {
        "rows": rows, "parameters": list(parameters), "delta": delta, "covariance": covariance,
        "loss_before": float(residual0 @ residual0),
        "loss_predicted": float(np.sum((residual0 + A @ delta) ** 2)),
        "predicted": dict(zip(all_rows, g0 + G @ delta, strict=True)),
        "band": dict(zip(all_rows, band, strict=True)),
    }


def parameter_values(map_config, parameters, delta):
    """{config path: value} of the step delta (in map steps) from the map's parameter specs
    (config `sensitivity.parameters`, with each path's value at the default point in `x0`)."""
    out = {}
    for name, d in zip(parameters, delta, strict=True):
        spec = map_config[name]
        for path, sign in zip(spec["paths"], spec.get("signs", [1] * len(spec["paths"])), strict=True):
            out[path] = stepped(spec["kind"], float(spec["x0"][path]), float(spec["step"]), sign * d)
        for path, value in spec.get("set", {}).items():
            if d != 0:
                out[path] = value
    return out
