"""Stage calibration_step: one Gauss–Newton step of the calibration on the sensitivity map's Jacobian.

inputs: jacobian (results/sensitivity/jacobian.nc); outputs: step (YAML); params: protocol (config
`calibration.gauss_newton`), parameters (config `sensitivity.parameters`).
The YAML holds the step in map steps ± its σ, the config values it means, the linearised prediction
with its band for every row of the map, and an overlay that evaluates the proposal with the map's own
conditions and seeds (`snakemake --cores 2 <output_dir>/points/base.nc --configfile <overlay>`).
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
    bounds = {p: tuple(v) for p, v in protocol["parameters"].items()}
    out = gauss_newton.step(ds, protocol["targets"], names, bounds)
    settings = {p: json.loads(str(ds["default_setting"].sel(parameter=p).values)) for p in names}
    for p in names:
        specs[p] = dict(specs[p], x0={path: settings[p][path] for path in specs[p]["paths"]})
    values = gauss_newton.parameter_values(specs, names, out["delta"])
    sd = np.sqrt(np.diag(out["covariance"]))
    result = {
        "map": inputs["jacobian"], "map_commit": ds.attrs.get("git_commit", ""),
        "protocol": protocol,
        "loss_at_default": out["loss_before"], "loss_predicted": out["loss_predicted"],
        "step_in_map_steps": {p: {"delta": float(d), "sigma": float(s)}
                              for p, d, s in zip(names, out["delta"], sd, strict=True)},
        "values": {path: float(v) for path, v in values.items()},
        "predicted": {r: {"value": _num(out["predicted"][r]), "band": _num(out["band"][r]),
                          "paper": _num(float(ds["paper"].sel(row=r))),
                          "tolerance": _num(float(ds["tolerance"].sel(row=r)))}
                      for r in out["predicted"]},
        "overlay": _overlay(values),
    }
    output.write_text(outputs["step"], yaml.safe_dump(result, sort_keys=False))
    log.info("Gauss-Newton step: loss %.3g -> %.3g predicted; %s", out["loss_before"], out["loss_predicted"],
             ", ".join(f"{p} {d:+.3f} steps" for p, d in zip(names, out["delta"], strict=True)))


def _num(x):
    return None if not math.isfinite(x) else float(x)


def _overlay(values):
    """A config overlay that sets the step's values and sends the map run at them to its own folder."""
    overlay = {"sensitivity": {"output_dir": "results/calibration/proposal"}}
    for path, value in values.items():
        set_path(overlay, path, float(value))
    return overlay
