"""The calibration's work: one candidate's simulations and score, and the gather of all of them.

Public: STATUS_FILL, conditions, metric_conditions, common_params, point_params, simulate, balls_of,
summaries, measure, balls_dataset, run_point, gather, best_fragment.
The files are read and written by the stages calibration_point and calibration_gather. The sensitivity
stage (incline.calibration.sensitivity) runs its points through the same functions: simulate,
summaries, measure and balls_dataset are the one implementation of a point's balls and measurements.
A point runs every condition (D, θ, X_i) its metrics need, once each: a condition two metrics share
(θ_AB's lowest angle and K's first run-up, say) is simulated once with the larger ball count. Seeds
come from incline.seeds keyed on (calibration seed, engine, bed, D, θ, X_i), not on the candidate:
every candidate launches the same balls, so differences between points are the parameters', not the
draw's (common random numbers).
The Snakefile imports this module at every start, to plan the points' jobs: metrics and incline.fit
(and with them scipy) are imported by the functions that compute, not here (README, "Budgets").
"""
import json
import logging
import math

import numpy as np
import xarray as xr
import yaml

from incline import batches, records
from incline import config as grid
from incline.seeds import batch_seed, stable_key
from incline.units import si

from . import candidates as cands

ENGINE = cands.ENGINE
METRICS = ("theta_T", "theta_AB", "K")
STATUS_FILL = -1

log = logging.getLogger(__name__)


def _listed(value):
    return value if isinstance(value, list) else [value]


def metric_conditions(metric):
    """A metric's conditions as canonical (D mm, θ degree, X_i cm) strings, in grid order."""
    return [(grid.fmt(D), grid.fmt(t), grid.fmt(x)) for D in _listed(metric["D_mm"])
            for t in _listed(metric["theta_deg"]) for x in _listed(metric["Xi_cm"])]


def conditions(metric_config):
    """{condition: n_balls} over every configured metric, in order of first use."""
    out = {}
    for spec in metric_config.values():
        for c in metric_conditions(spec):
            out[c] = max(out.get(c, 0), int(spec["n_balls"]))
    return out


def _parameter_value(value, numeric):
    if value is None:
        return math.nan if numeric else ""
    if numeric:
        return float(value)
    return str(value).lower() if isinstance(value, bool) else str(value)


def common_params(config, candidate, metric_config):
    """The slice of config every point's job uses, calibration's or sensitivity's (plain builtins).

    metric_config: {name: spec} of the measurements the point runs.
    """
    section = config[candidate.stage]
    edited = cands.apply(config, candidate)
    return {
        "name": candidate.name,
        "overrides": [[p, v] for p, v in candidate.overrides],
        "bed": section["bed"],
        "bed_settings": cands.bed_settings(config, candidate),
        "settings": grid.engine_settings(edited, ENGINE, section["bed"]),
        "metrics": metric_config,
        "seed": section["seed"],
        "n_boot": section.get("n_boot", 100),
        "L0_mm": config["fit"].get("L0_mm", "auto"),
    }


def point_params(config, candidate):
    """The plain-builtin slice of config one calibration point's job uses (its rule's params)."""
    cal = config["calibration"]
    edited = cands.apply(config, candidate)
    paths = cands.parameter_paths(config)
    numeric = {p: all(isinstance(v, (int, float)) and not isinstance(v, bool)
                      for s in cal["searches"].values() for v in s["grid"].get(p, []))
               for p in paths}
    params = common_params(config, candidate,
                           {name: cal["metrics"][name] for name in METRICS if name in cal["metrics"]})
    params.update({
        "search": candidate.search,
        "roughness": candidate.roughness,
        "roughness_overrides": dict(cal.get("roughness", {}).get(candidate.roughness, {})),
        "parameters": {p: _parameter_value(cands.get_path(edited, p), numeric[p]) for p in paths},
        "missing_penalty": cal["missing_penalty"],
    })
    return params


def _alpha_seed(seed, condition):
    return int(np.random.SeedSequence(int(seed), spawn_key=stable_key("alpha", *condition)).generate_state(1)[0])


