"""The figure stage's file handling: load the datasets a figure needs, draw it, save it.

Public: paper_figure, regime_map, bed_figure. The plotting functions themselves read no files.
"""
import importlib

import xarray as xr

from incline import bed_diagnostics, beds, figures


def _module(name):
    return importlib.import_module(f"incline.figures.{name}")


def paper_figure(fig, inputs, options, png, pdf):
    """Draw paper figure `fig` from its cube and fit, or from its traces."""
    module = _module(figures.FIGURES[fig])
    if "traces" in inputs:
        traces = inputs["traces"]
        figure = module.plot([xr.load_dataset(p) for p in ([traces] if isinstance(traces, str) else traces)],
                             **options)
    else:
        figure = module.plot(xr.load_dataset(inputs["cube"]), xr.load_dataset(inputs["fit"]), **options)
    figures.save(figure, png, pdf)


def regime_map(fit_paths, png, pdf):
    figure = _module("regime_map").plot({name: xr.load_dataset(path) for name, path in fit_paths.items()})
    figures.save(figure, png, pdf)


def bed_figure(bed_path, png, pdf):
    bed = beds.load(bed_path)
    figures.save(_module("bed_diagnostics").plot(bed, bed_diagnostics.diagnose(bed)), png, pdf)
