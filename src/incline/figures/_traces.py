"""What the three trace figures (10–12) share: labels, line styles and the small-bounce onset."""
import numpy as np

from incline.figures._common import CM, LINESTYLES, PANEL_LETTERS, values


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
