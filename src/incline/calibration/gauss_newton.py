"""The calibration's continuous search: a Gauss–Newton step on the sensitivity map's Jacobian.

Public: jacobian, step, parameter_values, step_bounds, residuals, loss, converged, judge, map_config, check.
The map (`snakemake sensitivity`, results/sensitivity/jacobian.nc) gives, for every scorecard row, its
value f0 at the default point and its change per step of each parameter, measured with common random
numbers. With targets y and scales σ fixed beforehand (config `calibration.gauss_newton`), the step Δ
(in units of each parameter's map step) minimises the linearised loss Σ_t ((f0_t + J_t Δ − y_t)/σ_t)²
within the parameters' bounds (scipy.optimize.lsq_linear). A row scored on a log scale (K) uses ln f
with J / f0, its σ a factor (the residual is ln(f/y) / ln σ). The step's covariance (Jᵀ W J)⁻¹ comes
from the targets' σ; carried through J it is the band every other row of the map gets:
f0 + J Δ ± sqrt(diag(J C Jᵀ)).
The linearisation is only as good as the map's steps are small; a proposal is checked by simulating it.

The first map also runs other draws of the bed (the protocol's `draws`): the targets' spread over them
widens the parameters' covariance, and every row's band adds its own.

The search iterates (`snakemake calibrate`) as damped Gauss–Newton with backtracking: the step from
the centre's map, times the damping factor (1 after a point is accepted), proposes a point; the point is
simulated (the base point of the next map) and judged (judge): accepted if it lowers the centre's
simulated loss, when it becomes the centre and is mapped; rejected otherwise, when the centre stays and
the next proposal is the same step with the factor halved. The search stops when the full step has
converged (converged) or after the protocol's number of steps; the last proposal is simulated and
judged too, so the adopted point (the last centre) is always a simulated one, never a prediction.
"""
import copy
import math

import numpy as np

from incline import config as grid
from incline.calibration.candidates import set_path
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


