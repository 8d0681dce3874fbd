"""The paper's figures (and four it lacks), one module per figure, each with one plot(...) -> Figure.

Public: FIGURES (figure id -> module name), plot_function(fig_id), style(), save(fig, png, pdf),
read_paper_values(path). A plot function takes the datasets (cube, fit, traces, bed), plain options
and `paper` (the parsed config/paper_values.yaml, drawn as the paper layer), reads no files,
and draws in the one style sheet of the repository, incline.mplstyle. Data are SI; axes show the
paper's units (mm, cm, degree, cm/s, cm^-1). save() writes deterministic bytes atomically.
"""
import contextlib
import datetime
import importlib
import os
from pathlib import Path

import yaml

from incline import output

STYLE_PATH = Path(__file__).with_name("incline.mplstyle")

FIGURES = {
    "fig01": "stopping_histograms",
    "fig02": "alpha_vs_theta",
    "fig03": "alpha_vs_theta",
    "fig04": "median_vs_theta",
    "fig05": "median_two_speeds",
    "fig06": "distributions_vs_runup",
    "fig07": "mean_vs_runup",
    "fig08": "mean_vs_speed",
    "fig09": "md_mean_vs_energy",
    "fig10": "collision_spacing",
    "fig11": "distance_vs_time",
    "fig12": "velocity_vs_time",
    "regime_map": "regime_map",
    "energy_ledger": "energy_ledger",
    "bed": "bed_diagnostics",
    "single_runs": "top_and_side_views",
}


def plot_function(fig_id):
    """The plot(...) function that draws figure fig_id (a key of FIGURES)."""
    return importlib.import_module(f"{__name__}.{FIGURES[fig_id]}").plot


def read_paper_values(path):
    """config/paper_values.yaml parsed: what every plot() takes as its `paper`."""
    return yaml.safe_load(Path(path).read_text())


@contextlib.contextmanager
def style():
    """Apply the repository's style sheet (and only it) for the duration of the block."""
    import matplotlib.style  # here, not at the top: the Snakefile imports FIGURES at every start

    with matplotlib.rc_context():
        matplotlib.style.use("default")
        matplotlib.style.use(STYLE_PATH)
        yield


def _metadata(fmt):
    # Without these the files carry the matplotlib version and the time of the run.
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if fmt == "png":
        return {"Software": None}
    if fmt == "pdf":
        date = (datetime.datetime.fromtimestamp(int(epoch), tz=datetime.UTC)
                if epoch else None)
        return {"Creator": None, "Producer": None, "CreationDate": date}
    if fmt == "svg":
        date = (datetime.datetime.fromtimestamp(int(epoch), tz=datetime.UTC).isoformat()
                if epoch else None)
        return {"Creator": None, "Date": date}
    return None


def _write_atomic(fig, path, fmt):
    with output.atomic(path) as tmp, open(tmp, "wb") as handle:
        fig.savefig(handle, format=fmt, metadata=_metadata(fmt))


def _freeze_layout(fig):
    # Constrained layout runs again at every draw, starting from the last one's positions, so two
    # saves of one figure can differ by a pixel. Lay out once, then keep those positions.
    if fig.get_layout_engine() is not None:
        fig.draw_without_rendering()
        fig.set_layout_engine("none")


def save(fig, path_png, path_pdf=None, path_svg=None):
    """Write fig as PNG (and optionally PDF, SVG) with fixed dpi and metadata, atomically.

    The same figure saved twice gives identical bytes: the layout is computed once, on the first
    save, and then kept. A PDF's CreationDate is SOURCE_DATE_EPOCH
    when that is set, and absent otherwise.
    """
    with style():
        _freeze_layout(fig)
        for path, fmt in ((path_png, "png"), (path_pdf, "pdf"), (path_svg, "svg")):
            if path is not None:
                _write_atomic(fig, path, fmt)
