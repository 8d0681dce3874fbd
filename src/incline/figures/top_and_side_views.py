"""A run you can see (not in the paper): single balls on the sand bed, from above and from the side.

One column per trace: (a) a top view of the grains around the ball's path, the holes and gaps between them
shaded where the base shows through by more than a grain radius, the path coloured by the ball's speed,
the contacts that begin with a grain marked, the stop marked; (b) beneath it, the side view: the height of
the ball's centre against x over the grains its vertical plane cuts. It shows where small balls are caught
and how they hop.

Paper layer: the paper shows no single run of its experiment (its MD runs are Figs. 10–12). On each run it
marks what its numbers say of it: at 2°, where Table I's K brings V_i down to V_l, x = (V_i² − V_l²)/2K,
the end of the constant-friction part; at 3.5° for 2 mm, the median stopping distance its α of Fig. 1
implies, L* = ln 2/α.
"""
import math

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.colors import Normalize
from matplotlib.patches import Circle
from scipy.spatial import cKDTree

from incline.figures import _common as c
from incline.figures._traces import small_bounce_time

SHEET = -2          # collision_grain of a contact with the launch sheet
TRAPPED_STATUS = 0  # the trace's status attr for a trapped ball (docs/data_model.md)


def _grains_near(bed, x_range, y_range):
    """x, y, z, r (m) of the grains (and their periodic images across the strip) within the window."""
    x, y, z, r = (c.values(bed[k]) for k in ("x", "y", "z", "r"))
    width = float(bed.attrs.get("width", np.inf))
    shifts = [0.0] if not np.isfinite(width) else [-width, 0.0, width]
    xs, ys, zs, rs = [], [], [], []
    for shift in shifts:
        inside = ((x + r > x_range[0]) & (x - r < x_range[1]) & (y + shift + r > y_range[0])
                  & (y + shift - r < y_range[1]))
        xs.append(x[inside])
        ys.append(y[inside] + shift)
        zs.append(z[inside])
        rs.append(r[inside])
    return tuple(np.concatenate(a) for a in (xs, ys, zs, rs))


def _voids(grains, x_range, y_range, gap):
    """A mask image (and its extent, mm) of the window's points farther than gap (m) from every grain."""
    gx, gy, _, gr = grains
    nx = 400
    ny = max(int(nx * (y_range[1] - y_range[0]) / (x_range[1] - x_range[0])), 20)
    X, Y = np.meshgrid(np.linspace(*x_range, nx), np.linspace(*y_range, ny))
    if gx.size == 0:
        return np.ones_like(X), None
    tree = cKDTree(np.column_stack([gx, gy]))
    distance, index = tree.query(np.column_stack([X.ravel(), Y.ravel()]), k=1)
    clear = (distance - gr[index]).reshape(X.shape)
    extent = [v * c.MM for v in (*x_range, *y_range)]
    return np.where((clear > gap) & (X >= 0), 1.0, np.nan), extent   # x < 0 is the launch sheet


def _window(trace, D):
    """(x range, y range) of the top view around the path (m)."""
    x, y = c.values(trace["x"]), c.values(trace["y"])
    ok = np.isfinite(x) & np.isfinite(y)
    x0, x1 = (float(np.min(x[ok])), float(np.max(x[ok]))) if ok.any() else (0.0, 10 * D)
    pad = max(2.0 * D, 0.08 * (x1 - x0))
    y_mid = float(np.median(y[ok])) if ok.any() else 0.0
    half = max(2.0 * D, 0.2 * (x1 - x0 + 2 * pad))
    return (x0 - pad, x1 + pad), (y_mid - half, y_mid + half)


def _path(ax, u, v, speed, norm):
    """The path (mm) as segments coloured by speed (cm/s)."""
    points = np.column_stack([u, v])
    ok = np.all(np.isfinite(points), axis=1)
    points, speed = points[ok], speed[ok]
    if len(points) < 2:
        return None
    segments = np.stack([points[:-1], points[1:]], axis=1)
    lines = LineCollection(segments, cmap="plasma", norm=norm, linewidths=2.0, zorder=3)
    lines.set_array(0.5 * (speed[:-1] + speed[1:]))
    ax.add_collection(lines)
    return lines


