"""Stage table1: Table I (K and V_l per D, a, V_min) from one fit file, beside the paper's values.

inputs: fit, paper (config/paper_values.yaml); outputs: csv, md, tex; params: none.
"""
from pathlib import Path

import yaml

from incline import output, tables
from incline.inputs import load_netcdf
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    paper = yaml.safe_load(Path(inputs["paper"]).read_text())
    texts = tables.table1(load_netcdf(inputs["fit"], "fit"), paper["table1"]["rows"])
    for kind in ("csv", "md", "tex"):
        output.write_text(outputs[kind], texts[kind])
