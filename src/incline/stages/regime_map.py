"""Stage regime_map: the regimes (A trapped, B steady motion, C bouncing) of every campaign's points.

inputs: fits (one per campaign), paper (config/paper_values.yaml, the paper layer);
outputs: png, pdf; params: campaigns (their names, in the order of fits).
"""

from incline import figures
from incline.figures import regime_map
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    named = zip(params["campaigns"], paths(inputs["fits"]), strict=True)
    fits = {name: load_netcdf(path, "fit") for name, path in named}
    figure = regime_map.plot(fits, paper=figures.read_paper_values(inputs["paper"]))
    figures.save(figure, outputs["png"], outputs["pdf"])