def _events(trace):
    """(time, x) of the contacts that begin with a grain (not the sheet or the base)."""
    if "collision_time" not in trace:
        return np.array([]), np.array([])
    t, x = c.values(trace["collision_time"]), c.values(trace["collision_x"])
    if "collision_grain" in trace:
        on_grain = c.values(trace["collision_grain"]) >= 0
        t, x = t[on_grain], x[on_grain]
    return t, x


def _paper_mark(ax, paper, D, theta, V_i):
    """What the paper's numbers say of this run: Table I's end of constant friction at 2°, L* at 3.5°."""
    if not paper:
        return None
    K_rows = c.paper_entry(paper, "table1", "rows")
    table_theta = c.paper_number(c.paper_entry(paper, "table1", "theta_deg"))
    row = c.paper_row(K_rows, D_mm=D * c.MM) if abs(theta - table_theta) < 0.3 else None
    if row and np.isfinite(V_i):
        V_l = float(row["V_l_cm_s"]) / c.CM
        if V_i <= V_l:
            return c.paper_note(ax, f"{c.VI} below Table I's {c.V_L} = {V_l * c.CM:g} cm/s:\nviscous from the start",
                                x=0.02, y=0.03)
        x_K = (V_i**2 - V_l**2) / (2 * float(row["K_m_s2"]))
        return c.paper_vline(ax, x_K * c.MM, f"K = {row['K_m_s2']:g} m/s² (Table I) brings\n{c.VI} to "
                             f"{c.V_L} by x = {x_K * c.MM:.2g} mm")
    if abs(c.paper_number(c.paper_entry(paper, "histograms", "D_mm")) - D * c.MM) <= 0.15:
        alpha_row = c.paper_row(c.paper_entry(paper, "histograms", "alpha_per_cm"), tol={"theta_deg": 0.3},
                                theta_deg=theta)
        if alpha_row:
            L_star = math.log(2) / (c.paper_number(alpha_row) * c.CM)
            return c.paper_vline(ax, L_star * c.MM, f"half stop within L* = ln 2/α\n= {L_star * c.MM:.2g} mm "
                                 f"(α = {c.paper_number(alpha_row):g} cm⁻¹, Fig. 1)")
    return c.paper_note(ax, "no number for this run")


def _side_view(ax, trace, grains, speed, norm):
    """Height of the ball's centre (mm) vs x over the grains cut by its vertical plane."""
    x, y, z = (c.values(trace[k]) for k in ("x", "y", "z"))
    gx, gy, gz, gr = grains
    if x.size and np.isfinite(x).any():
        y_at = np.interp(gx, x[np.isfinite(x)], y[np.isfinite(x)])
        dy = np.abs(gy - y_at)
        cut = dy < gr
        half = np.sqrt(np.maximum(gr[cut] ** 2 - dy[cut] ** 2, 0.0))
        sections = [Circle((xi * c.MM, zi * c.MM), hi * c.MM)
                    for xi, zi, hi in zip(gx[cut], gz[cut], half, strict=True)]
        ax.add_collection(PatchCollection(sections, facecolor="0.75", edgecolor="0.45", linewidth=0.3, zorder=1))
    _path(ax, x * c.MM, z * c.MM, speed, norm)
    ax.set_ylabel("height of centre z (mm)\n(heights stretched)")
    ax.set_xlabel("x from the sheet's edge (mm)")


