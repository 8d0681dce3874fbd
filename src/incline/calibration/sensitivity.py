"""The sensitivity map: how each scorecard quantity moves when one model parameter steps up or down.

Public: ARMS, BASE, Step, parameters, base_overrides, points, arm_values, check, point_params, gather_settings,
run_point, balls_from, row_values, reference, paired_differences, jacobian_dataset, summary_markdown.
A point of the map is a calibration candidate (candidates.Candidate, stage "sensitivity") with the
overrides of one parameter's step: `base` (no override: the default config), `{parameter}__up` and
`{parameter}__down`. Every point runs the same conditions with the same seeds (keyed on the condition,
incline.calibration.stage.simulate), so ball i of a condition is the same draw at every point (common
random numbers) and the differences between arms are the parameter's, not the draw's. The rows are
measured by stage.summaries and stage.measure, the calibration's one implementation.

A parameter steps one or more config paths together (`paths`, each with a sign): `absolute` x0 ± h,
`relative` x0 (1 ± h), `log` x0 · h^±1 (h a factor > 1). A step that leaves `bounds` is dropped: the
parameter is then one-sided, its difference the forward (or backward) one. The map's CIs come from
resampling balls jointly across a parameter's arms and the base (paired_differences).
Rows are in the scorecard's units (cm/s, cm⁻¹, cm, degree, m/s², L/D).
"""
import json
import math
import warnings
from dataclasses import dataclass

import numpy as np
import xarray as xr

from incline import config as grid
from incline.scorecard.tolerances import CALIBRATION_TARGETS, TOLERANCES

from . import candidates as cands
from . import stage

ARMS = ("down", "up")
_TAILS = ("theta_T", "alpha", "peak")   # the kinds that read a condition's α or its peak
BASE = "base"
DRAW = "draw"       # the other draws of the bed: points draw__seed{k}
_SIG = 12   # significant digits of a stepped value (0.3 · 1.2 is 0.36, not 0.36000000000000004)
_TO_SCORECARD = {"K": 1.0, "V_l": 1e2, "theta_T": 1.0, "theta_AB": 1.0, "alpha": 1e-2, "peak": 1.0,
                 "travel": 1e2, "trapped_fraction": 1.0}
ROW_UNITS = {"K": "m s-2", "V_l": "cm s-1", "theta_T": "degree", "theta_AB": "degree", "alpha": "cm-1",
             "peak": "1", "travel": "cm", "trapped_fraction": "1"}


@dataclass(frozen=True)
class Step:
    parameter: str
    arm: str            # "up" or "down"
    values: tuple       # ((path, value), ...): the stepped paths, then the parameter's `set` paths


def _round(x):
    return float(f"{x:.{_SIG}g}")


def _default(config, spec, path):
    value = cands.get_path(config, path)
    if value is None:
        value = spec.get("default")
        if isinstance(value, str):
            value = cands.get_path(config, value)
    return value


def stepped(kind, x0, h, sign):
    """x0 moved by sign steps of size h of this kind (absolute, relative or log); sign may be fractional."""
    if kind == "absolute":
        return x0 + sign * h
    if kind == "relative":
        return x0 * (1 + sign * h)
    return x0 * h ** sign


def arm_values(config, name):
    """{arm: Step} of parameter `name` of config["sensitivity"]; an arm outside `bounds` is absent.

    Raises ConfigError naming the parameter where a path has no value and no `default`, or where no
    arm is left.
    """
    spec = config["sensitivity"]["parameters"][name]
    paths = spec["paths"]
    signs = spec.get("signs", [1] * len(paths))
    lo, hi = (spec.get("bounds") or [None, None])
    lo = -math.inf if lo is None else lo
    hi = math.inf if hi is None else hi
    out = {}
    for arm, sign in (("down", -1), ("up", 1)):
        values = []
        for path, s in zip(paths, signs, strict=True):
            x0 = _default(config, spec, path)
            if not isinstance(x0, (int, float)) or isinstance(x0, bool):
                raise grid.ConfigError(f"sensitivity.parameters.{name}: {path} has no numeric value in the config "
                                       "and the parameter gives no `default`")
            value = _round(stepped(spec["kind"], float(x0), float(spec["step"]), sign * s))
            # an integer setting (a bed's seed: another draw of the same bed) stays one where the step lands
            # on an integer; elsewhere the float meets the schema's integer rule, before any job runs
            values.append((path, int(value) if isinstance(x0, int) and value.is_integer() else value))
        if all(lo <= v <= hi for _, v in values):
            out[arm] = Step(name, arm, tuple(values) + tuple((p, v) for p, v in spec.get("set", {}).items()))
    if not out:
        raise grid.ConfigError(f"sensitivity.parameters.{name}: both steps leave bounds {spec.get('bounds')}")
    return out


