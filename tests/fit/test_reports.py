"""Table I and the scorecard render, with a row per paper value, and verdicts that can fail."""
import csv
import io
import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from paper_fit import PAPER, table1_fit

from incline import scorecard, tables

ROWS = PAPER["table1"]["rows"]


def test_table1_beside_the_paper():
    out = tables.table1(table1_fit(), ROWS)
    assert set(out) == {"csv", "md", "tex"}
    rows = list(csv.DictReader(io.StringIO(out["csv"])))
    assert len(rows) == len(ROWS)
    for ours, paper in zip(rows, ROWS, strict=True):
        assert float(ours["K_m_s2"]) == pytest.approx(paper["K_m_s2"], rel=1e-2)
        assert float(ours["V_l_cm_s"]) == pytest.approx(paper["V_l_cm_s"], rel=1e-2)
        assert float(ours["K_paper_m_s2"]) == pytest.approx(paper["K_m_s2"], rel=1e-2)
    assert sum(line.startswith("| ") for line in out["md"].splitlines()) == len(ROWS) + 1
    assert "690 cm" in out["md"] and r"\begin{tabular}" in out["tex"]


def test_table1_flags_a_negative_V_min():
    """A V_min < 0 (fit's V_min_flag 1) is marked in every format, never shown bare."""
    ds = table1_fit()
    ds["V_min"][-1] = -0.04
    ds["V_min_flag"] = ("D", np.array([0] * (ds.sizes["D"] - 1) + [1], dtype=np.int8))
    out = tables.table1(ds, ROWS)
    rows = list(csv.DictReader(io.StringIO(out["csv"])))
    assert [r["V_min_flag"] for r in rows] == [""] * (len(ROWS) - 1) + ["negative"]
    last = out["md"].splitlines()[len(ROWS) + 1]
    assert last.rstrip(" |").endswith("†") and "†: V_min < 0" in out["md"]
    assert r"$^\dagger$" in out["tex"]


def test_table1_not_run():
    out = tables.table1(None, ROWS)
    assert out["md"].count("not run") == 4 * len(ROWS)
    assert all(r["status"] == "not run" for r in csv.DictReader(io.StringIO(out["csv"])))


def expected_ids():
    """One scorecard row id per number or claim of paper_values.yaml."""
    ids = [f"setup.{k}" for k in PAPER["setup"]]
    ids += [f"fig01.alpha.theta{e['theta_deg']:g}" for e in PAPER["histograms"]["alpha_per_cm"]]
    ids += [f"fig01.peak.theta{e['theta_deg']:g}" for e in PAPER["histograms"]["alpha_per_cm"]]
    ids += [f"fig02.theta_T.D{e['D_mm']:g}" for e in PAPER["transition"]["theta_T_deg"]]
    ids += [f"fig04.theta_AB.D{e['D_mm']:g}" for e in PAPER["transition"]["theta_AB_deg"]]
    ids += ["fig02.linear_below", "fig02.exponential_above", "fig05.theta_T_independent_of_Vi",
            "energy.travel_before_trapping", "table1.a", "table1.V_min", "table1.max_viscous_deceleration",
            "table1.example.deceleration", "table1.example.until", "traces.rolling_onset_speed",
            "fig06.narrow", "fig06.shifting", "fig09.linear_at_high_energy", "traces.long_jumps_then_rolling",
            "traces.threshold_independent_of_Vi", "energy.fantasmitas_Xi_cm", "md.start_speeds_cm_s"]
    ids += [f"energy.threshold.D{e['D_mm']:g}.theta{e['theta_deg']:g}"
            for e in PAPER["energy"]["trapping_speed_threshold_cm_s"]]
    ids += [f"fig07.linear_from.D{e['D_mm']:g}" for e in PAPER["energy"]["linear_L_vs_Xi_above_cm"]]
    ids += [f"table1.{p}.D{r['D_mm']:g}" for r in ROWS for p in ("K", "V_l")]
    return ids


def test_scorecard_has_a_row_per_paper_value_and_not_run_when_missing():
    md, record = scorecard.build({}, [], PAPER)
    got = {r["id"]: r for r in record["rows"]}
    for rid in expected_ids():
        assert rid in got, rid
    for r in record["rows"]:
        assert r["status"] in ("not run", "input", "n/a"), r["id"]
    assert "690 cm" in md and "0.03" in md
    assert record["paper_inconsistency"] == scorecard.PAPER_A_NOTE
    json.dumps(record)
    assert md.count("| not run |") == sum(r["status"] == "not run" for r in record["rows"])


