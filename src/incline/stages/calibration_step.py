"""Stage calibration_step: one Gauss–Newton step of the calibration, from the centre's map.

inputs: jacobian (the map at the centre), check (the verdict on this iteration's point: the centre and
the damping), draws (optional: the first map, with the spread over the bed's draws); outputs: step (YAML);
params: protocol (config `calibration.gauss_newton`), parameters (config `sensitivity.parameters`), iteration.
The YAML holds the loss simulated at the centre, the step in map steps ± its σ (the bounded Gauss–Newton
step times the verdict's damping), whether the full step has converged, the config values it proposes (and as a nested
config fragment), and the linearised prediction with its band for every row of the map.
"""
import json
import math

import numpy as np
import yaml

from incline import output
from incline.calibration import gauss_newton
from incline.calibration.candidates import set_path
from incline.inputs import load_netcdf
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    ds = load_netcdf(inputs["jacobian"], "sensitivity map", ("change_central", "default_value"))
    protocol, specs = params["protocol"], params["parameters"]
    names = list(protocol["parameters"])
    settings = {p: json.loads(str(ds["default_setting"].sel(parameter=p).values)) for p in names}
    for p in names:
        specs[p] = dict(specs[p], x0={path: settings[p][path] for path in specs[p]["paths"]})
    verdict = yaml.safe_load(open(inputs["check"]).read())
    damping = float(verdict["damping"])
    bounds = gauss_newton.step_bounds(protocol["parameters"], specs, names)
    draw_sd = None
    if inputs.get("draws"):
        first = load_netcdf(inputs["draws"], "sensitivity map", ("draw_sd",))
        draw_sd = dict(zip((str(r) for r in first["row"].values), first["draw_sd"].values.tolist(), strict=True))
    out = gauss_newton.step(ds, protocol["targets"], names, bounds, damping, draw_sd)
    values = gauss_newton.parameter_values(specs, names, out["delta"])
    sd = np.sqrt(np.diag(out["covariance"]))
    plus = gauss_newton.parameter_values(specs, names, out["delta"] + sd)
    minus = gauss_newton.parameter_values(specs, names, out["delta"] - sd)
    done = gauss_newton.converged(out, protocol.get("min_gain", 1.0))
    result = {
        "iteration": int(params["iteration"]),
        "centre": int(verdict["centre"]), "damping": damping,
        "map": inputs["jacobian"], "map_commit": ds.attrs.get("git_commit", ""),
        "at": {path: float(v) for p in names for path, v in settings[p].items()},
        "loss_at_point": out["loss_before"], "loss_predicted": out["loss_predicted"],
        "loss_predicted_full": out["loss_predicted_full"],
        "converged": done,
        "draw_spread": {r: _num(v) for r, v in (draw_sd or {}).items() if r in protocol["targets"]},
        "step_in_map_steps": {p: {"delta": float(d), "full": float(f), "sigma": float(s),
                                  "bounds": [_num(b) for b in bounds[p]]}
                              for p, d, f, s in zip(names, out["delta"], out["delta_full"], sd, strict=True)},
        "values": {path: float(v) for path, v in values.items()},
        "sigma_values": {path: abs(float(plus[path]) - float(minus[path])) / 2 for path in values},
        "config_fragment": _fragment(values),
        "predicted": {r: {"value": _num(out["predicted"][r]), "band": _num(out["band"][r]),
                          "at_point": _num(float(ds["default_value"].sel(row=r))),
                          "paper": _num(float(ds["paper"].sel(row=r))),
                          "tolerance": _num(float(ds["tolerance"].sel(row=r)))}
                      for r in out["predicted"]},
        "protocol": protocol,
    }
    output.write_text(outputs["step"], yaml.safe_dump(result, sort_keys=False))
    log.info("Gauss-Newton step %d from centre %d (damping %g): loss %.3g -> %.3g predicted (%s); %s",
             result["iteration"], result["centre"], damping, out["loss_before"],
             out["loss_predicted"], "converged" if done else "not converged",
             ", ".join(f"{p} {d:+.3f} ± {s:.3f} steps" for p, d, s in zip(names, out["delta"], sd, strict=True)))


def _num(x):
    return None if not math.isfinite(x) else float(x)


def _fragment(values):
    """The proposal as nested config, to paste over the config's own values."""
    fragment = {}
    for path, value in values.items():
        set_path(fragment, path, float(value))
    return fragment