def parameters(config):
    """{parameter: {arm: Step}} in config order."""
    return {name: arm_values(config, name) for name in config["sensitivity"]["parameters"]}


def base_overrides(config):
    """The default point's overrides: each stepped path the config leaves unset, at its `default`, so
    that the steps are taken about the values the default point runs with (none when the config sets
    every path)."""
    out = []
    for spec in config["sensitivity"]["parameters"].values():
        for path in spec["paths"]:
            if cands.get_path(config, path) is None and path not in dict(out):
                out.append((path, _default(config, spec, path)))
    return tuple(out)


def draw_point(seed):
    """The point name of the bed's draw `seed`."""
    return f"{DRAW}__seed{int(seed)}"


def points(config):
    """The map's candidates by name: the base point, each parameter's arms (down, up), then the other
    draws of the bed (`sensitivity.draws`): the base point with only the bed's seed changed (a listed seed
    that is the bed's own is the base point)."""
    out = {BASE: cands.Candidate(BASE, BASE, "", base_overrides(config), "sensitivity")}
    for name, arms in parameters(config).items():
        for arm in ARMS:
            if arm in arms:
                point = f"{name}__{arm}"
                out[point] = cands.Candidate(point, name, "", arms[arm].values, "sensitivity")
    bed = config["sensitivity"]["bed"]
    seed_path = f"beds.{bed}.seed"
    for seed in config["sensitivity"].get("draws", []):
        if seed == config["beds"][bed]["seed"]:
            continue                               # the base point's own draw
        out[draw_point(seed)] = cands.Candidate(draw_point(seed), DRAW, "",
                                                base_overrides(config) + ((seed_path, int(seed)),), "sensitivity")
    return out


def check(config, validate=None):
    """Raise ConfigError, naming the key, for a sensitivity section a point cannot run with.

    Every point's config goes through grid.check and validate (the schema), so a parameter path the
    schema does not know (a typo, a key not yet added) fails here, before any job runs.
    A config without a `sensitivity` section passes.
    """
    sens = config.get("sensitivity")
    if sens is None:
        return config
    if sens["bed"] not in config["beds"]:
        raise grid.ConfigError(f"sensitivity.bed = {sens['bed']!r} is not a configured bed"
                               f" (have: {', '.join(config['beds'])})")
    for name, spec in sens["parameters"].items():
        where = f"sensitivity.parameters.{name}"
        if name in (BASE, DRAW) or "__" in name:
            raise grid.ConfigError(f"{where}: the name may not be {BASE!r} or {DRAW!r} nor contain '__'")
        if len(spec.get("signs", spec["paths"])) != len(spec["paths"]):
            raise grid.ConfigError(f"{where}.signs: one sign per path ({len(spec['paths'])})")
        if spec["kind"] == "log" and spec["step"] <= 1:
            raise grid.ConfigError(f"{where}.step: a log step is a factor > 1, got {spec['step']}")
        cands._check_paths(sens, f"{where}.paths", list(spec["paths"]) + list(spec.get("set", {})))
    for name, spec in sens["metrics"].items():
        for key in ("theta_deg", "Xi_cm"):
            cands._check_values(f"sensitivity.metrics.{name}.{key}", stage._listed(spec[key]))
        if spec["kind"] not in _TO_SCORECARD:
            raise grid.ConfigError(f"sensitivity.metrics.{name}.kind: {spec['kind']!r} is not one of "
                                   f"{', '.join(_TO_SCORECARD)}")
    every = points(config)
    for candidate in [c for name, c in every.items() if name != BASE] + [every[BASE]]:
        where = ("sensitivity.parameters (the defaults of the paths the config leaves unset)"
                 if candidate.name == BASE else "sensitivity.draws" if candidate.search == DRAW
                 else f"sensitivity.parameters.{candidate.search}")
        cands.check_candidate(config, candidate, where, f"sensitivity point {candidate.name} ({where})", validate)
    return config


