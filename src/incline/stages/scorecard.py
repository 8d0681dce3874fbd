"""Stage scorecard: every checked claim of the paper, ours beside the paper's, as Markdown and JSON.

inputs: fits, traces, paper (config/paper_values.yaml), map_reading (config/map_reading.yaml, optional);
outputs: md, json;
params: fits (figure id -> the fit file behind it), setup (the config slice the setup rows read).
"""
import json
from pathlib import Path

import yaml

from incline import output, scorecard
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    paper = yaml.safe_load(Path(inputs["paper"]).read_text())
    fits = {fig: load_netcdf(path, "fit") for fig, path in params["fits"].items()}
    traces = [load_netcdf(path, "trace") for path in paths(inputs.get("traces", []))]
    reading = yaml.safe_load(Path(inputs["map_reading"]).read_text()) if "map_reading" in inputs else None
    markdown, record = scorecard.build(fits, traces, paper, params.get("setup"), reading)
    output.write_text(outputs["md"], markdown)
    output.write_text(outputs["json"], json.dumps(record, indent=2, sort_keys=True, default=float) + "\n")
