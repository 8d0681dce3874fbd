"""Stage calibration_check: the verdict on the point one calibration iteration simulates.

inputs: point (the iteration's base sensitivity point: the start, or the last step's proposal),
previous (the verdict on the iteration before; absent for the start); outputs: check (YAML);
params: protocol (config `calibration.gauss_newton`), iteration.
The point's loss over the protocol's targets (gauss_newton.loss) decides, by gauss_newton.judge,
whether it becomes the centre the next step is taken from, and the damping that step gets.
"""
import math

import yaml

from incline import output
from incline.calibration import gauss_newton
from incline.inputs import load_netcdf
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    protocol = params["protocol"]
    targets = protocol["targets"]
    ds = load_netcdf(inputs["point"], "sensitivity point")
    rows = {r: float(ds[r].values) for r in list(targets) + list(protocol.get("band_rows", [])) if r in ds}
    loss = gauss_newton.loss(rows, targets, float(protocol.get("missing_penalty", 100)))
    previous = yaml.safe_load(open(inputs["previous"]).read()) if inputs.get("previous") else None
    verdict = gauss_newton.judge(int(params["iteration"]), loss, previous)
    verdict["rows"] = {r: None if not math.isfinite(v) else v for r, v in rows.items()}
    verdict["reasons"] = {r: ds.attrs[f"reason_{r}"] for r in rows if f"reason_{r}" in ds.attrs}
    verdict["settings"] = ds.attrs.get("overrides", "")
    output.write_text(outputs["check"], yaml.safe_dump(verdict, sort_keys=False))
    log.info("iteration %d: loss %.3g (%s); centre %d at loss %.3g, damping %g", verdict["iteration"], loss,
             "accepted" if verdict["accepted"] else "rejected", verdict["centre"], verdict["centre_loss"],
             verdict["damping"])
