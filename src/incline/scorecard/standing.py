"""Where we stand, on one page: the scorecard's pass counts by role and its failing rows, each with the
sensitivity map's verdict on what could reach the paper.

Public: annotate(rows, reading), standing(rows), map_steps(summary_md), REACHABLE_STEPS, VERDICTS.
reading is config/map_reading.yaml parsed: a person's reading of the map (its summary.md) and of the
bed draws, one entry per row it speaks to. map_steps reads a map's summary.md (the sensitivity stage's
output) into the best step per row, which is what a "parameter" or "model-form" reading must agree with.
"""
import re

REACHABLE_STEPS = 10   # a row whose best parameter step reaches the paper within this many steps is in reach
VERDICTS = {
    "parameter": "reachable by a parameter",
    "model-form": "model-form: no parameter of the model reaches it",
    "draw": "the draw: it moves with the bed's draw",
    "sampling": "the balls' sampling: it moves over the bed's draws no more than over resamples of its balls",
    "target": "a calibration target the search did not bring in (docs/calibration.md)",
    "not in the map": "not in the map",
}
_SECTION = re.compile(r"^## (\S+): ours")
_STEP = re.compile(r"^\| (\S+ (?:up|down)) \| [^|]+\| [^|]+\| ([0-9.e+]+) \|")


def map_steps(summary_md):
    """{row id: (best parameter step, steps to the paper) or None where no step moves it toward the paper},
    from a sensitivity map's summary.md."""
    steps, row = {}, None
    for line in summary_md.splitlines():
        section = _SECTION.match(line)
        if section:
            row = section.group(1)
            steps[row] = None
            continue
        if line.startswith("## "):
            row = None
        step = _STEP.match(line)
        if row and step:
            n = float(step.group(2))
            if steps[row] is None or n < steps[row][1]:
                steps[row] = (step.group(1), n)
    return steps


def annotate(rows, reading):
    """Each row gets its map verdict ("map": {verdict, why, doc}; "not in the map" where the reading is
    silent), and a failing model-form row's note says so, with the doc to read. Verdicts are not changed."""
    entries = (reading or {}).get("rows", {})
    for r in rows:
        entry = entries.get(r["id"])
        r["map"] = ({"verdict": entry["verdict"], "why": entry.get("why", ""), "doc": entry.get("doc", "")}
                    if entry else {"verdict": "not in the map", "why": "", "doc": ""})
        if entry and entry["verdict"] == "model-form" and r["status"] == "fail":
            words = f"model-form: {entry.get('why', '')} ({entry.get('doc', 'docs/sensitivity.md')})"
            r["note"] = f"{r['note']}; {words}" if r.get("note") else words
    return rows


def _cell(text):
    return str(text).replace("|", "/").replace("\n", " ")


def _short(x):
    if isinstance(x, float):
        return f"{x:.3g}" if x == x else "NaN"
    return "—" if x is None else str(x)


def standing(rows, roles):
    """The page's first screen (markdown lines): pass counts by role, then the failing rows with the map's
    verdict on each and the doc to read."""
    md = ["## Where we stand", "", "| role | pass | fail | other |", "|---|---|---|---|"]
    for role in roles:
        statuses = [r["status"] for r in rows if r["role"] == role]
        good, bad = ("matches", "departs") if role == "setup" else ("pass", "fail")
        other = len(statuses) - statuses.count(good) - statuses.count(bad)
        md.append(f"| {role} | {statuses.count(good)} | {statuses.count(bad)} | {other} |")
    failing = [r for r in rows if r["status"] == "fail"]
    md += ["", f"{len(failing)} rows fail (setup rows that depart are listed below, under Setup). The map's "
           "verdict on each: reachable by which parameter, model-form (no parameter of the model reaches it), "
           "the draw (it moves with the bed's draw), or not in the map "
           "([docs/sensitivity.md](../docs/sensitivity.md), [docs/calibration.md](../docs/calibration.md); "
           "the reading: `config/map_reading.yaml`).", ""]
    if failing:
        md += ["| row | role | paper | ours | the map's verdict | read |", "|---|---|---|---|---|---|"]
        for r in failing:
            entry = r.get("map") or {"verdict": "not in the map", "why": "", "doc": ""}
            verdict = entry["verdict"] + (f": {entry['why']}" if entry["why"] else "")
            doc = f"[{entry['doc']}](../{entry['doc']})" if entry["doc"] else "—"
            md.append(f"| {r['id']} | {r['role']} | {_cell(_short(r['paper']))} | {_cell(_short(r['ours']))} "
                      f"{_cell(r['units'])} | {_cell(verdict)} | {doc} |")
    md.append("")
    return md
