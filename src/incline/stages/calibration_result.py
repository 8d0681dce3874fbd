"""Stage calibration_result: the iterated Gauss–Newton search's outcome, from its steps and its last check.

inputs: steps (each iteration's step YAML, in order), check (the sensitivity-point file simulated at the
last step's proposal); outputs: result (YAML); params: protocol (config `calibration.gauss_newton`).
Every point the search visited has a simulated loss (an iteration's map point, or the check); the one
with the lowest is adopted, with the last step's σ and bands.
"""
import math

import yaml

from incline import output
from incline.calibration import gauss_newton
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    protocol = params["protocol"]
    targets, penalty = protocol["targets"], float(protocol.get("missing_penalty", 100))
    steps = [yaml.safe_load(open(path).read()) for path in paths(inputs["steps"])]
    check = load_netcdf(inputs["check"], "sensitivity point")
    visited = [{"iteration": s["iteration"], "at": s["at"], "loss_simulated": s["loss_at_point"],
                "rows": {r: v["at_point"] for r, v in s["predicted"].items()}} for s in steps]
    rows = {r: _num(float(check[r].values)) for r in steps[-1]["predicted"] if r in check}
    visited.append({"iteration": steps[-1]["iteration"] + 1, "at": steps[-1]["values"],
                    "loss_simulated": gauss_newton.loss(rows, targets, penalty), "rows": rows})
    best = min(visited, key=lambda v: (v["loss_simulated"], v["iteration"]))
    last = steps[-1]
    result = {
        "converged": bool(last["converged"]),
        "iterations": len(steps),
        "adopted_iteration": best["iteration"],
        "adopted": best["at"],
        "loss_adopted": best["loss_simulated"],
        "sigma": last["sigma_values"],
        "path": [{"iteration": v["iteration"], "loss_simulated": v["loss_simulated"],
                  "loss_predicted_next": steps[i]["loss_predicted"] if i < len(steps) else None,
                  "at": v["at"]} for i, v in enumerate(visited)],
        "rows": {r: {"simulated": best["rows"].get(r), "band": last["predicted"][r]["band"],
                     "paper": last["predicted"][r]["paper"], "tolerance": last["predicted"][r]["tolerance"],
                     "role": "calibration" if r in targets else "validation"}
                 for r in last["predicted"]},
        "protocol": protocol,
    }
    output.write_text(outputs["result"], yaml.safe_dump(result, sort_keys=False))
    log.info("calibration: %d iterations (%s), adopted iteration %d, loss %.3g; path %s", len(steps),
             "converged" if result["converged"] else "not converged", best["iteration"], best["loss_simulated"],
             " -> ".join(f"{v['loss_simulated']:.3g}" for v in visited))


def _num(x):
    return None if not math.isfinite(x) else float(x)
