"""Stage bed_figure: a bed's picture and its diagnostics (fraction, g(r), ψ6, empty circles).

inputs: bed, paper (config/paper_values.yaml: the paper's fraction and radii); outputs: png, pdf; params: none.
"""
from incline import bed_diagnostics, beds, figures
from incline.figures import bed_diagnostics as bed_plot
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    bed = beds.load(inputs["bed"])
    figure = bed_plot.plot(bed, bed_diagnostics.diagnose(bed), paper=figures.read_paper_values(inputs["paper"]))
    figures.save(figure, outputs["png"], outputs["pdf"])