def test_scorecard_verdicts_follow_the_tolerance():
    """Table I at the paper's values passes; 50% off (beyond the stated 30%) fails."""
    _, good = scorecard.build({"fig08": table1_fit(1.0)}, [], PAPER)
    _, bad = scorecard.build({"fig08": table1_fit(1.5)}, [], PAPER)
    for rec, want in ((good, "pass"), (bad, "fail")):
        rows = {r["id"]: r for r in rec["rows"]}
        for r in ROWS:
            assert rows[f"table1.K.D{r['D_mm']:g}"]["status"] == want
            assert rows[f"table1.V_l.D{r['D_mm']:g}"]["status"] == want
        assert rows["table1.a"]["status"] == "n/a"
    rows = {r["id"]: r for r in good["rows"]}
    assert rows["table1.K.D2"]["ci"] is not None
    assert rows["fig01.alpha.theta3.5"]["status"] == "not run"


def trace(v0, onset_speed, t_sb):
    """A trace decelerating linearly from v0, with jumps of 10 mm then 1 mm, rolling from t_sb."""
    t = np.linspace(0, 2.0, 201)
    vx = np.interp(t, [0, t_sb, 2.0], [v0, onset_speed, 0.0])
    cx = np.r_[np.arange(5) * 0.01, 0.04 + np.arange(1, 30) * 0.001]
    return xr.Dataset({"vx": ("time", vx), "x": ("time", np.cumsum(vx) * 0.01),
                       "collision_time": ("collision", np.linspace(0, 1.5, cx.size)),
                       "collision_x": ("collision", cx)},
                      coords={"time": t}, attrs={"small_bounce_time": t_sb})


def test_scorecard_traces():
    good = [trace(0.2, 0.07, 0.5), trace(0.3, 0.075, 0.6), trace(0.4, 0.072, 0.7)]
    _, rec = scorecard.build({}, good, PAPER)
    rows = {r["id"]: r for r in rec["rows"]}
    assert rows["traces.rolling_onset_speed"]["ours"] == pytest.approx(7.23, abs=0.05)
    for rid in ("traces.rolling_onset_speed", "traces.threshold_independent_of_Vi",
                "traces.long_jumps_then_rolling", "traces.onset_later_for_faster"):
        assert rows[rid]["status"] == "pass", rid
    spread = [trace(0.2, 0.02, 0.5), trace(0.4, 0.12, 0.4)]
    rows = {r["id"]: r for r in scorecard.build({}, spread, PAPER)[1]["rows"]}
    assert rows["traces.threshold_independent_of_Vi"]["status"] == "fail"
    assert rows["traces.onset_later_for_faster"]["status"] == "fail"


def test_scorecard_roles_counted_apart():
    """The calibration targets are marked and counted apart from validation rows; a failing validation row
    stays (here Table I at 1.5×: every K fails, the K(10.3 mm) target among them)."""
    md, rec = scorecard.build({"fig08": table1_fit(1.5)}, [], PAPER)
    rows = {r["id"]: r for r in rec["rows"]}
    assert {rid for rid, r in rows.items() if r["role"] == "calibration"} == scorecard.CALIBRATION_TARGETS
    assert rows["table1.K.D10.3"]["role"] == "calibration" and rows["table1.K.D2"]["role"] == "validation"
    assert all(r["role"] == "setup" for r in rec["rows"] if r["figure"] == "setup")
    assert rec["summary"]["calibration"]["fail"] == 2          # K(10.3 mm) and the same K in cm/s²
    failing = [r["id"] for r in rec["rows"] if r["role"] == "validation" and r["status"] == "fail"]
    assert rec["summary"]["validation"]["fail"] == len(failing)
    assert {f"table1.{p}.D{r['D_mm']:g}" for r in ROWS for p in ("K", "V_l")} - {"table1.K.D10.3"} <= set(failing)
    for title in ("## Calibration targets", "## Validation", "## Setup"):
        assert title in md
    assert "- **calibration**: 0 of 2 measured rows pass" in md