def step(ds, targets, parameters, bounds, damping=1.0, draw_sd=None):
    """The Gauss–Newton step from the map ds for targets {row: {target, sigma, log}} and parameters
    (their map steps; bounds {parameter: (low, high)} in steps, None for open), times damping.

    draw_sd: {row: standard deviation over the bed's draws} (a map's `draw_sd`), or None. The targets' spread
    over draws then enters the parameters' covariance as well as their σ: C = (AᵀA)⁻¹ + G S Gᵀ, with
    G = (AᵀA)⁻¹Aᵀ the step's response to the residuals and S the draws' variances in σ units; every row's
    band adds its own spread over draws, so a validation row's band is what another draw may show.

    Returns a dict: delta (the damped step, in map steps), delta_full, covariance (the targets' and the
    draws'), covariance_targets, loss_before, loss_predicted (at delta), loss_predicted_full, and for every
    row of the map its predicted value at delta and band (a row the map could not resolve for some
    parameter: NaN).
    """
    from scipy.optimize import lsq_linear  # here, not at the top: the Snakefile imports this module
    rows = list(targets)
    f0, J = jacobian(ds, rows, parameters)
    sigma = np.array([targets[r]["sigma"] for r in rows], dtype=float)
    log = np.array([bool(targets[r].get("log", False)) for r in rows])
    if not np.all(np.isfinite(f0)):
        missing = [r for r, v in zip(rows, f0, strict=True) if not math.isfinite(v)]
        raise ValueError(f"targets {missing} were not measured at the default point")
    if not np.all(np.isfinite(J)):
        bad = [(rows[i], parameters[k]) for i, k in zip(*np.nonzero(~np.isfinite(J)), strict=True)]
        raise ValueError(f"the map has no change for {bad}")
    # a log row scores ln f with σ a factor: residual ln(f0/y)/ln σ (residuals), slope J/(f0 ln σ)
    scale = np.where(log, np.log(np.where(log, sigma, np.e)), sigma)
    residual0 = np.array(list(residuals(dict(zip(rows, f0, strict=True)), targets).values()))
    A = np.array([J[i] / f0[i] if log[i] else J[i] for i in range(len(rows))]) / scale[:, None]
    lo = np.array([-np.inf if bounds.get(p, (None, None))[0] is None else bounds[p][0] for p in parameters])
    hi = np.array([np.inf if bounds.get(p, (None, None))[1] is None else bounds[p][1] for p in parameters])
    fit = lsq_linear(A, -residual0, bounds=(lo, hi), method="bvls")
    delta = damping * fit.x
    covariance_targets = np.linalg.pinv(A.T @ A)
    all_rows = [str(r) for r in ds["row"].values]
    spread = np.zeros(len(all_rows)) if draw_sd is None else np.array(
        [float(draw_sd.get(r, math.nan)) for r in all_rows])
    spread = np.where(np.isfinite(spread), spread, 0.0)
    at = [all_rows.index(r) for r in rows]
    # in σ units; a log row's spread is that of ln f, spread / f0 (its f0 is a measured K > 0)
    target_spread = spread[at] / np.where(log, np.abs(f0), 1.0) / scale
    response = covariance_targets @ A.T
    covariance = covariance_targets + response @ np.diag(target_spread**2) @ response.T
    g0, G = jacobian(ds, all_rows, parameters)
    band = np.sqrt(np.einsum("ij,jk,ik->i", G, covariance, G) + spread**2)
    return {
        "rows": rows, "parameters": list(parameters), "delta": delta, "delta_full": fit.x,
        "covariance": covariance, "covariance_targets": covariance_targets,
        "loss_before": float(residual0 @ residual0),
        "loss_predicted": float(np.sum((residual0 + A @ delta) ** 2)),
        "loss_predicted_full": float(np.sum((residual0 + A @ fit.x) ** 2)),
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


def _steps_to(kind, x0, h, value):
    """The signed number of steps of this kind that takes x0 to value (stepped's inverse)."""
    if kind == "absolute":
        return (value - x0) / h
    if kind == "relative":
        return (value / x0 - 1) / h
    return math.log(value / x0) / math.log(h)


def step_bounds(protocol_bounds, specs, parameters):
    """{parameter: (low, high)} in map steps: the protocol's bounds on one step (None
    for open) narrowed by each stepped path's own `bounds` in config units (holes ≥ 0, jitter ≥ 0).

    specs: config `sensitivity.parameters`, with each path's value at the map's point in `x0`.
    """
    out = {}
    for p in parameters:
        low, high = protocol_bounds[p]
        lo = -math.inf if low is None else float(low)
        hi = math.inf if high is None else float(high)
        spec = specs[p]
        b_lo, b_hi = spec.get("bounds") or (None, None)
        for path, sign in zip(spec["paths"], spec.get("signs", [1] * len(spec["paths"])), strict=True):
            x0 = float(spec["x0"][path])
            for b, side in ((b_lo, -1), (b_hi, 1)):
                if b is None or (spec["kind"] == "log" and b <= 0):
                    continue
                d = _steps_to(spec["kind"], x0, float(spec["step"]), float(b)) / sign
                if side * sign > 0:
                    hi = min(hi, d)
                else:
                    lo = max(lo, d)
        out[p] = (lo, hi)
    return out


def residuals(values, targets):
    """{row: (ours − target)/σ} (a log row: ln(ours/target)/ln σ) of the rows in targets; a row not
    measured (NaN or absent) is NaN."""
    out = {}
    for row, t in targets.items():
        v = values.get(row, math.nan)
        v = math.nan if v is None else float(v)
        if t.get("log", False):
            out[row] = math.log(v / t["target"]) / math.log(t["sigma"]) if v > 0 else math.nan
        else:
            out[row] = (v - t["target"]) / t["sigma"]
    return out


def loss(values, targets, missing_penalty):
    """Σ residual² over the targets; each target not measured adds missing_penalty."""
    r = residuals(values, targets).values()
    return float(sum(x * x if math.isfinite(x) else missing_penalty for x in r))


def converged(out, min_gain):
    """Whether the full (undamped) step changes nothing the targets can resolve: the linearised loss
    falls by less than min_gain, or every parameter moves by less than its own 1σ."""
    sd = np.sqrt(np.diag(out["covariance"]))
    return bool(out["loss_before"] - out["loss_predicted_full"] < min_gain
                or np.all(np.abs(out["delta_full"]) <= sd))


def judge(iteration, loss_here, previous=None):
    """The verdict on iteration k's point, simulated with loss loss_here, given the verdict on k − 1
    (None for the start, which is the first centre): the centre, its loss, and the damping of the next
    step (1 from a new centre, halved after each rejection)."""
    if previous is None:
        return {"iteration": iteration, "loss": loss_here, "accepted": True, "centre": iteration,
                "centre_loss": loss_here, "damping": 1.0}
    accepted = bool(loss_here < previous["centre_loss"])
    return {"iteration": iteration, "loss": loss_here, "accepted": accepted,
            "centre": iteration if accepted else previous["centre"],
            "centre_loss": loss_here if accepted else previous["centre_loss"],
            "damping": 1.0 if accepted else previous["damping"] / 2}


def map_config(config, values=None, iteration=0):
    """The config one iteration's map runs on: config moved to `values` ({dotted path: value}) with its
    `sensitivity` section cut to the protocol's parameters and to its targets' and band rows' metrics, each
    row's ball count raised to the protocol's `n_balls` for it where that is larger.
    The first map (iteration 0) also runs the protocol's other draws of the bed (`draws`); the later maps
    run none, their steps taking the first map's spread over draws."""
    protocol = config["calibration"]["gauss_newton"]
    out = copy.deepcopy(config)
    for path, value in (values or {}).items():
        set_path(out, path, value)
    sens = out["sensitivity"]
    rows = list(protocol["targets"]) + [r for r in protocol.get("band_rows", []) if r not in protocol["targets"]]
    sens["parameters"] = {p: sens["parameters"][p] for p in protocol["parameters"]}
    sens["metrics"] = {r: sens["metrics"][r] for r in rows}
    for row, n_balls in protocol.get("n_balls", {}).items():
        sens["metrics"][row]["n_balls"] = max(int(sens["metrics"][row]["n_balls"]), int(n_balls))
    sens["not_covered"] = {}
    sens.pop("draws", None)
    if int(iteration) == 0 and protocol.get("draws"):
        sens["draws"] = list(protocol["draws"])
    return out


def check(config):
    """Raise ConfigError, naming the key, where calibration.gauss_newton names a row or parameter the
    sensitivity map does not have. A config without the section passes."""
    protocol = config.get("calibration", {}).get("gauss_newton")
    if protocol is None:
        return config
    sens = config.get("sensitivity")
    if sens is None:
        raise grid.ConfigError("calibration.gauss_newton needs a `sensitivity` section: its maps are sensitivity maps")
    for key, names in (("targets", protocol["targets"]), ("band_rows", protocol.get("band_rows", []))):
        for row in names:
            if row not in sens["metrics"]:
                raise grid.ConfigError(f"calibration.gauss_newton.{key}: {row!r} is not a row of sensitivity.metrics")
    mapped = set(protocol["targets"]) | set(protocol.get("band_rows", []))
    for row in protocol.get("n_balls", {}):
        if row not in mapped:
            raise grid.ConfigError(f"calibration.gauss_newton.n_balls: {row!r} is not one of the search's targets "
                                   "or band_rows")
    for name in protocol["parameters"]:
        if name not in sens["parameters"]:
            raise grid.ConfigError(f"calibration.gauss_newton.parameters: {name!r} is not one of "
                                   f"sensitivity.parameters ({', '.join(sens['parameters'])})")
    return config
