"""Fig. 11 (`fldistint`): total distance covered vs time for the runs of Fig. 10.

Full, dashed and dot-dashed lines are runs (a), (b), (c) as in the paper; a dot marks the onset of
small bounces on each.

Paper layer: where each of our runs falls below the paper's rolling-onset speed (Sec. V: around 7 cm/s),
a star on the curve.
"""
import numpy as np

from incline.figures import _common as c
from incline.figures._traces import (
    launch_label,
    linestyle,
    rolling_onset_speed,
    run_title,
    small_bounce_time,
    time_below,
    trace_panel,
    value_at,
)


@c.styled
def plot(traces, paper=None):
    """x (cm, from the sheet's edge) vs t (s) for each trace; paper: the parsed paper_values.yaml."""
    fig, ax, traces = trace_panel(traces)
    v_roll = rolling_onset_speed(paper)
    onsets = []
    for k, trace in enumerate(traces):
        color = f"C{k}"
        ax.plot(c.values(trace["time"]), c.values(trace["x"]) * c.CM, color=color, ls=linestyle(k),
                label=launch_label(trace, k))
        t_sb = small_bounce_time(trace)
        x_sb = value_at(trace, "x", t_sb)
        if np.isfinite(x_sb):
            ax.plot([t_sb], [x_sb * c.CM], marker="o", color=color, ls="none")
        t_roll = time_below(trace, v_roll)
        onsets.append((t_roll, value_at(trace, "x", t_roll)))
    ax.plot([], [], marker="o", color="0.3", ls="none", label="onset of small bounces")
    shown = [(t, x) for t, x in onsets if np.isfinite(x)]
    if shown:
        c.paper_points(ax, [t for t, _ in shown], [x * c.CM for _, x in shown],
                       f"rolling starts near v = {v_roll * c.CM:g} cm/s (here where ours is)")
    c.finish(ax, "time t (s)", "distance covered x (cm)", run_title(traces, "Total distance vs time"),
             loc="lower right")
    return fig