def balls_of(runs):
    """{condition: (stop_distance, status, V_i)} as arrays from simulated or stored balls."""
    return {c: (np.asarray(b["stop_distance"].values, dtype=np.float64).ravel(),
                np.asarray(b["status"].values).ravel(), float(np.asarray(b["V_i"].values).ravel()[0]))
            for c, b in runs.items()}


def summaries(balls, L0_mm, n_boot, seed, tails=None):
    """Per-condition statistics of the balls: counts, trapped fraction, L̃ ± SE, L* (Kaplan–Meier, with its
    95% band), α ± SE (+ replicates).

    balls: {condition: (stop_distance, status, V_i)} (balls_of); padding (NaN distance) is dropped.
    L_peak is the mode of the trapped distances (fit.auto_L0: the Fig. 1 peak), whatever L0_mm.
    tails: the conditions whose α and L_peak are fitted (None: all); elsewhere they are NaN, which
    saves the KDE and the tail fit where no measurement reads them.
    Returns (summary of arrays along the conditions, the α bootstrap replicates per condition).
    """
    from incline.fit import auto_L0, exponential_tail, kaplan_meier_median, mean_trapped
    L0 = si({"L0_mm": L0_mm})["L0"]
    out = {name: [] for name in ("V_i", "n", "n_trapped", "n_escaped", "n_timeout", "trapped_fraction",
                                 "L_mean", "L_mean_se", "L_star", "L_star_ci_low", "L_star_ci_high", "alpha",
                                 "alpha_se", "L_peak")}
    boots = []
    for condition, (dist, status, V_i) in balls.items():
        keep = np.isfinite(dist)
        dist, status = dist[keep], status[keep]
        censored = status != records.TRAPPED
        fitted = tails is None or condition in tails
        tail = exponential_tail(dist, censored, L0, n_boot, _alpha_seed(seed, condition)) if fitted else None
        L_mean, L_se, _ = mean_trapped(dist, censored)
        out["V_i"].append(V_i)
        out["n"].append(status.size)
        for name, flag in (("n_trapped", records.TRAPPED), ("n_escaped", records.ESCAPED),
                           ("n_timeout", records.TIMEOUT)):
            out[name].append(int((status == flag).sum()))
        out["trapped_fraction"].append(float((status == records.TRAPPED).mean()) if status.size else math.nan)
        out["L_mean"].append(L_mean)
        out["L_mean_se"].append(L_se)
        median = kaplan_meier_median(dist, censored)
        out["L_star"].append(median.L_star)
        out["L_star_ci_low"].append(median.L_star_ci[0])
        out["L_star_ci_high"].append(median.L_star_ci[1])
        out["alpha"].append(tail.alpha if fitted else math.nan)
        out["alpha_se"].append(tail.alpha_se if fitted else math.nan)
        # with L0 = "auto" the tail's L0 is that mode already (NaN where it could not be located)
        peak = (tail.L0 if L0_mm == "auto" else auto_L0(dist, censored)) if fitted else math.nan
        out["L_peak"].append(peak)
        boots.append(tail.alpha_boot if fitted and tail.alpha_boot is not None else np.zeros(0))
    return {k: np.asarray(v) for k, v in out.items()}, boots


