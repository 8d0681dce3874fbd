"""Table I of the paper: K(D) and V_l(D) at θ = 2°, ours (with 95% CIs) beside the paper's and their ratio
ours / paper, plus a, V_min.

Public: table1.
Tables are for readers, so they speak the paper's units (mm, m/s², cm/s, s⁻¹); the fit file stays SI.
"""
import csv
import io
import math

import numpy as np

D_MATCH_MM = 0.05  # our D and the paper's D are the same row when closer than this
# fit's V_min_flag (0 non-negative, 1 negative, 2 held at 0) as the csv word, the table mark and its note
FLAG_WORDS = {0: "", 1: "negative", 2: "held_at_zero"}
FLAG_MARKS = {0: "", 1: " †", 2: " ‡"}
FLAG_NOTES = {1: "†: V_min < 0, an offset of L̃ as V → 0 (about D travelled before settling) that the free "
                 "viscous line absorbs; it is no trapping speed (fit.phenomenological).",
              2: "‡: V_min held at its bound 0; the free fit gave a negative value (fit.phenomenological)."}


def _num(x, digits=3):
    if x is None or not np.isfinite(x):
        return ""
    if x == 0:
        return "0"
    return f"{x:.{max(digits - 1 - int(math.floor(math.log10(abs(x)))), 0)}f}"


def _with_ci(v, lo, hi):
    if not np.isfinite(v):
        return "—"
    ci = f" [{_num(lo)}, {_num(hi)}]" if np.isfinite(lo) and np.isfinite(hi) else ""
    return f"{_num(v)}{ci}"


def _ratio(row, name):
    """Ours / the paper's for K or V_l (NaN where either is missing)."""
    ours, theirs = _get(row, name), row.get(f"{name}_paper", math.nan)
    return ours / theirs if np.isfinite(ours) and np.isfinite(theirs) and theirs != 0 else math.nan


def _rows(fit_ds, paper_rows):
    ours = {}
    if fit_ds is not None and "K" in fit_ds:
        for i, D in enumerate(fit_ds["D"].values):
            rec = {}
            for p, scale in (("K", 1.0), ("V_l", 1e2), ("a", 1.0), ("V_min", 1e2)):
                rec[p] = float(fit_ds[p].values[i]) * scale
                rec[p + "_lo"] = float(fit_ds[p + "_ci_low"].values[i]) * scale
                rec[p + "_hi"] = float(fit_ds[p + "_ci_high"].values[i]) * scale
            rec["V_min_flag"] = int(fit_ds["V_min_flag"].values[i]) if "V_min_flag" in fit_ds else 0
            ours[float(D) * 1e3] = rec
    rows, used = [], set()
    for pr in paper_rows:
        D_mm = float(pr["D_mm"])
        match = [d for d in ours if abs(d - D_mm) < D_MATCH_MM]
        rec = ours[match[0]] if match else {}
        used.update(match)
        rows.append({"D_mm": D_mm, "K_paper": float(pr["K_m_s2"]), "V_l_paper": float(pr["V_l_cm_s"]),
                     **rec, "run": bool(match)})
    for d in sorted(set(ours) - used):
        rows.append({"D_mm": d, "K_paper": np.nan, "V_l_paper": np.nan, **ours[d], "run": True})
    return rows


def _get(row, key):
    """A row's value, NaN where the fit has none."""
    return row.get(key, math.nan)


def table1(fit_ds, paper_rows, paper_a=0.03):
    """Table I as {"csv": str, "md": str, "tex": str}.

    fit_ds: a fit Dataset with K, V_l, a, V_min (and _ci_low/_ci_high) over D, or None (not run).
    paper_rows: config/paper_values.yaml table1.rows (D_mm, K_m_s2, V_l_cm_s).
    paper_a: the paper's a (s⁻¹), printed in the note with its inconsistency.
    """
    rows = _rows(fit_ds, paper_rows)

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    header = ["D_mm", "K_paper_m_s2", "K_m_s2", "K_ci_low", "K_ci_high", "V_l_paper_cm_s", "V_l_cm_s",
              "V_l_ci_low", "V_l_ci_high", "a_per_s", "a_ci_low", "a_ci_high", "V_min_cm_s", "V_min_ci_low",
              "V_min_ci_high", "status", "V_min_flag", "K_ratio", "V_l_ratio"]
    w.writerow(header)
    for r in rows:
        ours = [_num(_get(r, p + end)) for p in ("K", "V_l", "a", "V_min") for end in ("", "_lo", "_hi")]
        w.writerow([_num(r["D_mm"]), _num(r["K_paper"]), *ours[:3], _num(r["V_l_paper"]), *ours[3:],
                    "run" if r["run"] else "not run", FLAG_WORDS[r.get("V_min_flag", 0)],
                    _num(_ratio(r, "K")), _num(_ratio(r, "V_l"))])

    note = (f"θ = 2°. Ours: 95% bootstrap CIs in brackets. The paper takes a = {paper_a} s⁻¹ and "
            "V_min ≈ 0 from D = 10.3 mm for every D; its a contradicts its own distances: with V_l = "
            "20.7 cm/s it implies (V_l − V_min)/a ≈ 690 cm of viscous travel, against ~15 cm "
            "measured. We fit a and V_min per D rather than copying them.")
    cells = []
    for r in rows:
        if not r["run"]:
            ours = ["not run"] * 4
        else:
            ours = [_with_ci(_get(r, p), _get(r, p + "_lo"), _get(r, p + "_hi"))
                    for p in ("K", "V_l", "a", "V_min")]
            ours[3] += FLAG_MARKS[r.get("V_min_flag", 0)]
        ratios = [f"{x:.2f}" if np.isfinite(x) else "—" for x in (_ratio(r, "K"), _ratio(r, "V_l"))]
        cells.append([_num(r["D_mm"]), _num(r["K_paper"]) or "—", ours[0], ratios[0], _num(r["V_l_paper"]) or "—",
                      ours[1], ratios[1], ours[2], ours[3]])
    md_head = ["D (mm)", "K paper (m/s²)", "K ours (m/s²)", "K ours/paper", "V_l paper (cm/s)", "V_l ours (cm/s)",
               "V_l ours/paper", "a ours (s⁻¹)", "V_min ours (cm/s)"]
    md = ["| " + " | ".join(md_head) + " |", "|" + "---|" * len(md_head)]
    md += ["| " + " | ".join(c) + " |" for c in cells]
    flag_note = " ".join(FLAG_NOTES[f] for f in sorted({r.get("V_min_flag", 0) for r in rows} - {0}))
    note = f"{note} {flag_note}".strip()
    md += ["", note, ""]

    tex_head = [r"$D$ (mm)", r"$K$ paper (m\,s$^{-2}$)", r"$K$ ours", "ours/paper", r"$V_l$ paper (cm\,s$^{-1}$)",
                r"$V_l$ ours", "ours/paper", r"$a$ ours (s$^{-1}$)", r"$V_{min}$ ours (cm\,s$^{-1}$)"]
    tex = [r"\begin{tabular}{l" + "c" * (len(tex_head) - 1) + "}", r"\hline",
           " & ".join(tex_head) + r" \\", r"\hline"]
    for c in cells:
        tex.append(" & ".join(x.replace("—", "--").replace("†", r"$^\dagger$").replace("‡", r"$^\ddagger$")
                              for x in c) + r" \\")
    tex += [r"\hline", r"\end{tabular}", "% " + note.replace("≈", "~").replace("−", "-"), ""]
    return {"csv": buf.getvalue(), "md": "\n".join(md), "tex": "\n".join(tex)}
