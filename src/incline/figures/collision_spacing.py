"""Fig. 10 (`fldist`): distance covered between successive collisions vs time, one panel per run.

Long jumps early on collapse to a regular pattern of small bounces and rolling; the time after which
bounces stay below a ball radius (the trace's small_bounce_time) is marked. A collision is a contact
that begins with a grain or the base; contacts with the launch sheet are left out.

Paper layer: the diameter of the plane's grains (1 mm: early jumps cover "a few" of them, Sec. V) and,
on each run, the time at which ours falls below the paper's rolling-onset speed (around 7 cm/s).
"""
import numpy as np

from incline.figures._common import (
    MM,
    new_figure,
    no_data,
    paper_entry,
    paper_hline,
    paper_number,
    paper_vline,
    styled,
    values,
)
from incline.figures._traces import launch_label, rolling_onset_speed, run_title, small_bounce_time, time_below

SHEET = -2   # collision_grain of a contact with the smooth launch sheet (docs/data_model.md)


@styled
def plot(traces, log=True, paper=None):
    """Δx between successive collisions (mm) vs the later collision's time (s), for each trace;
    paper: the parsed paper_values.yaml."""
    traces = list(traces)
    grain = paper_number(paper_entry(paper, "setup", "md_bed_grain_diameter_mm"))
    v_roll = rolling_onset_speed(paper)
    n = max(len(traces), 1)
    fig, axes = new_figure(n, 1, figsize=(6.4, 2.0 + 1.6 * n), sharex=True)
    for k, ax in enumerate(axes[:, 0]):
        if k >= len(traces):
            no_data(ax, "no traces")
            continue
        trace = traces[k]
        t = values(trace["collision_time"])
        x = values(trace["collision_x"])
        if "collision_grain" in trace:   # contacts with the launch sheet (-2) are not on the plane
            on_plane = values(trace["collision_grain"]) != SHEET
            t, x = t[on_plane], x[on_plane]
        order = np.argsort(t, kind="stable")
        t, x = t[order], x[order]
        dx = np.diff(x) * MM
        shown = np.isfinite(dx) & (dx > 0 if log else np.isfinite(dx))
        ax.plot(t[1:][shown], dx[shown], marker=".", ms=3, lw=0.5, color="C0", label="collisions")
        if not shown.any():
            no_data(ax, "fewer than two collisions")
        t_sb = small_bounce_time(trace)
        if np.isfinite(t_sb):
            ax.axvline(t_sb, color="C1", ls="--", lw=1.0, label=f"small bounces from t = {t_sb:.2f} s")
        if np.isfinite(grain):
            paper_hline(ax, grain, f"grain diameter {grain:g} mm (early jumps: a few)", ls=":")
        t_roll = time_below(trace, v_roll)
        if np.isfinite(t_roll):
            paper_vline(ax, t_roll, f"below {v_roll * 100:g} cm/s, where rolling starts", lw=1.0)
        if log and shown.any():
            ax.set_yscale("log")
        ax.set_ylabel("Δx (mm)")
        ax.set_title(launch_label(trace, k), loc="left")
        ax.legend(loc="upper right")
    axes[-1, 0].set_xlabel("time t (s)")
    fig.suptitle(run_title(traces, "Distance between successive collisions"))
    return fig
