"""Claims of paper Sec. V (Figs. 10–12) read from the MD traces: long jumps first, then rolling near 7 cm/s.

Public: traces(trace_datasets, paper_values) -> rows.
"""
import math

import numpy as np

from .rows import abs_ok, as_float, row
from .tolerances import TOLERANCES


def _numbers(traces):
    """Per trace: launch speed v0, v_x at the onset of small bounces, its time, and early/late jump ratio."""
    out = []
    for tr in traces:
        t = np.asarray(tr["time"].values, dtype=np.float64)
        vx = np.asarray(tr["vx"].values, dtype=np.float64)
        t_sb = as_float(tr.attrs.get("small_bounce_time"))
        onset = float(np.interp(t_sb, t, vx)) if t_sb is not None and math.isfinite(t_sb) else math.nan
        v0 = as_float(tr.attrs.get("V_i", tr.attrs.get("v_i", vx[0] if vx.size else math.nan)))
        jumps = np.diff(np.asarray(tr["collision_x"].values, dtype=np.float64)) if "collision_x" in tr else np.array([])
        jumps = jumps[np.isfinite(jumps) & (jumps > 0)]
        if jumps.size >= 4:
            q = max(1, jumps.size // 4)
            ratio = float(np.mean(jumps[:q]) / np.mean(jumps[jumps.size // 2:]))
        else:
            ratio = math.nan
        out.append({"v0": v0, "onset": onset, "t_sb": t_sb if t_sb is not None else math.nan, "ratio": ratio})
    return out


def traces(trace_datasets, pv):
    md = pv["md"]
    nums = _numbers(trace_datasets or [])
    ran = bool(nums)
    onsets = np.array([n["onset"] for n in nums]) * 1e2
    rows = []
    mean_onset = float(np.nanmean(onsets)) if ran and np.isfinite(onsets).any() else (math.nan if ran else None)
    paper = float(md["rolling_onset_speed_cm_s"]["value"])
    rows.append(row("traces.rolling_onset_speed", "fig12", "rolling (bounces < R) sets in near 7 cm/s",
                    paper, mean_onset, "cm/s (mean v_x at the onset)", f"±{TOLERANCES['rolling_onset_abs_cm_s']} cm/s",
                    ok=abs_ok(mean_onset, paper, TOLERANCES["rolling_onset_abs_cm_s"]),
                    note=f"{len(nums)} traces" if ran else ""))
    spread = float(np.nanmax(onsets) - np.nanmin(onsets)) if ran and np.isfinite(onsets).sum() >= 2 else \
        (math.nan if ran else None)
    rows.append(row("traces.threshold_independent_of_Vi", "fig12", "the trapping/rolling speed does not depend on V_i",
                    0.0, spread, "cm/s (max − min over V_i)", f"≤ {TOLERANCES['onset_spread_cm_s']} cm/s",
                    ok=spread is not None and spread <= TOLERANCES["onset_spread_cm_s"]))
    ratios = np.array([n["ratio"] for n in nums])
    worst = float(np.nanmin(ratios)) if ran and np.isfinite(ratios).any() else (math.nan if ran else None)
    rows.append(row("traces.long_jumps_then_rolling", "fig10", "long jumps first, then short bounces and rolling",
                    "long jumps then rolling", worst, "mean early jump / mean late jump (min over traces)",
                    f"≥ {TOLERANCES['jump_ratio_min']}", ok=worst is not None and worst >= TOLERANCES["jump_ratio_min"],
                    note="early: first quarter of the collisions; late: second half"))
    order = None
    if ran and len(nums) >= 2:
        v0 = np.array([n["v0"] for n in nums])
        tsb = np.array([n["t_sb"] for n in nums])
        ok = np.isfinite(v0) & np.isfinite(tsb)
        if ok.sum() >= 2:
            order = float(np.corrcoef(np.argsort(np.argsort(v0[ok])), np.argsort(np.argsort(tsb[ok])))[0, 1])
        else:
            order = math.nan
    rows.append(row("traces.onset_later_for_faster", "fig10", "the onset of rolling comes a bit later for faster balls",
                    "later", order, "rank correlation of onset time with V_i", "> 0",
                    ok=order is not None and order > 0))
    return rows
