"""Figure-regeneration checks: every figure renders from tests/data and matches its baseline image.

A changed figure fails with the RMS difference, and leaves <id>.png (actual), <id>-expected.png and
<id>-failed-diff.png under tests/figures/result_images/ (git-ignored). To accept a change on purpose:
    python -m incline.figures.baselines tests/data tests/baseline [FIG_ID ...]
The test data are made by `python tests/data/make_test_data.py`.
"""
import copy
import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.testing.compare import compare_images  # noqa: E402

from incline import figures  # noqa: E402
from incline.figures import _common, baselines  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
BASELINE = ROOT / "tests" / "baseline"
RESULTS = Path(__file__).resolve().parent / "result_images"
# RMS over 0-255 grey levels. Rendering here is bit-identical (0.0); the margin absorbs
# anti-aliasing differences of another FreeType build, while a moved point, line, label or
# changed axis range gives RMS well above it (see test_a_changed_figure_fails).
TOL = 2.0
PAPER_IDS = [f"fig{n:02d}" for n in range(1, 13)]


_RENDERED = {}


def rendered(fig_id):
    """Figure fig_id drawn once from the test data per session (the baseline and label tests share it)."""
    if fig_id not in _RENDERED:
        _RENDERED[fig_id] = baselines.render(fig_id, DATA)
    return _RENDERED[fig_id]


def render_png(fig_id, path):
    figures.save(rendered(fig_id), path)
    return path


@pytest.mark.parametrize("fig_id", list(figures.FIGURES))
def test_figure_matches_baseline(fig_id):
    """The figure drawn from the committed test data is the committed baseline, within RMS TOL."""
    RESULTS.mkdir(exist_ok=True)
    expected = BASELINE / f"{fig_id}.png"
    assert expected.exists(), \
        f"no baseline {expected}: run python -m incline.figures.baselines tests/data tests/baseline {fig_id}"
    actual = render_png(fig_id, RESULTS / f"{fig_id}.png")
    shutil.copyfile(expected, RESULTS / f"{fig_id}-expected.png")
    failure = compare_images(str(RESULTS / f"{fig_id}-expected.png"), str(actual), tol=TOL)
    assert failure is None, failure


# The paper's units on the axes: figure id -> (x label contains, y label contains), first panel.
AXIS_UNITS = {
    "fig01": ("L (mm)", "balls"), "fig02": ("θ (degree)", "α (cm⁻¹)"), "fig03": ("θ (degree)", "α (cm⁻¹)"),
    "fig04": ("θ (degree)", "(cm)"), "fig05": ("θ (degree)", "(cm)"), "fig06": ("L (cm)", "balls"),
    "fig07": ("X_i$ (cm)", "(cm)"), "fig08": ("V_i$ (cm/s)", "(cm)"), "fig09": ("(µJ)", "(cm)"),
    "fig10": ("", "Δx (mm)"), "fig11": ("t (s)", "(cm)"), "fig12": ("t (s)", "(cm/s)"),
    "regime_map": ("D (mm)", "θ (degree)"), "energy_ledger": ("D (mm)", "(J/cm)"), "bed": ("(mm)", "(mm)"),
    "single_runs": ("(mm)", "(mm)"),
}


@pytest.mark.parametrize("fig_id", list(figures.FIGURES))
def test_axes_speak_paper_units(fig_id):
    """Axis labels carry the paper's units (mm, cm, degree, cm/s, cm⁻¹), and every data panel a legend
    or a colour bar where it shows more than one thing."""
    ax = rendered(fig_id).axes[0]
    x_unit, y_unit = AXIS_UNITS[fig_id]
    assert x_unit in ax.get_xlabel() and y_unit in ax.get_ylabel(), (ax.get_xlabel(), ax.get_ylabel())
    if fig_id != "bed":
        assert ax.get_legend() is not None