def point_params(config, candidate):
    """The plain-builtin slice of config one sensitivity point's job uses (its rule's params)."""
    sens = config["sensitivity"]
    params = stage.common_params(config, candidate, dict(sens["metrics"]))
    params.update(parameter=candidate.search, arm=candidate.name.rsplit("__", 1)[-1] if "__" in candidate.name
                  else BASE)
    return params


def gather_settings(config):
    """The gather's slice of config: the sensitivity section, each arm's values and the defaults."""
    sens = config["sensitivity"]
    steps = {p: {arm: {path: v for path, v in step.values} for arm, step in arms.items()}
             for p, arms in parameters(config).items()}
    defaults = {p: {path: _default(config, spec, path) for path in spec["paths"]}
                for p, spec in sens["parameters"].items()}
    return {**sens, "steps": steps, "defaults": defaults, "L0_mm": config["fit"].get("L0_mm", "auto")}


def run_point(bed, params):
    """The point's Dataset: each condition's balls and statistics (stage.balls_dataset), its rows' values."""
    runs = stage.simulate(bed, params)
    summary, boots = stage.summaries(stage.balls_of(runs), params["L0_mm"], params["n_boot"], params["seed"])
    ds = stage.balls_dataset(runs, summary, params["metrics"])
    index = {c: i for i, c in enumerate(runs)}
    for name, spec in params["metrics"].items():
        m = stage.measure(name, spec, index, summary, boots)
        k = _TO_SCORECARD[spec["kind"]]
        ds[name] = ((), m.value * k, {"units": ROW_UNITS[spec["kind"]], "long_name": f"scorecard row {name}"})
        if m.reason:
            ds.attrs[f"reason_{name}"] = m.reason
    ds.attrs.update(point=params["name"], parameter=params["parameter"], arm=params["arm"],
                    overrides=json.dumps(params["overrides"]), bed_settings=json.dumps(params["bed_settings"]),
                    settings=json.dumps(params["settings"]))
    return ds


def balls_from(ds, metric_config):
    """{condition: (stop_distance, status, V_i)} of a stored point, in stage.conditions' order."""
    plan = stage.conditions(metric_config)
    stored = {(grid.fmt(D * 1e3), grid.fmt(t), grid.fmt(x * 1e2)): i
              for i, (D, t, x) in enumerate(zip(ds["D"].values, ds["theta"].values, ds["Xi"].values, strict=True))}
    out = {}
    for c, n in plan.items():
        i = stored[c]
        out[c] = (ds["stop_distance"].values[i, :n].astype(np.float64), ds["status"].values[i, :n],
                  float(ds["V_i"].values[i]))
    return out


def row_values(balls, metric_config, L0_mm, resample=None):
    """Every row's value (scorecard units) from the balls; resample: {condition: ball indices} or None."""
    if resample is not None:
        balls = {c: (d[resample[c]], s[resample[c]], v) for c, (d, s, v) in balls.items()}
    tails = {c for spec in metric_config.values() if spec["kind"] in _TAILS for c in stage.metric_conditions(spec)}
    summary, boots = stage.summaries(balls, L0_mm, 0, 0, tails)
    index = {c: i for i, c in enumerate(balls)}
    return np.array([stage.measure(name, spec, index, summary, boots).value * _TO_SCORECARD[spec["kind"]]
                     for name, spec in metric_config.items()])


