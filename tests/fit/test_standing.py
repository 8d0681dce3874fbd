"""The scorecard's first screen: counts by role, the failing rows with the map's verdict, and the map's
reading (config/map_reading.yaml) held to the map's own summary."""
from pathlib import Path

import yaml
from paper_fit import PAPER, table1_fit

from incline import scorecard
from incline.scorecard import standing

ROOT = Path(__file__).resolve().parents[2]
READING = yaml.safe_load((ROOT / "config" / "map_reading.yaml").read_text())
SUMMARY = (ROOT / "docs" / "runs" / "wide_bed_map_summary.md").read_text()


def test_the_reading_agrees_with_the_map():
    """A 'parameter' row's best step reaches the paper within REACHABLE_STEPS (and is the step named); a
    'model-form' row's does not, or no step moves it; every verdict is one of VERDICTS; every doc exists."""
    steps = standing.map_steps(SUMMARY)
    assert {"table1.K.D2", "table1.K.D3"} <= set(steps)
    checked = 0
    for row, entry in READING["rows"].items():
        assert entry["verdict"] in standing.VERDICTS, row
        assert (ROOT / entry["doc"]).exists(), entry["doc"]
        if row not in steps or entry["verdict"] not in ("parameter", "model-form"):
            continue
        best = steps[row]
        if entry["verdict"] == "parameter":
            assert best is not None and best[1] <= standing.REACHABLE_STEPS and best[0] == entry["parameter"], row
        else:
            assert best is None or best[1] > standing.REACHABLE_STEPS, row
        checked += 1
    assert checked >= 4


def test_first_screen_counts_and_failing_rows_with_their_verdicts():
    """K(2 mm) and K(3 mm) at a quarter of the paper's fail, and say model-form with the doc to read; the
    page opens on the counts by role and the failing rows; no row is dropped and no verdict changes."""
    fits = {"fig08": table1_fit(0.25)}
    md, record = scorecard.build(fits, [], PAPER, None, READING)
    _, bare = scorecard.build(fits, [], PAPER)
    assert [(r["id"], r["status"]) for r in record["rows"]] == [(r["id"], r["status"]) for r in bare["rows"]]
    rows = {r["id"]: r for r in record["rows"]}
    for rid in ("table1.K.D2", "table1.K.D3"):
        assert rows[rid]["status"] == "fail"
        assert "model-form" in rows[rid]["note"] and "docs/sensitivity.md" in rows[rid]["note"]
        assert rows[rid]["map"]["verdict"] == "model-form"
    first_screen = md[: md.index("## Every row")]
    assert "## Where we stand" in first_screen and "| validation |" in first_screen
    failing = [r for r in record["rows"] if r["status"] == "fail"]
    assert failing and all(f"| {r['id']} |" in first_screen for r in failing)
    assert "| table1.K.D4.7 | validation |" in first_screen and "parameter" in first_screen
    assert "not in the map" in first_screen   # e.g. V_l(10.3 mm), which the map's reduced set does not cover
    assert len(first_screen.splitlines()) < 40
