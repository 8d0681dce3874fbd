"""Setup rows: where the configuration departs from the paper's apparatus, statistics and grids.

Public: config_slice(config), setup_rows(paper_values, setup). setup is config_slice's result, the
config's part the scorecard reads:
  {"beds": config beds, "engines": config engines, "campaigns": {figure id: its campaign},
   "traces": {figure id: its traces entry}}
(None: no configuration given, every setup row "not run"). A row "matches" when our setting equals the
paper's (within TOLERANCES["setup_rel"]) and "departs" otherwise, with ours stated either way.
"""
from incline.config import engine_settings

from .rows import row
from .tolerances import TOLERANCES

EXPERIMENT_FIGURES = ("fig01", "fig02", "fig04", "fig05", "fig06", "fig07", "fig08")   # dem3d, the sand surface
MD_FIGURE, TRACE_FIGURE = "fig09", "fig10"


def _show(entry):
    if isinstance(entry, dict):
        return ", ".join(f"{k}: {v}" for k, v in entry.items() if k not in ("where", "note")) or str(entry)
    return str(entry)


def _num(v):
    return f"{float(v):g}"


def _same(a, b):
    """Two lists of numbers equal as sets, within the setup tolerance."""
    a, b = sorted(float(x) for x in a), sorted(float(x) for x in b)
    return len(a) == len(b) and all(abs(x - y) <= TOLERANCES["setup_rel"] * max(abs(x), abs(y), 1e-12)
                                    for x, y in zip(a, b, strict=True))


def _row(rid, claim, paper, ours, same, units="", note=""):
    status = "not run" if ours is None else ("matches" if same else "departs")
    return row(rid, "setup", claim, paper, ours, units, "equal to the paper's", status=status, note=note)


def _values(campaigns, figs, key):
    return [v for fig in figs if fig in campaigns for v in campaigns[fig].get(key, [])]


def _range(lo, hi):
    return _num(lo) if float(lo) == float(hi) else f"{_num(lo)}–{_num(hi)}"


def _span(values):
    return _range(min(values), max(values)) if values else None


def _contact(setup, bed):
    """The dem3d settings balls on `bed` get: the engine's, overridden by the bed's `contact:` mapping."""
    return engine_settings(setup, "dem3d", bed)


def _beds(campaigns, figs):
    return sorted({campaigns[fig]["bed"] for fig in figs if fig in campaigns})


def _apparatus(pv, setup):
    """The paper's Sec. II setup against the config's beds, engines and campaigns."""
    s = pv.get("setup", {})
    if setup is None:
        return [_row(f"setup.{key}", key, _show(entry), None, False) for key, entry in s.items()]
    beds, camps = setup["beds"], setup["campaigns"]
    exp_beds = _beds(camps, EXPERIMENT_FIGURES)
    md_beds = _beds(camps, (MD_FIGURE,))
    rows = []
    g = s["grain_radius_mm"]
    radii = {b: (beds[b]["r_min_mm"], beds[b]["r_max_mm"]) for b in exp_beds}
    rows.append(_row("setup.grain_radius_mm", "grain radii of the experiments' surface", _show(g),
                     "; ".join(f"{b}: {_range(lo, hi)}" for b, (lo, hi) in radii.items()) or None,
                     all(_same(r, (g["min"], g["max"])) for r in radii.values()), "mm",
                     note="the beds of " + ", ".join(EXPERIMENT_FIGURES)))
    fr = s["surface_fraction"]
    fractions = {b: beds[b]["fraction"] for b in exp_beds}
    rows.append(_row("setup.surface_fraction", "surface fraction (compacity)", _show(fr),
                     "; ".join(f"{b}: {_num(f)}" for b, f in fractions.items()) or None,
                     all(_same([f], [fr["value"]]) for f in fractions.values())))
    for key, field, claim, units in (("ball_diameter_mm", "D_mm", "ball diameters", "mm"),
                                     ("theta_range_deg", "theta_deg", "inclinations", "degree")):
        values = _values(camps, EXPERIMENT_FIGURES, field)
        span = _span(values)
        rows.append(_row(f"setup.{key}", claim, _show(s[key]), span,
                         span is not None and _same([min(values), max(values)], [s[key]["min"], s[key]["max"]]),
                         units))
    n = [camps[f]["n_balls"] for f in EXPERIMENT_FIGURES if f in camps]
    rows.append(_row("setup.balls_per_setting", "balls per (D, θ, X_i)", _show(s["balls_per_setting"]),
                     _span(n), bool(n) and _same(set(n), [s["balls_per_setting"]["value"]])))
    md_d = {b: (2 * beds[b]["r_min_mm"], 2 * beds[b]["r_max_mm"]) for b in md_beds}
    rows.append(_row("setup.md_bed_grain_diameter_mm", "the MD bed's grain diameter",
                     _show(s["md_bed_grain_diameter_mm"]),
                     "; ".join(f"{b}: {_range(lo, hi)}" for b, (lo, hi) in md_d.items()) or None,
                     all(_same(d, [s["md_bed_grain_diameter_mm"]["value"]] * 2) for d in md_d.values()), "mm"))
    for key, field, claim in (("md_restitution", "e_n", "the MD's normal restitution"),
                              ("md_friction", "mu", "the MD's friction coefficient")):
        values = {b: _contact(setup, b).get(field) for b in md_beds}
        rows.append(_row(f"setup.{key}", claim, _show(s[key]),
                         "; ".join(f"{b}: {_num(v)}" for b, v in values.items()) or None,
                         all(_same([v], [s[key]["value"]]) for v in values.values())))
    md_n = [camps[MD_FIGURE]["n_balls"]] if MD_FIGURE in camps else []
    rows.append(_row("setup.md_balls_per_speed", "MD balls per launch speed", _show(s["md_balls_per_speed"]),
                     _span(md_n), bool(md_n) and _same(md_n, [s["md_balls_per_speed"]["value"]])))
    return rows + _model_choices(setup, exp_beds + [b for b in md_beds if b not in exp_beds])


