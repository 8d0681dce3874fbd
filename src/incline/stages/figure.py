"""Stage figure: one of the paper's figures, from its campaign's cube and fit or from its traces.

inputs: cube and fit, or traces; outputs: png, pdf; params: fig (its id), options (plain keywords
of its plot function). The plot module is picked by id at run time, so the rule names it as a code root.
"""
import xarray as xr

from incline import figures
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    plot = figures.plot_function(params["fig"])
    if "traces" in inputs:
        figure = plot([xr.load_dataset(path) for path in paths(inputs["traces"])], **params["options"])
    else:
        figure = plot(xr.load_dataset(inputs["cube"]), xr.load_dataset(inputs["fit"]), **params["options"])
    figures.save(figure, outputs["png"], outputs["pdf"])