@c.styled
def plot(traces, bed=None, paper=None, hole_gap_mm=0.25):
    """Top view and side view of each trace (SI Datasets) on the bed (its grains; None draws the paths
    alone); hole_gap_mm: how far from every grain a point of the base counts as a hole or gap;
    paper: the parsed paper_values.yaml."""
    traces = list(traces)
    n = max(len(traces), 1)
    fig, axes = c.new_figure(2, n, figsize=(4.2 * n, 5.4), gridspec_kw={"height_ratios": [2.0, 1.0]})
    speeds = [np.sqrt(sum(c.values(t[k]) ** 2 for k in ("vx", "vy", "vz"))) * c.CM for t in traces]
    top = max([float(np.nanmax(s)) for s in speeds if np.isfinite(s).any()] or [1.0])
    norm = Normalize(0.0, top)
    lines = None
    if not traces:
        c.no_data(axes[0, 0], "no traces")
    for k, trace in enumerate(traces):
        ax_top, ax_side = axes[0, k], axes[1, k]
        D = float(trace.attrs.get("D", np.nan))
        theta = float(trace.attrs.get("theta", np.nan))
        V_i = float(trace.attrs.get("V_i", np.nan))
        x_range, y_range = _window(trace, D if np.isfinite(D) else 2e-3)
        grains = _grains_near(bed, x_range, y_range) if bed is not None else (np.array([]),) * 4
        if bed is not None:
            voids, extent = _voids(grains, x_range, y_range, hole_gap_mm / c.MM)
            if extent is not None:
                ax_top.imshow(voids, extent=extent, origin="lower", cmap="Blues", vmin=0, vmax=1.5, alpha=0.6,
                              interpolation="nearest", zorder=0)
            circles = [Circle((xi * c.MM, yi * c.MM), ri * c.MM) for xi, yi, ri in
                       zip(grains[0], grains[1], grains[3], strict=True)]
            ax_top.add_collection(PatchCollection(circles, facecolor="0.85", edgecolor="0.55", linewidth=0.2,
                                                  zorder=1))
            ax_top.axvspan(x_range[0] * c.MM, 0.0, color="#f3e9c6", zorder=0.5, lw=0, label="launch sheet")
        x, y = c.values(trace["x"]), c.values(trace["y"])
        lines = _path(ax_top, x * c.MM, y * c.MM, speeds[k], norm) or lines
        t_hit, x_hit = _events(trace)
        if t_hit.size and x.size > 1:
            y_hit = np.interp(t_hit, c.values(trace["time"]), y)
            ax_top.plot(x_hit * c.MM, y_hit * c.MM, ls="none", marker="o", ms=1.6, color="k", zorder=4,
                        label=f"contacts with grains ({t_hit.size})")
            z_hit = np.interp(t_hit, c.values(trace["time"]), c.values(trace["z"]))
            ax_side.plot(x_hit * c.MM, z_hit * c.MM, ls="none", marker="o", ms=1.6, color="k", zorder=4)
        status = trace.attrs.get("status")
        if x.size and np.isfinite(x[-1]):
            stopped = status is not None and int(status) == TRAPPED_STATUS
            label = "stop" if stopped else "end of the run (not trapped)"
            for ax, v in ((ax_top, y[-1]), (ax_side, c.values(trace["z"])[-1])):
                ax.plot([x[-1] * c.MM], [v * c.MM], marker="X", ms=9, color="red", ls="none", zorder=5,
                        label=label if ax is ax_top else None)
        t_sb = small_bounce_time(trace)
        if np.isfinite(t_sb) and x.size > 1:
            x_sb = float(np.interp(t_sb, c.values(trace["time"]), x))
            ax_side.axvline(x_sb * c.MM, color="C2", ls="--", lw=0.9, label="hops < R from here")
            ax_side.legend(loc="lower right", fontsize=6.5).set_in_layout(False)
        _side_view(ax_side, trace, grains, speeds[k], norm)
        _paper_mark(ax_top, paper, D, theta, V_i)
        ax_top.set_xlim(x_range[0] * c.MM, x_range[1] * c.MM)
        ax_top.set_ylim(y_range[0] * c.MM, y_range[1] * c.MM)
        ax_top.set_aspect("equal")
        ax_side.set_xlim(x_range[0] * c.MM, x_range[1] * c.MM)
        L = trace.attrs.get("stop_distance", np.nan)
        where = f", L = {float(L) * c.CM:.2g} cm" if L is not None and np.isfinite(float(L)) else ""
        c.finish(ax_top, "x from the sheet's edge (mm)", "y across the slope (mm)",
                 f"({c.PANEL_LETTERS[k]}) D = {D * c.MM:.3g} mm, θ = {theta:g}°, {c.VI} = {V_i * c.CM:.3g} cm/s{where}",
                 loc="upper left", fontsize=6, framealpha=0.85)
        ax_top.get_legend().set_in_layout(False)   # a long key must not shrink the view it explains
        ax_top.title.set_fontsize(9)
    if lines is not None:
        fig.colorbar(lines, ax=axes[0, :].tolist(), label="speed |v| (cm/s)", shrink=0.8)
    bed_name = traces[0].attrs.get("bed", "") if traces else ""
    fig.suptitle("Single runs, from above (grains grey, base showing through blue) and from the side"
                 + (f": bed {bed_name}" if bed_name else ""), fontsize=10)
    return fig
