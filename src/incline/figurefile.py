"""The figure stage's file handling: load the datasets a figure needs, draw it, save it.

Public: paper_figure, regime_map, bed_figure. The plotting functions themselves read no files.
"""
import xarray as xr

from incline import bed_diagnostics, beds, figures


def paper_figure(fig, inputs, options, png, pdf):
    """Draw paper figure `fig` from its cube and fit, or from its traces."""
    plot = figures.plot_function(fig)
    if "traces" in inputs:
        traces = [inputs["traces"]] if isinstance(inputs["traces"], str) else inputs["traces"]
        figure = plot([xr.load_dataset(path) for path in traces], **options)
    else:
        figure = plot(xr.load_dataset(inputs["cube"]), xr.load_dataset(inputs["fit"]), **options)
    figures.save(figure, png, pdf)


def regime_map(fit_paths, png, pdf):
    fits = {name: xr.load_dataset(path) for name, path in fit_paths.items()}
    figure = figures.plot_function("regime_map")(fits)
    figures.save(figure, png, pdf)


def bed_figure(bed_path, png, pdf):
    bed = beds.load(bed_path)
    figures.save(figures.plot_function("bed")(bed, bed_diagnostics.diagnose(bed)), png, pdf)
