"""Fig. 11 (`fldistint`): total distance covered vs time for the runs of Fig. 10.

Full, dashed and dot-dashed lines are runs (a), (b), (c) as in the paper; a dot marks the onset of
small bounces on each.
"""
import numpy as np

from incline.figures._common import CM, new_figure, no_data, styled, values
from incline.figures._traces import launch_label, linestyle, run_title, small_bounce_time, value_at


@styled
def plot(traces):
    """x (cm, from the sheet's edge) vs t (s) for each trace."""
    traces = list(traces)
    fig, axes = new_figure()
    ax = axes[0, 0]
    if not traces:
        no_data(ax, "no traces")
    for k, trace in enumerate(traces):
        color = f"C{k}"
        ax.plot(values(trace["time"]), values(trace["x"]) * CM, color=color, ls=linestyle(k),
                label=launch_label(trace, k))
        t_sb = small_bounce_time(trace)
        x_sb = value_at(trace, "x", t_sb)
        if np.isfinite(x_sb):
            ax.plot([t_sb], [x_sb * CM], marker="o", color=color, ls="none")
    ax.plot([], [], marker="o", color="0.3", ls="none", label="onset of small bounces")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("distance covered x (cm)")
    ax.legend(loc="lower right")
    ax.set_title(run_title(traces, "Total distance vs time"))
    return fig