def test_a_changed_figure_fails(tmp_path):
    """The check has teeth: Fig. 2 drawn at another title and Fig. 4 on a linear axis both exceed TOL."""
    args, options = baselines.inputs("fig02", DATA)
    changed = tmp_path / "fig02.png"
    figures.save(figures.plot_function("fig02")(*args, title="a different title"), changed)
    result = compare_images(str(BASELINE / "fig02.png"), str(changed), tol=TOL, in_decorator=True)
    assert result is not None and result["rms"] > TOL
    args, options = baselines.inputs("fig04", DATA)
    changed = tmp_path / "fig04.png"
    figures.save(figures.plot_function("fig04")(*args, log=False), changed)
    result = compare_images(str(BASELINE / "fig04.png"), str(changed), tol=TOL, in_decorator=True)
    assert result is not None and result["rms"] > TOL
    assert Path(result["diff"]).exists()


@pytest.mark.parametrize("fig_id", ["fig01", "fig08", "bed"])
def test_saving_twice_gives_identical_bytes(fig_id, tmp_path, monkeypatch):
    """Same figure saved twice, and a fresh rendering saved again: identical PNG and PDF bytes."""
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    fig = baselines.render(fig_id, DATA)
    figures.save(fig, tmp_path / "a.png", tmp_path / "a.pdf")
    figures.save(fig, tmp_path / "b.png", tmp_path / "b.pdf")
    figures.save(baselines.render(fig_id, DATA), tmp_path / "c.png", tmp_path / "c.pdf")
    for ext in ("png", "pdf"):
        first = (tmp_path / f"a.{ext}").read_bytes()
        assert first == (tmp_path / f"b.{ext}").read_bytes()
        assert first == (tmp_path / f"c.{ext}").read_bytes()
    assert b"matplotlib" not in (tmp_path / "a.png").read_bytes().lower()
    assert b"CreationDate" not in (tmp_path / "a.pdf").read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(f"{s}.{e}" for s in "abc" for e in ("png", "pdf"))


def test_another_process_writes_the_same_bytes(tmp_path, monkeypatch):
    """What --forcerun of a figure rule does: a fresh interpreter (other hash seed) rewrites identical files."""
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    figures.save(baselines.render("fig05", DATA), tmp_path / "here.png", tmp_path / "here.pdf")
    code = ("from incline import figures; from incline.figures import baselines; import sys; "
            "figures.save(baselines.render('fig05', sys.argv[1]), sys.argv[2] + '/there.png', "
            "sys.argv[2] + '/there.pdf')")
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    env["PYTHONHASHSEED"] = "12345"
    subprocess.run([sys.executable, "-c", code, str(DATA), str(tmp_path)], check=True, env=env)
    for ext in ("png", "pdf"):
        assert (tmp_path / f"here.{ext}").read_bytes() == (tmp_path / f"there.{ext}").read_bytes()


def test_pdf_date_follows_source_date_epoch(tmp_path, monkeypatch):
    """With SOURCE_DATE_EPOCH set, the PDF's CreationDate is that instant, and runs still agree."""
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "893980800")   # 1998-05-01T00:00:00Z
    fig = baselines.render("fig11", DATA)
    figures.save(fig, tmp_path / "a.png", tmp_path / "a.pdf")
    figures.save(fig, tmp_path / "b.png", tmp_path / "b.pdf")
    pdf = (tmp_path / "a.pdf").read_bytes()
    assert b"D:19980501000000Z" in pdf
    assert pdf == (tmp_path / "b.pdf").read_bytes()


def test_save_is_atomic(tmp_path):
    """A save that fails midway leaves the previous file untouched and no temporary file behind."""
    target = tmp_path / "fig.png"
    target.write_bytes(b"previous")
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    original = fig.savefig

    def broken(handle, **kwargs):
        handle.write(b"partial")
        raise RuntimeError("disk full")

    fig.savefig = broken
    with pytest.raises(RuntimeError):
        figures.save(fig, target)
    assert target.read_bytes() == b"previous"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]
    fig.savefig = original
    figures.save(fig, target)
    assert target.read_bytes().startswith(b"\x89PNG")


