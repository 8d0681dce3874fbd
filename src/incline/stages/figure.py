"""Stage figure: one of the paper's figures, from its campaign's cube and fit or from its traces.

inputs: cube and fit, or traces (and a bed, for the single runs' top view); paper
(config/paper_values.yaml, the paper layer); outputs: png, pdf; params: fig (its id), options (plain
keywords of its plot function). The plot module is picked by id at run time, so the rule names it as a
code root.
"""

from incline import beds, figures
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    plot = figures.plot_function(params["fig"])
    options = dict(params["options"], paper=figures.read_paper_values(inputs["paper"]))
    if "bed" in inputs:
        options["bed"] = beds.load(inputs["bed"])
    if "traces" in inputs:
        figure = plot([load_netcdf(path, "trace") for path in paths(inputs["traces"])], **options)
    else:
        figure = plot(load_netcdf(inputs["cube"], "cube"), load_netcdf(inputs["fit"], "fit"), **options)
    figures.save(figure, outputs["png"], outputs["pdf"])
