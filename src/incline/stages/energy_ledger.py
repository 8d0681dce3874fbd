"""Stage energy_ledger: the energy lost per cm by channel vs D (a figure beyond the paper), from one
campaign's cube that carries the energy ledger, beside the paper's Table I K.

inputs: cube, paper (config/paper_values.yaml); outputs: png, pdf; params: options (plain keywords of
incline.figures.energy_ledger.plot).
"""
from incline import figures
from incline.figures import energy_ledger
from incline.inputs import load_netcdf
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    figure = energy_ledger.plot(load_netcdf(inputs["cube"], "cube"), paper=figures.read_paper_values(inputs["paper"]),
                                **params["options"])
    figures.save(figure, outputs["png"], outputs["pdf"])