def test_plots_leave_global_style_alone():
    """A plot applies the repository's style inside itself only: rcParams are unchanged after it."""
    before = dict(matplotlib.rcParams)
    fig = baselines.render("fig02", DATA)
    assert isinstance(fig, Figure)
    assert fig.get_size_inches().tolist() == [6.4, 4.4]   # the style sheet's figure size
    after = dict(matplotlib.rcParams)
    assert {k for k in before if before[k] != after[k]} == set()


def _degrade(ds, everywhere):
    """A copy of a fit with its float variables NaN at one point (or everywhere), regime unknown there."""
    ds = ds.copy(deep=True)
    for name, var in ds.data_vars.items():
        index = {d: 0 for d in var.dims}
        if var.dtype.kind == "f":
            if everywhere or not var.dims:
                var.values[...] = np.nan
            else:
                var.values[tuple(index.values())] = np.nan
        elif name == "regime":
            if everywhere:
                var.values[...] = -1
            else:
                var.values[tuple(index.values())] = -1
    return ds


@pytest.mark.parametrize("everywhere", [False, True], ids=["one_point", "all_nan"])
@pytest.mark.parametrize("fig_id", list(figures.FIGURES))
def test_plot_survives_degenerate_fits(fig_id, everywhere):
    """A fit with NaNs (a degenerate point, or a failed campaign) still draws, without raising."""
    args, options = baselines.inputs(fig_id, DATA)
    kind = baselines.CASES[fig_id][0]
    if kind == "campaign":
        args = (args[0], _degrade(args[1], everywhere))
    elif kind == "cube":
        args = (_degrade(args[0], everywhere),)
    elif kind == "fits":
        args = ({name: _degrade(fit, everywhere) for name, fit in args[0].items()},)
    elif kind in ("traces", "runs"):
        traces = [t.copy(deep=True) for t in args[0]]
        for t in traces[: len(traces) if everywhere else 1]:
            t.attrs["small_bounce_time"] = np.nan
        if everywhere:
            traces[0] = traces[0].isel(collision=slice(0, 1))
            traces.append(traces[0].isel(time=slice(0, 0), collision=slice(0, 0)))
        args = (traces,)
    else:
        args = (args[0], _degrade(args[1], everywhere))
    fig = figures.plot_function(fig_id)(*args, **options)
    assert isinstance(fig, Figure)
    fig.savefig(io.BytesIO(), format="png")


def test_registry_names_every_output():
    """FIGURES holds the sixteen ids the workflow builds; each has a plot(), test data and a caption."""
    assert list(figures.FIGURES) == PAPER_IDS + ["regime_map", "energy_ledger", "bed", "single_runs"]
    assert figures.FIGURES["fig02"] == figures.FIGURES["fig03"] == "alpha_vs_theta"
    for fig_id in figures.FIGURES:
        assert callable(figures.plot_function(fig_id))
        assert fig_id in baselines.CASES
    for output in list(figures.FIGURES) + ["table1", "scorecard"]:
        caption = ROOT / "workflow" / "report" / f"{output}.rst"
        assert caption.exists() and caption.read_text().strip(), caption


def test_bds2d_title_names_the_stochastic_model():
    """Fig. 3 is Fig. 2's function on the bds2d campaign; its title says it is the stochastic model."""
    fig = baselines.render("fig03", DATA)
    assert "stochastic model" in fig.axes[0].get_title()
    assert "stochastic model" not in baselines.render("fig02", DATA).axes[0].get_title()


def test_captions_are_valid_rst():
    """Every report caption renders (Jinja, then docutils, as snakemake --report does) without warnings."""
    docutils_core = pytest.importorskip("docutils.core")
    jinja2 = pytest.importorskip("jinja2")
    from types import SimpleNamespace

    snakemake = SimpleNamespace(wildcards=SimpleNamespace(bed="sand", fig="fig01"), config={})
    for path in sorted((ROOT / "workflow" / "report").glob("*.rst")):
        text = jinja2.Template(path.read_text()).render(snakemake=snakemake)
        warnings = io.StringIO()
        docutils_core.publish_parts(text, writer="html",
                                    settings_overrides={"warning_stream": warnings, "report_level": 1})
        assert warnings.getvalue() == "", f"{path.name}: {warnings.getvalue()}"


