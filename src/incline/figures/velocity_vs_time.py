"""Fig. 12 (`vel`): the ball's x-velocity vs time for the runs of Fig. 10.

An arrow marks, on each curve, the point after which the ball moves in bounces much smaller than a
ball radius (the stage before rolling): the trace's small_bounce_time.
"""
import numpy as np

from incline.figures._common import CM, new_figure, no_data, styled, values
from incline.figures._traces import launch_label, linestyle, run_title, small_bounce_time, value_at


@styled
def plot(traces):
    """v_x (cm/s) vs t (s) for each trace, with the onset of small bounces marked by an arrow."""
    traces = list(traces)
    fig, axes = new_figure()
    ax = axes[0, 0]
    if not traces:
        no_data(ax, "no traces")
    top = 0.0
    for trace in traces:
        vx = values(trace["vx"]) * CM
        if np.isfinite(vx).any():
            top = max(top, float(np.nanmax(vx)))
    for k, trace in enumerate(traces):
        color = f"C{k}"
        ax.plot(values(trace["time"]), values(trace["vx"]) * CM, color=color, ls=linestyle(k), lw=1.0,
                label=launch_label(trace, k))
        t_sb = small_bounce_time(trace)
        v_sb = value_at(trace, "vx", t_sb)
        if np.isfinite(v_sb):
            ax.annotate("", xy=(t_sb, v_sb * CM), xytext=(t_sb, v_sb * CM + 0.15 * top),
                        arrowprops=dict(arrowstyle="->", color=color, lw=1.2))
    ax.plot([], [], marker=r"$\downarrow$", color="0.3", ls="none", markersize=9,
            label="bounces < ball radius from here")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("x-velocity $v_x$ (cm/s)")
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="upper right")
    ax.set_title(run_title(traces, "Velocity vs time"))
    return fig