def paired_differences(measure, arms, sizes, n_resample, seed, base=BASE):
    """Changes per step of every row for every parameter, with paired bootstrap CIs.

    measure(point, resample) -> 1-D array of the rows at a point; resample is None (all balls) or
      {condition: indices}, the same indices at every point: ball i is the same draw everywhere (CRN),
      so resampling balls jointly across the arms keeps the pairing.
    arms: {parameter: {"up": point or None, "down": point or None}}.
    sizes: {condition: number of balls}.
    Returns a dict of arrays: value (point → rows), and, row × parameter, up (f(up) − f(base)),
    down (f(down) − f(base)), central ((f(up) − f(down))/2; with one arm the one-sided difference
    signed per step up), and for each of those a 95% percentile interval (`*_ci`, shape row × parameter × 2);
    base_sd (rows): the base point's SD over the same resamples, what sampling its balls alone gives.
    """
    names = [base] + sorted({p for a in arms.values() for p in a.values() if p is not None and p != base})

    def evaluate(resample):
        return {p: np.asarray(measure(p, resample), dtype=np.float64) for p in names}

    def changes(v):
        up = np.stack([v[a["up"]] - v[base] if a.get("up") else np.full(v[base].shape, np.nan)
                       for a in arms.values()], axis=-1)
        down = np.stack([v[a["down"]] - v[base] if a.get("down") else np.full(v[base].shape, np.nan)
                         for a in arms.values()], axis=-1)
        has_up = np.array([bool(a.get("up")) for a in arms.values()])
        has_down = np.array([bool(a.get("down")) for a in arms.values()])
        central = np.where(has_up & has_down, 0.5 * (up - down), np.where(has_up, up, -down))
        return {"up": up, "down": down, "central": central}

    nominal = evaluate(None)
    out = {"value": nominal, **changes(nominal)}
    rng = np.random.default_rng(seed)
    reps = {k: [] for k in ("up", "down", "central")}
    base_reps = []
    for _ in range(int(n_resample)):
        resample = {c: rng.integers(0, n, n) for c, n in sizes.items()}
        values = evaluate(resample)
        base_reps.append(values[base])
        for k, v in changes(values).items():
            reps[k].append(v)
    for k, r in reps.items():
        if r:
            r = np.stack(r)
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)   # an absent arm: all-NaN replicates
                finite = np.isfinite(r).sum(axis=0) >= max(10, r.shape[0] // 2)
                lo = np.where(finite, np.nanpercentile(np.where(np.isfinite(r), r, np.nan), 2.5, axis=0), np.nan)
                hi = np.where(finite, np.nanpercentile(np.where(np.isfinite(r), r, np.nan), 97.5, axis=0), np.nan)
        else:
            lo = hi = np.full(out[k].shape, np.nan)
        out[f"{k}_ci"] = np.stack([lo, hi], axis=-1)
    out["base_sd"] = np.full(nominal[base].shape, np.nan)
    if base_reps:
        r = np.stack(base_reps)
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)   # a row no resample measures: NaN
            usable = np.isfinite(r).sum(axis=0) >= max(10, r.shape[0] // 2)
            out["base_sd"] = np.where(usable, np.nanstd(r, axis=0, ddof=1), np.nan)
    return out


def _entry(entries, **where):
    for e in entries:
        if all(abs(float(e[k]) - v) <= 1e-6 for k, v in where.items()):
            return e
    return None


def reference(name, spec, paper_values):
    """(paper value, tolerance, passes(ours) -> bool) of a row in the scorecard's units and rule.

    The tolerance is the scorecard's (incline.scorecard.tolerances), as a half-width in the row's
    units: what one unit of the heatmap is. A row the paper gives no number for has paper NaN.
    """
    pv, kind = paper_values, spec["kind"]
    D = float(spec["D_mm"])

    def rel(paper, r):
        return paper, r * abs(paper), lambda x: math.isfinite(x) and abs(x - paper) <= r * abs(paper)

    def absolute(paper, t):
        return paper, t, lambda x: math.isfinite(x) and abs(x - paper) <= t

    if kind in ("K", "V_l"):
        e = _entry(pv["table1"]["rows"], D_mm=D)
        key, tol = ("K_m_s2", "K_rel") if kind == "K" else ("V_l_cm_s", "V_l_rel")
        return rel(float(e[key]), TOLERANCES[tol]) if e else (math.nan, math.nan, lambda x: False)
    if kind in ("theta_T", "theta_AB"):
        # θ_T of D ≠ 2 mm (Fig. 5) is scored against the paper's θ_AB of that D, as the scorecard does
        e = _entry(pv["transition"]["theta_T_deg"], D_mm=D) if kind == "theta_T" else None
        e = e or _entry(pv["transition"]["theta_AB_deg"], D_mm=D)
        return absolute(float(e["value"]), TOLERANCES["theta_deg"]) if e else (math.nan, math.nan, lambda x: False)
    if kind == "alpha":
        e = _entry(pv["histograms"]["alpha_per_cm"], theta_deg=float(spec["theta_deg"]))
        return rel(float(e["value"]), TOLERANCES["alpha_rel"]) if e else (math.nan, math.nan, lambda x: False)
    if kind == "peak":
        lo, hi = TOLERANCES["peak_over_D"]
        return 1.0, 0.5 * (hi - lo), lambda x: math.isfinite(x) and lo <= x <= hi
    if kind == "travel":
        return rel(float(pv["energy"]["travel_before_trapping_cm"]["value"]), TOLERANCES["travel_rel"])
    if spec.get("expect", "trapped") == "trapped":
        return 1.0, 1 - TOLERANCES["trapped_min"], lambda x: math.isfinite(x) and x >= TOLERANCES["trapped_min"]
    return 0.0, TOLERANCES["moving_trapped_max"], lambda x: math.isfinite(x) and x <= TOLERANCES["moving_trapped_max"]


def jacobian_dataset(stored, settings, paper_values):
    """jacobian.nc's Dataset (dims row, parameter) from the stored points {name: Dataset}.

    settings: the config's sensitivity section, with `steps` ({parameter: {arm: {path: value}}}) and
    `defaults` ({parameter: {path: value at the default point}}) added by the rule.
    """
    metric_config = settings["metrics"]
    L0_mm = settings.get("L0_mm", "auto")
    balls = {name: balls_from(ds, metric_config) for name, ds in stored.items()}
    sizes = {c: b[0].size for c, b in balls[BASE].items()}
    for name, b in balls.items():
        if {c: v[0].size for c, v in b.items()} != sizes:
            raise ValueError(f"sensitivity point {name} has other ball counts than {BASE}: not paired")
    names = list(settings["parameters"])
    arms = {p: {arm: f"{p}__{arm}" if f"{p}__{arm}" in stored else None for arm in ARMS} for p in names}
    est = paired_differences(lambda p, r: row_values(balls[p], metric_config, L0_mm, r), arms, sizes,
                             settings.get("n_resample", 200), settings["seed"])
    rows = list(metric_config)
    refs = [reference(r, metric_config[r], paper_values) for r in rows]
    paper = np.array([p for p, _, _ in refs])
    tol = np.array([t for _, t, _ in refs])
    base = est["value"][BASE]
    passes = np.array([ok(float(v)) for (_, _, ok), v in zip(refs, base, strict=True)])
    one_sided = np.array(["" if all(arms[p].values()) else ("up" if arms[p]["up"] else "down") for p in names])

    ds = xr.Dataset(coords={
        "row": ("row", rows, {"long_name": "scorecard row id (results/scorecard.md)"}),
        "parameter": ("parameter", names, {"long_name": "config.sensitivity.parameters key"}),
        "bound": ("bound", ["low", "high"], {"long_name": "95% percentile interval over paired ball resamples"}),
    })
    ds["row_units"] = ("row", [ROW_UNITS[metric_config[r]["kind"]] for r in rows],
                       {"long_name": "units of the row's value, paper value, tolerance and changes"})
    ds["row_kind"] = ("row", [metric_config[r]["kind"] for r in rows])
    ds["role"] = ("row", ["calibration" if r in CALIBRATION_TARGETS else "validation" for r in rows])
    ds["paper"] = ("row", paper, {"long_name": "the paper's value (row_units)"})
    ds["tolerance"] = ("row", tol, {"long_name": "the scorecard's tolerance as a half-width (row_units)"})
    ds["default_value"] = ("row", base, {"long_name": "ours at the default point (row_units)"})
    ds["passes_at_default"] = ("row", passes.astype(np.int8),
                               {"flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "fail pass"})
    ds["one_sided"] = ("parameter", one_sided, {"long_name": "'' two-sided; else the only arm run "
                                                             "(the default sits at a bound)"})
    ds["step"] = ("parameter", [json.dumps(settings["steps"][p]) for p in names],
                  {"long_name": "each arm's config values, JSON"})
    ds["default_setting"] = ("parameter", [json.dumps(settings["defaults"][p]) for p in names],
                             {"long_name": "the stepped paths' values at the default point, JSON"})
    what = {"up": "f(up) - f(default)", "down": "f(down) - f(default)",
            "central": "(f(up) - f(down))/2, or the one-sided difference per step up"}
    for k in ("up", "down", "central"):
        ds[f"change_{k}"] = (("row", "parameter"), est[k], {"long_name": f"{what[k]} (row_units)"})
        ds[f"change_{k}_ci"] = (("row", "parameter", "bound"), est[f"{k}_ci"], {"long_name": f"95% CI of change_{k}"})
    with np.errstate(all="ignore"):
        ds["central_over_tolerance"] = (("row", "parameter"), est["central"] / tol[:, None],
                                        {"units": "1", "long_name": "change per step in units of the tolerance"})
        lo, hi = est["central_ci"][..., 0], est["central_ci"][..., 1]
    ds["ci_spans_zero"] = (("row", "parameter"), ((lo <= 0) & (hi >= 0) | ~np.isfinite(lo) | ~np.isfinite(hi))
                           .astype(np.int8), {"flag_values": np.array([0, 1], dtype=np.int8),
                                              "flag_meanings": "resolved unresolved"})
    draws = [p for p in stored if p.startswith(f"{DRAW}__")]
    values = {**est["value"], **{p: row_values(balls[p], metric_config, L0_mm) for p in draws}}
    ds["value"] = (("point", "row"), np.stack([values[p] for p in stored]),
                   {"long_name": "each point's row values (row_units)"})
    ds = ds.assign_coords(point=("point", list(stored)))
    if draws:
        _add_draw_spread(ds, np.stack([base] + [values[p] for p in draws]), est["base_sd"], tol)
    ds.attrs.update(Conventions="CF-1.11", n_resample=int(settings.get("n_resample", 200)),
                    title="Sensitivity of the scorecard rows to the model's parameters (docs/sensitivity.md)")
    return ds


def _add_draw_spread(ds, values, se, tolerance):
    """The rows' spread over the bed's draws (the base point's and sensitivity.draws'), values (draw, row),
    beside what sampling the balls alone gives: se (row), the SD of the base point's rows over ball
    resamples (paired_differences' base_sd). The draws share the balls' seeds but not their fates (another
    surface), so their spread holds the balls' sampling error too; what exceeds it, sqrt(sd² − se²), is the
    bed's."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # a row no draw measures: NaN
        finite = np.isfinite(values).sum(axis=0)
        sd = np.where(finite >= 2, np.nanstd(values, axis=0, ddof=1), np.nan)
    excess = np.sqrt(np.clip(sd**2 - se**2, 0.0, None))
    ds["draw_sd"] = ("row", sd, {"long_name": "standard deviation over the bed's draws (row_units)"})
    ds["draw_sd_over_tolerance"] = ("row", sd / tolerance, {"units": "1",
                                    "long_name": "draw_sd in units of the scorecard's tolerance"})
    ds["sampling_sd"] = ("row", se, {"long_name": "SD of the base point's row over ball resamples (row_units)"})
    ds["bed_sd"] = ("row", excess, {"long_name": "sqrt(draw_sd^2 - sampling_sd^2): the bed's share (row_units)"})
    ds["draw_n"] = ("row", finite.astype(np.int32), {"long_name": "draws that measure the row"})
    ds.attrs["draws"] = values.shape[0]


def _draw_table(ds):
    """The spread of every row over the bed's draws, in its units and in tolerances ([] without draws)."""
    if "draw_sd" not in ds:
        return []
    draws = [p for p in ds["point"].values if str(p).startswith(f"{DRAW}__")]
    head = ["base"] + [str(p).split("__", 1)[1] for p in draws]
    lines = ["## The spread over the bed's draws", "",
             f"Each row at the default point on {len(head)} draws of the bed (only its seed changed; the same balls), "
             "the standard deviation over them (SD, and in units of the row's scorecard tolerance), what sampling "
             "the balls alone gives (SE: the base point's SD over ball resamples) and the bed's share "
             "sqrt(SD² − SE²), in tolerances.", "",
             "| row | " + " | ".join(head) + " | SD | SD / tol | SE | bed / tol |",
             "|---|" + "---|" * (len(head) + 4)]
    base = list(ds["point"].values).index(BASE)
    at = [base] + [list(ds["point"].values).index(p) for p in draws]
    for i, row in enumerate(ds["row"].values):
        cells = [f"{ds['value'].values[j, i]:.4g}" if np.isfinite(ds["value"].values[j, i]) else "—" for j in at]
        tol = float(ds["tolerance"][i])
        spread = [float(ds[k][i]) for k in ("draw_sd", "draw_sd_over_tolerance", "sampling_sd")]
        spread.append(float(ds["bed_sd"][i]) / tol)
        text = [f"{v:.3g}" if np.isfinite(v) else "—" for v in spread]
        lines.append(f"| {row} ({ds['row_units'].values[i]}) | " + " | ".join(cells) + " | " + " | ".join(text) + " |")
    return lines + [""]


def _fmt(x, unit):
    return "—" if not np.isfinite(x) else f"{x:+.3g} {unit}".replace(" 1", "")


def summary_markdown(ds, uncovered):
    """summary.md: for each failing validation row, what moves it toward the paper, and at what cost.

    uncovered: [(row id, why)] of scorecard rows the reduced campaign set cannot measure.
    """
    lines = ["# Sensitivity map: what moves the failing rows", "",
             "For each failing validation row, the parameter steps that move it toward the paper: the change per "
             "step (central difference; a one-sided parameter's forward difference), in the row's units and in "
             "units of its scorecard tolerance (×tol), taken up or down as it helps; `?` marks a change whose 95% "
             "paired-bootstrap interval contains 0. The last column is what the same step does to the rows that "
             "pass (those moved by at least 0.2×tol). docs/sensitivity.md says how to read them.", ""]
    params = list(ds["parameter"].values)
    notes = [f"`{p}` one-sided ({s} only: the default sits at a bound)" for p, s in
             zip(params, ds["one_sided"].values, strict=True) if s]
    if notes:
        lines += ["One-sided: " + "; ".join(notes) + ".", ""]
    passing = [i for i in range(ds.sizes["row"]) if ds["passes_at_default"].values[i]]
    for i, row in enumerate(ds["row"].values):
        if ds["passes_at_default"].values[i] or ds["role"].values[i] != "validation":
            continue
        unit, paper, ours = str(ds["row_units"].values[i]), float(ds["paper"][i]), float(ds["default_value"][i])
        tol = float(ds["tolerance"][i])
        lines += [f"## {row}: ours {ours:.4g}, paper {paper:.4g} {unit} (tolerance ±{tol:.3g})", ""]
        toward = []
        for j, one_sided in enumerate(ds["one_sided"].values):
            c = float(ds["change_central"].values[i, j])
            if not (np.isfinite(c) and np.isfinite(ours) and c != 0):
                continue
            way = 1 if c * (paper - ours) > 0 else -1   # the step (up or down) that moves the row toward the paper
            if not one_sided or (one_sided == "up") == (way == 1):
                toward.append((abs(c), j, way))
        if not toward:
            lines += ["No parameter step moves it toward the paper." if np.isfinite(ours) else
                      "Not measured at the default point.", ""]
            continue
        tol_i = float(ds["tolerance"][i])
        lines += ["| parameter, step | change | ×tol | steps to the paper | what the step does to the passing rows |",
                  "|---|---|---|---|---|"]
        for _, j, way in sorted(toward, reverse=True):
            c = way * float(ds["change_central"].values[i, j])
            unresolved = "?" if ds["ci_spans_zero"].values[i, j] else ""
            cost = []
            for k in passing:
                ck, tk = way * float(ds["change_central"].values[k, j]), float(ds["tolerance"][k])
                if np.isfinite(ck) and tk > 0 and abs(ck) / tk >= 0.2:
                    mark = "?" if ds["ci_spans_zero"].values[k, j] else ""
                    cost.append(f"{ds['row'].values[k]} {ck / tk:+.2g}×tol{mark}")
            lines.append(f"| {params[j]} {'up' if way == 1 else 'down'} | {_fmt(c, unit)}{unresolved} | "
                         f"{c / tol_i:+.2g} | {(paper - ours) / c:.2g} | {', '.join(cost) or 'none by ≥ 0.2×tol'} |")
        lines.append("")
    lines += _draw_table(ds)
    lines += ["## Rows the reduced campaign set cannot cover", ""]
    lines += [f"- `{r}`: {why}" for r, why in uncovered] or ["- none"]
    return "\n".join(lines) + "\n"