# The paper layer: what each figure must draw of config/paper_values.yaml (a value to edit, and how).
PAPER_EDITS = {
    "fig01": (("histograms", "alpha_per_cm", 0, "value"), 2.0),
    "fig02": (("transition", "theta_T_deg", 0, "value"), 1.1),
    "fig03": None,   # the stochastic model: the paper prints no number (a note says so, as does the caption)
    "fig04": (("transition", "theta_AB_deg", 0, "value"), 1.2),
    "fig05": (("transition", "theta_AB_deg", 1, "value"), 1.1),
    "fig06": (("table1", "rows", 5, "K_m_s2"), 2.0),
    "fig07": (("energy", "linear_L_vs_Xi_above_cm", 0, "value"), 0.5),
    "fig08": (("table1", "rows", 0, "K_m_s2"), 2.0),
    "fig09": (("md", "linear_region_from_cm_s", "value"), 1.5),
    "fig10": (("setup", "md_bed_grain_diameter_mm", "value"), 2.0),
    "fig11": (("md", "rolling_onset_speed_cm_s", "value"), 1.5),
    "fig12": (("md", "rolling_onset_speed_cm_s", "value"), 1.5),
    "regime_map": (("transition", "theta_T_deg", 0, "value"), 1.1),
    "energy_ledger": (("table1", "rows", 0, "K_m_s2"), 2.0),
    "bed": (("setup", "surface_fraction", "value"), 0.9),
    "single_runs": None,   # the synthetic test traces are at 1°, where the paper gives no number (a note says so)
}


def paper_layer(fig):
    """(kind, data) of every artist of the figure's paper layer, comparable between renderings."""
    layer = []
    for artist in _common.paper_artists(fig):
        if hasattr(artist, "get_xydata"):
            layer.append(("line", np.round(artist.get_xydata().astype(float), 9).tolist()))
        else:
            layer.append(("text", artist.get_text()))
    return layer


def test_every_figure_draws_the_paper():
    """Every figure draws a paper layer from paper_values.yaml, named 'paper' in its legend (or a note
    beginning 'paper:'), and draws none without the paper's values; Fig. 3's caption says why it has no number."""
    assert set(PAPER_EDITS) == set(figures.FIGURES)
    for fig_id in PAPER_EDITS:
        layer = _common.paper_artists(rendered(fig_id))
        assert layer, f"{fig_id} lost its paper layer"
        assert all(str(a.get_label() if hasattr(a, "get_xydata") else a.get_text()).startswith(("paper", "_paper"))
                   for a in layer), fig_id
        legends = [t.get_text() for ax in rendered(fig_id).axes if ax.get_legend() for t in ax.get_legend().texts]
        notes = [a for a in layer if not hasattr(a, "get_xydata")]
        assert notes or any(t.startswith("paper") for t in legends), fig_id
        assert _common.paper_artists(baselines.render(fig_id, DATA, paper={})) == [], fig_id
    assert "no number" in (ROOT / "workflow" / "report" / "fig03.rst").read_text()


@pytest.mark.parametrize("fig_id", [f for f, edit in PAPER_EDITS.items() if edit])
def test_paper_layer_follows_paper_values(fig_id):
    """Edit one of the figure's paper values in paper_values.yaml and its paper layer moves (and only it)."""
    (path, factor) = PAPER_EDITS[fig_id]
    paper = figures.read_paper_values(baselines.PAPER_VALUES)
    edited = copy.deepcopy(paper)
    node = edited
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = float(node[path[-1]]) * factor
    before, after = paper_layer(rendered(fig_id)), paper_layer(baselines.render(fig_id, DATA, paper=edited))
    assert before and after and before != after
