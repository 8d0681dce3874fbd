"""Stage calibration_result: the calibration's outcome, from its steps and the verdicts on its points.

inputs: steps (each iteration's step YAML, in order), checks (the verdict on each iteration's point, the
start's first and the last proposal's last); outputs: result (YAML); params: protocol (config
`calibration.gauss_newton`).
The adopted point is the last centre: the simulated point with the lowest loss. Its σ and the bands of
its rows come from the last step taken from it, or where it is the last proposal, from the step that
proposed it (the covariance of the fit there).
"""
import yaml

from incline import output
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    protocol = params["protocol"]
    steps = [yaml.safe_load(open(path).read()) for path in paths(inputs["steps"])]
    checks = [yaml.safe_load(open(path).read()) for path in paths(inputs["checks"])]
    centre = checks[-1]["centre"]
    at = [steps[0]["at"]] + [s["values"] for s in steps]          # the point of iteration k
    fit = ([s for s in steps if s["centre"] == centre] or steps)[-1]   # the last proposal accepted: its own step
    result = {
        "converged": bool(steps[-1]["converged"]),
        "steps": len(steps),
        "adopted_iteration": centre,
        "adopted": dict(at[centre]),
        "loss_adopted": checks[-1]["centre_loss"],
        "sigma": fit["sigma_values"],
        "path": [{"iteration": c["iteration"], "loss_simulated": c["loss"], "accepted": c["accepted"],
                  "damping": steps[k]["damping"] if k < len(steps) else None,
                  "loss_predicted_next": steps[k]["loss_predicted"] if k < len(steps) else None,
                  "step_from": steps[k]["centre"] if k < len(steps) else None, "at": dict(at[k])}
                 for k, c in enumerate(checks)],
        "rows": {r: {"simulated": checks[centre]["rows"].get(r), "band": v["band"], "paper": v["paper"],
                     "tolerance": v["tolerance"],
                     "role": "calibration" if r in protocol["targets"] else "validation"}
                 for r, v in fit["predicted"].items()},
        "protocol": protocol,
    }
    output.write_text(outputs["result"], yaml.safe_dump(result, sort_keys=False))
    log.info("calibration: %d steps (%s), adopted iteration %d, loss %.3g; losses %s", len(steps),
             "converged" if result["converged"] else "not converged", centre, result["loss_adopted"],
             " -> ".join(f"{c['loss']:.3g}{'' if c['accepted'] else ' (rejected)'}" for c in checks))
