"""Stage energy_ledger: the energy lost per cm by channel vs D (a figure beyond the paper), from one
campaign's cube that carries the energy ledger, beside the paper's Table I K.

inputs: cube, paper (config/paper_values.yaml); outputs: png, pdf; params: options (plain keywords of
incline.figures.energy_ledger.plot).
"""
from pathlib import Path

import yaml

from incline import figures
from incline.figures import energy_ledger
from incline.inputs import load_netcdf
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    table1 = yaml.safe_load(Path(inputs["paper"]).read_text())["table1"]
    paper_K = {float(row["D_mm"]): float(row["K_m_s2"]) for row in table1["rows"]}
    figure = energy_ledger.plot(load_netcdf(inputs["cube"], "cube"), paper_K=paper_K,
                                paper_theta=float(table1["theta_deg"]), **params["options"])
    figures.save(figure, outputs["png"], outputs["pdf"])
