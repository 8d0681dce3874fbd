"""The scorecard: every number and claim of the paper beside ours, with a stated tolerance and a verdict.

Public: build, TOLERANCES, CALIBRATION_TARGETS, PAPER_A_NOTE.
A row is "pass" or "fail" against its tolerance, "not run" when the figure's fit (or the point) is
missing, and "n/a" where the paper contradicts itself; a setup row "matches" or "departs" from the
paper. Each row has a role: "calibration" (a target of the calibration protocol), "validation" (every
other paper number) or "setup". Values are shown in the paper's units (mm, cm, cm/s, degree).

Modules: tolerances (fixed before any result), rows (a row and the fit lookup), transition (Figs. 1–5),
energy (Figs. 6–9, Table I), traces (Figs. 10–12), setup (config against the paper), standing (the
first screen: counts by role, failing rows with the sensitivity map's verdict), render.
"""
from . import energy, render, standing, transition
from .setup import setup_rows
from .tolerances import CALIBRATION_TARGETS, PAPER_A_NOTE, TOLERANCES
from .traces import traces as trace_rows

__all__ = ["build", "TOLERANCES", "CALIBRATION_TARGETS", "PAPER_A_NOTE"]


def _role(r):
    if r["figure"] == "setup":
        return "setup"
    return "calibration" if r["id"] in CALIBRATION_TARGETS else "validation"


def build(fits, traces, paper_values, setup=None, map_reading=None):
    """The scorecard as (markdown, record); record is JSON-serialisable (NaN → null).

    fits: {"fig01": fit Dataset, ...} for fig01–fig09 (a missing key makes its rows "not run").
    traces: a list of trace Datasets (dims time, collision; attr small_bounce_time), possibly empty.
    paper_values: the parsed config/paper_values.yaml.
    setup: the config's beds, engines, and the campaign and traces entries by figure id (see
      incline.scorecard.setup); None makes the setup rows "not run".
    map_reading: config/map_reading.yaml parsed (the map's verdict per row), or None (none read).
    """
    fits = {k: v for k, v in (fits or {}).items() if v is not None}
    pv = paper_values
    rows = (transition.fig01(fits, pv) + transition.fig02(fits, pv) + transition.fig03(fits, pv)
            + transition.fig04(fits, pv) + transition.fig05(fits, pv) + energy.fig06(fits, pv)
            + energy.fig07(fits, pv) + energy.table1(fits, pv) + energy.thresholds(fits, pv)
            + energy.fig09(fits, pv) + trace_rows(traces, pv) + setup_rows(pv, setup))
    for r in rows:
        r["role"] = _role(r)
    missing = CALIBRATION_TARGETS - {r["id"] for r in rows}
    if missing:
        raise ValueError(f"scorecard: calibration targets without a row: {sorted(missing)}")
    standing.annotate(rows, map_reading)
    return render.markdown(rows), render.record(rows, fits, len(traces or []))
