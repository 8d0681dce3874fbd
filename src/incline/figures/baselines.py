"""Render every figure from the committed test data, and (re)write the baseline images on purpose.

    python -m incline.figures.baselines tests/data tests/baseline [FIG_ID ...]

CASES says which test files and options each figure id is drawn from (tests/data is made by
tests/data/make_test_data.py); every figure also gets `paper`, config/paper_values.yaml parsed, as the
workflow's figure stages hand it over. tests/figures/test_figures.py compares the same renderings with the
baselines; run this command only when a figure is meant to change, and look at the new images.
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import xarray as xr  # noqa: E402

from incline.figures import FIGURES, plot_function, read_paper_values, save  # noqa: E402

PAPER_VALUES = Path(__file__).resolve().parents[3] / "config" / "paper_values.yaml"
TRACES = ["trace_Vi20", "trace_Vi30", "trace_Vi40"]
REGIME_CAMPAIGNS = ["alpha", "alpha_bds2d", "median", "two_speeds", "runup", "speeds", "md_energy"]

# figure id -> (kind, campaign or files, options), kind: "campaign", "cube", "traces", "runs" (traces over
# the test bed), "fits" or "bed"
CASES = {
    "fig01": ("campaign", "histograms", {}),
    "fig02": ("campaign", "alpha", {}),
    "fig03": ("campaign", "alpha_bds2d", {}),
    "fig04": ("campaign", "median", {}),
    "fig05": ("campaign", "two_speeds", {}),
    "fig06": ("campaign", "runup", {}),
    "fig07": ("campaign", "runup", {}),
    "fig08": ("campaign", "speeds", {}),
    "fig09": ("campaign", "md_energy", {}),
    "fig10": ("traces", TRACES, {}),
    "fig11": ("traces", TRACES, {}),
    "fig12": ("traces", TRACES, {}),
    "regime_map": ("fits", REGIME_CAMPAIGNS, {}),
    "energy_ledger": ("cube", "energy_ledger", {}),
    "bed": ("bed", "sand_patch", {}),
    "single_runs": ("runs", TRACES, {}),
}


def inputs(fig_id, data_dir, paper=None):
    """The positional arguments of figure fig_id's plot(), loaded from data_dir, and its options, with
    paper (default: config/paper_values.yaml parsed) among them."""
    data_dir = Path(data_dir)
    kind, source, options = CASES[fig_id]
    if kind == "campaign":
        args = (xr.load_dataset(data_dir / "cubes" / f"{source}.nc"),
                xr.load_dataset(data_dir / "fits" / f"{source}.nc"))
    elif kind == "cube":
        args = (xr.load_dataset(data_dir / "cubes" / f"{source}.nc"),)
    elif kind in ("traces", "runs"):
        args = ([xr.load_dataset(data_dir / "traces" / f"{name}.nc") for name in source],)
        if kind == "runs":
            options = dict(options, bed=xr.load_dataset(data_dir / "beds" / "sand_patch.nc"))
    elif kind == "fits":
        args = ({name: xr.load_dataset(data_dir / "fits" / f"{name}.nc") for name in source},)
    else:
        args = (xr.load_dataset(data_dir / "beds" / f"{source}.nc"),
                xr.load_dataset(data_dir / "beds" / f"{source}_diagnostics.nc"))
    options = dict(options, paper=read_paper_values(PAPER_VALUES) if paper is None else paper)
    return args, options


def render(fig_id, data_dir, paper=None):
    """Figure fig_id drawn from the test data in data_dir (with paper, default paper_values.yaml)."""
    args, options = inputs(fig_id, data_dir, paper)
    return plot_function(fig_id)(*args, **options)


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    data_dir, out_dir, ids = Path(argv[0]), Path(argv[1]), argv[2:] or list(FIGURES)
    unknown = [i for i in ids if i not in FIGURES]
    if unknown:
        print(f"unknown figure ids {unknown}; known: {list(FIGURES)}", file=sys.stderr)
        return 2
    for fig_id in ids:
        save(render(fig_id, data_dir), out_dir / f"{fig_id}.png")
        print(f"wrote {out_dir / f'{fig_id}.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