def _model_choices(setup, beds):
    """Mechanisms the paper does not have, where the config turns them on: rows only where they are on."""
    rows = []
    for bed in beds:
        spec, contact = setup["beds"][bed], _contact(setup, bed)
        if spec.get("height_jitter_mm", 0.0):
            rows.append(_row(f"setup.height_jitter_mm.{bed}", f"grain height jitter on bed {bed}",
                             "none: one layer of grains on a plane", _num(spec["height_jitter_mm"]), False, "mm",
                             note="stands in for irregular grains and the glue's depth"))
        if contact.get("mu_roll", 0.0):
            rows.append(_row(f"setup.rolling_resistance.{bed}", f"rolling resistance on bed {bed}",
                             "none (the MD has e_n and μ only)",
                             f"mu_roll: {_num(contact['mu_roll'])}, roll_lever: {contact.get('roll_lever', 'ball')}",
                             False, note="a model of the glued bed's loss, set by the calibration"))
        if spec.get("contact"):
            rows.append(_row(f"setup.contact.{bed}", f"contact properties of bed {bed}",
                             "not given for the glued sand; the MD: e_n 0.6, μ 0.13",
                             ", ".join(f"{k}: {v}" for k, v in sorted(spec["contact"].items())), False,
                             note="overrides engines.dem3d for balls on this bed"))
    return rows


def _grids(pv, setup):
    """The grids the paper names (Figs. 1, 5, 6, 8–10, Table I) against the campaigns that draw them."""
    camps = {} if setup is None else setup["campaigns"]
    traces = {} if setup is None else setup["traces"]

    def field(fig, key, scale=1.0):
        c = camps.get(fig)
        return None if c is None or key not in c else [float(v) * scale for v in c[key]]

    spec = pv["transition"]["theta_T_independent_of_Vi"]
    tv = traces.get(TRACE_FIGURE, {}).get("V_i_cm_s")
    checks = [
        ("histograms.D_mm", pv["histograms"]["D_mm"], field("fig01", "D_mm")),
        ("histograms.Xi_mm", pv["histograms"]["Xi_mm"], field("fig01", "Xi_cm", 10.0)),
        ("energy.theta_deg", pv["energy"]["theta_deg"], field("fig08", "theta_deg")),
        ("energy.fantasmitas_Xi_cm", pv["energy"]["fantasmitas_Xi_cm"], field("fig06", "Xi_cm")),
        ("table1.theta_deg", pv["table1"]["theta_deg"], field("table1", "theta_deg") or field("fig08", "theta_deg")),
        ("md.D", pv["md"]["D"], field(MD_FIGURE, "D_mm")),
        ("md.theta_deg", pv["md"]["theta_deg"], field(MD_FIGURE, "theta_deg")),
        ("md.start_speeds_cm_s", pv["md"]["start_speeds_cm_s"], None if tv is None else [float(v) for v in tv]),
    ]
    rows = []
    for rid, paper, ours in checks:
        value = paper["value"] if isinstance(paper, dict) else paper
        want = value if isinstance(value, list) else [value]
        rows.append(_row(rid, f"grid: {rid}", _show(paper), None if ours is None else ", ".join(map(_num, ours)),
                         ours is not None and _same(ours, want)))
    c = camps.get("fig05")
    ours = None
    same = False
    if c is not None and "Xi_cm" in c:
        th = c["theta_deg"]
        ours = (f"Xi_cm: {', '.join(map(_num, c['Xi_cm']))}, D_mm: {', '.join(map(_num, c['D_mm']))}, "
                f"balls: {c['n_balls']}, theta_deg: {_num(min(th))}–{_num(max(th))} ({len(th)})")
        t = spec["theta_deg"]
        same = (_same(c["Xi_cm"], spec["Xi_cm"]) and _same(c["D_mm"], [spec["D_mm"]])
                and c["n_balls"] == spec["balls"] and len(th) == t["count"]
                and _same([min(th), max(th)], [t["min"], t["max"]]))
    rows.append(_row("transition.theta_T_independent_of_Vi", "grid: transition.theta_T_independent_of_Vi",
                     _show(spec), ours, same))
    return rows


def config_slice(config):
    """The config's beds, engines, and each figure's campaign or traces entry, by figure id."""
    figures = config.get("figures", {})
    return {"beds": config["beds"], "engines": config["engines"],
            "campaigns": {fig: config["campaigns"][spec["campaign"]] for fig, spec in figures.items()
                          if "campaign" in spec},
            "traces": {fig: config["traces"][spec["traces"]] for fig, spec in figures.items() if "traces" in spec}}


def setup_rows(pv, setup):
    return _apparatus(pv, setup) + _grids(pv, setup)
