"""Fig. 12 (`vel`): the ball's x-velocity vs time for the runs of Fig. 10.

An arrow marks, on each curve, the point after which the ball moves in bounces much smaller than a
ball radius (the stage before rolling): the trace's small_bounce_time.

Paper layer: its speed at which rolling starts (Sec. V: around 7 cm/s), a dashed line.
"""
import numpy as np

from incline.figures import _common as c
from incline.figures._traces import (
    launch_label,
    linestyle,
    rolling_onset_speed,
    run_title,
    small_bounce_time,
    trace_panel,
    value_at,
)


@c.styled
def plot(traces, paper=None):
    """v_x (cm/s) vs t (s) for each trace, with the onset of small bounces marked by an arrow;
    paper: the parsed paper_values.yaml."""
    fig, ax, traces = trace_panel(traces)
    top = 0.0
    for trace in traces:
        vx = c.values(trace["vx"]) * c.CM
        if np.isfinite(vx).any():
            top = max(top, float(np.nanmax(vx)))
    for k, trace in enumerate(traces):
        color = f"C{k}"
        ax.plot(c.values(trace["time"]), c.values(trace["vx"]) * c.CM, color=color, ls=linestyle(k), lw=1.0,
                label=launch_label(trace, k))
        t_sb = small_bounce_time(trace)
        v_sb = value_at(trace, "vx", t_sb)
        if np.isfinite(v_sb):
            ax.annotate("", xy=(t_sb, v_sb * c.CM), xytext=(t_sb, v_sb * c.CM + 0.15 * top),
                        arrowprops=dict(arrowstyle="->", color=color, lw=1.2))
    ax.plot([], [], marker=r"$\downarrow$", color="0.3", ls="none", markersize=9,
            label="bounces < ball radius from here")
    v_roll = rolling_onset_speed(paper)
    if np.isfinite(v_roll):
        c.paper_hline(ax, v_roll * c.CM, f"rolling starts near {v_roll * c.CM:g} cm/s (Sec. V)")
    ax.set_ylim(bottom=0.0)
    c.finish(ax, "time t (s)", "x-velocity $v_x$ (cm/s)", run_title(traces, "Velocity vs time"), loc="upper right")
    return fig
