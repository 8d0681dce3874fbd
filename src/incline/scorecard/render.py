"""The scorecard's two renderings: a markdown page and a JSON-serialisable record.

Public: summary, markdown, record.
Rows are grouped by role (calibration targets, validation, setup) and counted apart, so that a target
the calibration was fitted to is never read as a validation of the physics.
"""
import json
import math

import numpy as np

from .standing import standing
from .tolerances import PAPER_A_NOTE, TOLERANCES

ROLES = {
    "calibration": "Calibration targets (in the calibration's loss: agreement here shows the fit, not the physics)",
    "validation": "Validation (never in the calibration's loss)",
    "setup": "Setup: where the configuration departs from the paper",
}


def summary(rows):
    """{role: {status: count}} over the rows."""
    out = {role: {} for role in ROLES}
    for r in rows:
        counts = out[r["role"]]
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    return out


def _counts(counts, role):
    if role == "setup":
        return f"{counts.get('matches', 0)} match, {counts.get('departs', 0)} depart" + \
            (f", {counts['not run']} not run" if counts.get("not run") else "")
    measured = counts.get("pass", 0) + counts.get("fail", 0)
    rest = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()) if k not in ("pass", "fail"))
    return f"{counts.get('pass', 0)} of {measured} measured rows pass" + (f" ({rest})" if rest else "")


def _fmt(x):
    if x is None:
        return "—"
    if isinstance(x, float):
        return "NaN" if not math.isfinite(x) else f"{x:.3g}"
    return str(x)


def _jsonable(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (np.floating, np.integer)):
        return _jsonable(x.item())
    return x


def record(rows, fits, n_traces):
    """The JSON record (NaN → null); fails here, not in the writer, if something is not serialisable."""
    rec = _jsonable({"rows": rows, "summary": summary(rows),
                     "tolerances": {k: list(v) if isinstance(v, tuple) else v for k, v in TOLERANCES.items()},
                     "paper_inconsistency": PAPER_A_NOTE, "fits": sorted(fits), "n_traces": n_traces})
    json.dumps(rec)
    return rec


def markdown(rows):
    counts = summary(rows)
    md = ["# Scorecard: Henrique et al., PRE 57, 4743 (1998), against this reproduction", ""]
    md += standing(rows, ROLES)
    md += ["## Every row", "",
           "Each row: the paper's value, ours (95% CI in brackets), the tolerance fixed in "
           "`incline.scorecard.tolerances` before any result was seen, and the verdict.", ""]
    md += [f"- **{role}**: {_counts(counts[role], role)}" for role in ROLES]
    md += ["", "**The paper's a.** " + PAPER_A_NOTE, ""]
    for role, title in ROLES.items():
        md += [f"## {title}", "",
               "| id | claim | paper | ours [95% CI] | units | tolerance | status | note |",
               "|---|---|---|---|---|---|---|---|"]
        for r in (r for r in rows if r["role"] == role):
            ours = _fmt(r["ours"])
            if r["ci"] is not None:
                ours += f" [{_fmt(r['ci'][0])}, {_fmt(r['ci'][1])}]"
            note = r["note"].replace("|", "/").replace("\n", " ")
            md.append(f"| {r['id']} | {r['claim']} | {_fmt(r['paper'])} | {ours} | {r['units']} | "
                      f"{r['tolerance']} | {r['status']} | {note} |")
        md.append("")
    return "\n".join(md)