def bracket_fit(trapped_2, trapped_275, n=40):
    """A fit at D = 10.3 mm holding trapped counts at 2° and 2.75°."""
    ds = xr.Dataset(coords={"D": [10.3e-3], "theta": [2.0, 2.75], "Xi": [0.002]})
    ds["n"] = (("D", "theta", "Xi"), np.full((1, 2, 1), n))
    ds["n_trapped"] = (("D", "theta", "Xi"), np.array([[[trapped_2], [trapped_275]]]))
    return ds


def test_scorecard_theta_AB_bracket():
    """θ_AB(10.3 mm) as the calibration states it: ≥ 95% trapped at 2°, ≤ 5% trapped at 2.75°."""
    for n2, n275, want in ((40, 0, ("pass", "pass")), (30, 10, ("fail", "fail"))):
        rows = {r["id"]: r for r in scorecard.build({"fig04": bracket_fit(n2, n275)}, [], PAPER)[1]["rows"]}
        assert rows["fig04.trapped.D10.3.theta2"]["ours"] == pytest.approx(n2 / 40)
        assert (rows["fig04.trapped.D10.3.theta2"]["status"], rows["fig04.moving.D10.3.theta2.75"]["status"]) == want


def test_setup_rows_read_the_config():
    """Setup rows say where the config departs from the paper, from the beds and engines themselves."""
    from incline.scorecard.setup import config_slice

    config = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    bed = config["campaigns"][config["figures"]["fig01"]["campaign"]]["bed"]
    config["beds"][bed].update(r_min_mm=0.125, r_max_mm=0.325)
    config["beds"][bed].pop("contact", None)
    rows = {r["id"]: r for r in scorecard.build({}, [], PAPER, config_slice(config))[1]["rows"]}
    assert rows["setup.grain_radius_mm"]["status"] == "departs"
    assert rows["setup.grain_radius_mm"]["ours"] == f"{bed}: 0.125–0.325"
    assert f"setup.rolling_resistance.{bed}" not in rows
    config["beds"][bed].update(r_min_mm=0.20, r_max_mm=0.25, contact={"mu_roll": 0.1, "roll_lever": "reduced"})
    rows = {r["id"]: r for r in scorecard.build({}, [], PAPER, config_slice(config))[1]["rows"]}
    assert rows["setup.grain_radius_mm"]["status"] == "matches"
    assert rows[f"setup.rolling_resistance.{bed}"]["status"] == "departs"
    assert "mu_roll: 0.1, roll_lever: reduced" in rows[f"setup.rolling_resistance.{bed}"]["ours"]
    assert rows[f"setup.contact.{bed}"]["status"] == "departs"
    assert all(r["status"] in ("matches", "departs") for r in rows.values() if r["role"] == "setup")


def test_calibration_targets_are_the_configs():
    """The scorecard's calibration rows are the targets of the config's calibration loss, at its values."""
    config = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    metrics = config["calibration"]["metrics"]
    row_of = {"theta_T": "fig02.theta_T.D{:g}", "theta_AB": "fig04.theta_AB.D{:g}", "K": "table1.K.D{:g}"}
    assert set(metrics) == set(row_of)
    rows = {r["id"]: r for r in scorecard.build({}, [], PAPER)[1]["rows"]}
    for name, metric in metrics.items():
        rid = row_of[name].format(metric["D_mm"])
        assert rid in scorecard.CALIBRATION_TARGETS and rows[rid]["role"] == "calibration"
        target = next(v for k, v in metric.items() if k.startswith("target_"))
        assert rows[rid]["paper"] == pytest.approx(target)


def test_the_gauss_newton_targets_are_calibration_rows_at_the_papers_values():
    """Every target of the config's Gauss–Newton protocol is a calibration row of the scorecard, its
    target the paper's value (a trapped fraction of 0 is the row's "moving")."""
    config = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    targets = config["calibration"]["gauss_newton"]["targets"]
    rows = {r["id"]: r for r in scorecard.build({}, [], PAPER)[1]["rows"]}
    for rid, spec in targets.items():
        assert rid in scorecard.CALIBRATION_TARGETS and rows[rid]["role"] == "calibration", rid
        paper = rows[rid]["paper"]
        assert (paper == "moving" and spec["target"] == 0) or paper == pytest.approx(spec["target"]), rid
