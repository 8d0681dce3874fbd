"""Stage bed_figure: a bed's picture and its diagnostics (fraction, g(r), ψ6, empty circles).

inputs: bed; outputs: png, pdf; params: none.
"""
from incline import bed_diagnostics, beds, figures
from incline.figures import bed_diagnostics as bed_plot
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    bed = beds.load(inputs["bed"])
    figures.save(bed_plot.plot(bed, bed_diagnostics.diagnose(bed)), outputs["png"], outputs["pdf"])
