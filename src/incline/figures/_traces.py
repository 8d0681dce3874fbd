"""What the three trace figures (10–12) share: labels, line styles, the small-bounce onset, one-panel
set-up and the paper's rolling-onset speed (Sec. V: rolling starts near 7 cm/s)."""
import numpy as np

from incline.figures._common import (
    CM,
    LINESTYLES,
    PANEL_LETTERS,
    no_data,
    paper_entry,
    paper_number,
    single_panel,
    values,
)


def trace_panel(traces):
    """(Figure, axes, traces as a list) of a one-panel trace figure; 'no traces' where there are none."""
    traces = list(traces)
    fig, ax = single_panel()
    if not traces:
        no_data(ax, "no traces")
    return fig, ax, traces


def rolling_onset_speed(paper):
    """The paper's speed below which rolling starts (m/s; Sec. V, 'around 7 cm/s'), NaN without paper."""
    return paper_number(paper_entry(paper, "md", "rolling_onset_speed_cm_s")) / CM


def time_below(trace, speed):
    """The first sampled time at which v_x has fallen below speed (m/s) after its start, NaN if never."""
    vx, time = values(trace["vx"]), values(trace["time"])
    below = np.flatnonzero(np.isfinite(vx) & (vx < speed))
    return float(time[below[0]]) if np.isfinite(speed) and below.size else np.nan


def launch_label(trace, k):
    V = trace.attrs.get("V_i", np.nan)
    if not np.isfinite(V) and "vx" in trace and trace.sizes.get("time", 0):
        V = float(values(trace["vx"])[0])
    speed = f"$v_i$ = {V * CM:.0f} cm/s" if np.isfinite(V) else "$v_i$ unknown"
    return f"({PANEL_LETTERS[k]}) {speed}"


def linestyle(k):
    return LINESTYLES[k % len(LINESTYLES)]


def small_bounce_time(trace):
    t = trace.attrs.get("small_bounce_time", np.nan)
    try:
        return float(t)
    except (TypeError, ValueError):
        return np.nan


def value_at(trace, name, t):
    """Linear interpolation of trace[name] over time at t (NaN outside the samples)."""
    time, y = values(trace["time"]), values(trace[name])
    ok = np.isfinite(time) & np.isfinite(y)
    if not np.isfinite(t) or ok.sum() < 2 or t < time[ok][0] or t > time[ok][-1]:
        return np.nan
    return float(np.interp(t, time[ok], y[ok]))


def run_title(traces, what):
    first = traces[0] if traces else None
    if first is None:
        return what
    parts = []
    D = first.attrs.get("D")
    theta = first.attrs.get("theta")
    if D is not None:
        parts.append(f"D = {float(D) * 1e3:.3g} mm")
    if theta is not None:
        parts.append(f"θ = {float(theta):g}°")
    bed = first.attrs.get("bed")
    if bed:
        parts.append(f"bed {bed}")
    return what + (": " + ", ".join(parts) if parts else "")