def measure(name, spec, index, summary, boots):
    """One measurement (a metrics.Metric) from the per-condition summaries of a point.

    spec: the measurement's config entry; its `kind` (default: the name, as for the calibration's
    three metrics) is one of metrics.KINDS. index: condition → position in the summaries.
    """
    from . import metrics
    kind = spec.get("kind", name)
    at = [index[c] for c in metric_conditions(spec)]
    theta = np.array([float(c[1]) for c in metric_conditions(spec)])
    if kind == "theta_T":
        # replicates over balls where α was fitted; NaN rows elsewhere, which transition_angle drops with α
        n_boot = max(boots[i].size for i in at)
        alpha_boot = np.stack([boots[i] if boots[i].size == n_boot else np.full(n_boot, np.nan) for i in at])
        D = si({"D_mm": spec["D_mm"]})["D"]
        return metrics.theta_T(theta, summary["alpha"][at], summary["alpha_se"][at], D,
                               alpha_boot=alpha_boot if n_boot else None)
    if kind == "theta_AB":
        return metrics.theta_AB(theta, summary["L_star"][at], summary["L_star_ci_low"][at],
                                summary["L_star_ci_high"][at])
    if kind == "K":
        return metrics.K(summary["V_i"][at], summary["L_mean"][at], summary["L_mean_se"][at],
                         summary["trapped_fraction"][at], spec.get("min_trapped_fraction", 0.9))
    if kind == "V_l":
        return metrics.V_l(summary["V_i"][at], summary["L_mean"][at], summary["L_mean_se"][at])
    if kind == "alpha":
        return metrics.single(summary["alpha"][at[0]], "no exponential tail fitted")
    if kind == "peak":
        return metrics.single(summary["L_peak"][at[0]] / si({"D_mm": spec["D_mm"]})["D"],
                              "too few distinct trapped distances for the peak")
    if kind == "travel":
        return metrics.travel(summary["L_mean"][at])
    if kind == "trapped_fraction":
        return metrics.single(summary["trapped_fraction"][at[0]], "no balls")
    raise ValueError(f"unknown measurement kind {kind!r}")


def _si(condition):
    return si(dict(zip(("D_mm", "theta_deg", "Xi_cm"), condition, strict=True)))


def simulate(bed, params):
    """{condition: balls Dataset} for every condition of params["metrics"], seeded on the condition only."""
    runs = {}
    for condition, n in conditions(params["metrics"]).items():
        seed = batch_seed(params["seed"], ENGINE, params["bed"], *condition, 0)
        where = _si(condition)
        runs[condition] = batches.simulate(ENGINE, bed, where["D"], where["theta"], where["Xi"], 0, n,
                                           params["settings"], seed)
    return runs


def balls_dataset(runs, summary, metric_config):
    """A point's balls and per-condition statistics along (condition, ball); coords D, θ, X_i."""
    plan = list(runs)
    n_ball = max(b.sizes["ball"] for b in runs.values())
    stop = np.full((len(plan), n_ball), np.nan)
    status = np.full((len(plan), n_ball), STATUS_FILL, dtype=np.int8)
    for i, balls in enumerate(runs.values()):
        n = balls.sizes["ball"]
        stop[i, :n] = balls["stop_distance"].values.ravel()
        status[i, :n] = balls["status"].values.ravel()

    ds = xr.Dataset(coords={
        "condition": np.arange(len(plan), dtype=np.int32),
        "D": ("condition", [_si(c)["D"] for c in plan], {"units": "m", "long_name": "ball diameter"}),
        "theta": ("condition", [_si(c)["theta"] for c in plan], {"units": "degree", "long_name": "inclination"}),
        "Xi": ("condition", [_si(c)["Xi"] for c in plan], {"units": "m", "long_name": "run-up"}),
    })
    ds["stop_distance"] = (("condition", "ball"), stop, {"units": "m", "long_name": records.VARIABLES["stop_distance"][1]})
    ds["status"] = (("condition", "ball"), status, {k: v for k, v in records.STATUS_ATTRS.items()})
    units = {"V_i": "m s-1", "L_mean": "m", "L_mean_se": "m", "alpha": "m-1", "alpha_se": "m-1", "L_peak": "m"}
    for name, values in summary.items():
        ds[name] = ("condition", values, {"units": units.get(name, "1")})
    ds["used_by"] = ("condition", [" ".join(m for m, spec in metric_config.items()
                                            if c in metric_conditions(spec)) for c in plan])
    return ds


def run_point(bed, params):
    """The point Dataset: per-condition balls and statistics, the metrics, their terms and the loss."""
    from . import metrics
    runs = simulate(bed, params)
    summary, boots = summaries(balls_of(runs), params["L0_mm"], params["n_boot"], params["seed"])
    index = {c: i for i, c in enumerate(runs)}
    ds = balls_dataset(runs, summary, params["metrics"])

    values = {}
    for name, spec in params["metrics"].items():
        m = measure(name, spec, index, summary, boots)
        values[name] = m.value
        units = metrics.UNITS[name]
        ds[name] = ((), m.value, {"units": units})
        for end, value in (("low", m.ci[0]), ("high", m.ci[1])):
            ds[f"{name}_ci_{end}"] = ((), value, {"units": units, "long_name": f"{name}, 95% interval ({end})"})
        if m.reason:
            ds.attrs[f"reason_{name}"] = m.reason
            log.info("%s: %s", name, m.reason)
    total, terms, n_missing = metrics.loss(values, params["metrics"], params["missing_penalty"])
    for name, t in terms.items():
        ds[f"term_{name}"] = ((), t, {"long_name": f"(({name} - target)/sigma)^2, NaN where missing"})
    ds["loss"] = ((), total, {"long_name": "sum of terms, missing_penalty per missing metric"})
    ds["n_missing"] = ((), np.int32(n_missing))
    for path, value in params["parameters"].items():
        ds[path] = ((), value, {"long_name": f"config value at {path} (NaN or '': not set)"})
    ds["roughness"] = ((), params["roughness"])
    ds.attrs.update(point=params["name"], search=params["search"],
                    overrides=json.dumps(params["overrides"]),
                    roughness_overrides=json.dumps(params["roughness_overrides"]),
                    bed_settings=json.dumps(params["bed_settings"]), settings=json.dumps(params["settings"]))
    log.info("%s: loss %.4g (%s)", params["name"], total, ", ".join(f"{k} {v:.4g}" for k, v in values.items()))
    return ds


def gather(points):
    """All point Datasets along `point`, ranked by metrics.rank in a `rank` variable (1 = best)."""
    from . import metrics
    names = [ds.attrs["point"] for ds in points]
    keep = {"point", "search", "overrides", "roughness_overrides", "bed_settings", "settings", "config_hash"}
    per_point = {k: [ds.attrs[k] for ds in points] for k in keep}
    stripped = [ds.drop_attrs(deep=False) for ds in points]
    ds = xr.concat(stripped, dim="point", data_vars="all", coords="minimal", compat="override", join="outer")
    ds = ds.assign_coords(point=names)
    for key in keep - {"point"}:
        ds[key] = ("point", per_point[key])
    for name in METRICS:
        reasons = [p.attrs.get(f"reason_{name}", "") for p in points]
        if any(reasons):
            ds[f"reason_{name}"] = ("point", reasons)
    order = metrics.rank(ds["loss"].values.tolist(), ds["n_missing"].values.tolist())
    rank = np.empty(len(order), dtype=np.int32)
    rank[order] = np.arange(1, len(order) + 1)
    ds["rank"] = ("point", rank, {"long_name": "1 = best: fewest missing metrics, then lowest loss"})
    return ds


def _nest(pairs):
    out = {}
    for path, value in pairs:
        node = out
        *parents, leaf = path.split(".")
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value
    return out


def _merge(into, extra):
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            _merge(into[key], value)
        else:
            into[key] = value
    return into


def best_fragment(points, bed, run):
    """best.yaml's text: the best point's values as a config fragment, under a comment naming the run.

    run: {"date", "config_hash", "git_commit"} of this gather.
    """
    best = int(np.flatnonzero(points["rank"].values == 1)[0])
    p = points.isel(point=best)
    fragment = {"beds": {bed: json.loads(str(p["roughness_overrides"].values))}}
    _merge(fragment, _nest(json.loads(str(p["overrides"].values))))
    scored = [name for name in METRICS if name in points]
    summary = ", ".join(f"{name} {float(p[name]):.4g} {p[name].attrs['units']}" for name in scored)
    header = [f"# Calibration run {run['date']}: config hash {run['config_hash'][:16]}, git commit "
              f"{run['git_commit'][:12]}",
              f"# best point {p['point'].item()} of {points.sizes['point']}: loss {float(p['loss']):.4g} "
              f"({int(p['n_missing'])} metric(s) missing); {summary}",
              "# results/calibration/points.nc holds every point; docs/calibration.md the protocol."]
    return "\n".join(header) + "\n" + yaml.safe_dump(fragment, sort_keys=False)
