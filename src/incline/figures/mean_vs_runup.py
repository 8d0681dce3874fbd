"""Fig. 7 (`rectas`): the mean stopping distance L̃ vs run-up X_i (∝ V_i²), with the linear fit.

The line is the fitted constant-deceleration part L̃ = V²/2K + j, drawn (solid) over the range the fit
used (V ≥ K_linear_from) and extended (dotted) to X_i = 0; j follows from (K, V_l, a, V_min). Where the fit
lacks V_l, a or V_min, j is the SE-weighted mean of L̃ − V²/2K over the linear range, and the legend says so.

Paper layer: where its L̃ turns linear in X_i (above 10 cm for 10.3 mm, 2 cm for 4.7 mm), and the slope
Table I's K implies, d L̃/d X_i = (5/7) g sin θ / K, drawn from our point nearest that X_i (the paper
gives slopes, not intercepts).
"""
import math

import numpy as np

from incline.constants import G
from incline.figures import _common as c
from incline.fit import linear_intercept
from incline.launch import runup_from_speed, speed_from_runup


def linear_part(fit, D, theta, x_grid, V_points, L_points, L_err):
    """(x, line, x_from, note) of the fitted linear part at D, or None when K is missing."""
    K = c.scalar(fit, "K", D=D)
    if not np.isfinite(K) or K <= 0:
        return None
    V_from = c.scalar(fit, "K_linear_from", D=D)
    V_from = V_from if np.isfinite(V_from) else 0.0
    j = c.scalar(fit, "phenom_j", D=D)
    if not np.isfinite(j):
        j = linear_intercept(K, c.scalar(fit, "V_l", D=D), c.scalar(fit, "a", D=D), c.scalar(fit, "V_min", D=D))
    note = ""
    if not np.isfinite(j):
        use = np.isfinite(L_points) & (V_points >= V_from)
        if not use.any():
            return None
        weight = np.where(L_err[use] > 0, 1 / np.maximum(L_err[use], 1e-12) ** 2, 1.0)
        j = float(np.sum(weight * (L_points[use] - V_points[use] ** 2 / (2 * K))) / np.sum(weight))
        note = ", j from the points"
    line = speed_from_runup(x_grid, theta) ** 2 / (2 * K) + j
    return line, runup_from_speed(V_from, theta), f"$V^2/2K + j$, K = {K:.2g} m/s², j = {j * 100:.2g} cm{note}"


def paper_K(paper, D):
    """Table I's K (m s-2) at D (m), NaN where it has none."""
    row = c.paper_row(c.paper_entry(paper, "table1", "rows"), D_mm=D * c.MM)
    return float(row["K_m_s2"]) if row else np.nan


def draw_paper(ax, paper, D, theta, Xi, L, x_top, style):
    """The paper's linear-from X_i at D and Table I's slope from our point nearest it: the handles."""
    row = c.paper_row(c.paper_entry(paper, "energy", "linear_L_vs_Xi_above_cm"), D_mm=D * c.MM)
    if not row:
        return []
    X_from = c.paper_number(row)
    handles = [c.paper_vline(ax, X_from, f"linear above {c.XI} = {X_from:g} cm (D = {row['D_mm']:g} mm)",
                             ls=":", lw=1.0)]
    K = paper_K(paper, D)
    ok = np.isfinite(L)
    if np.isfinite(K) and K > 0 and ok.any():
        i = np.flatnonzero(ok)[np.argmin(np.abs(Xi[ok] * c.CM - X_from))]
        slope = 5 / 7 * G * math.sin(math.radians(theta)) / K    # d L̃ / d X_i of V²/2K, V² = (10/7) g X sin θ
        x = np.linspace(Xi[i], x_top, 50)
        handles.append(c.paper_line(ax, x * c.CM, L[i] + slope * (x - Xi[i]) * c.CM,
                                    f"Table I slope, K = {K:g} m/s² (D = {row['D_mm']:g} mm)", **style))
    return handles


@c.styled
def plot(cube, fit, theta=None, paper=None):
    """L̃ ± SE (cm) vs X_i (cm) for every D of the fit at one θ (default the first);
    paper: the parsed paper_values.yaml."""
    theta = c.pick(fit, "theta", theta)
    fig, ax = c.single_panel()
    Xi = c.values(fit["Xi"])
    x_grid = np.linspace(0.0, float(np.max(Xi)) * 1.05, 200)
    handles, paper_handles = [], []
    for k, D, color, marker in c.per_D(fit, reverse=True):
        L, yerr = c.point_errorbars(fit, "L_mean", c.CM, D=D, theta=theta)
        handles.append(ax.errorbar(Xi * c.CM, L, yerr=yerr, ls="none", label=f"{c.LMEAN} ± SE, {c.D_label(D)}",
                                   **marker))
        paper_handles += draw_paper(ax, paper, D, theta, Xi, L, x_grid[-1],
                                    dict(ls=c.PAPER_LINESTYLES[k % 2 * 2], lw=1.1))
        V = c.values(fit["V_i"].sel(D=D, theta=theta)) if "V_i" in fit else speed_from_runup(Xi, theta)
        part = linear_part(fit, D, theta, x_grid, V, L / c.CM, yerr[0] / c.CM)
        if part is None:
            continue
        line, x_from, label = part
        solid = x_grid >= x_from
        handles += ax.plot(x_grid[solid] * c.CM, line[solid] * c.CM, color=color, label=label)
        ax.plot(x_grid[~solid] * c.CM, line[~solid] * c.CM, color=color, ls=":")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    c.finish(ax, f"run-up {c.XI} (cm)   [$V_i^2 \\propto X_i$]", f"mean stopping distance {c.LMEAN} (cm)",
             c.engine_title(cube, f"Mean stopping distance vs run-up, θ = {theta:g}°"), handles + paper_handles,
             loc="upper left",
             fontsize=7)
    return fig
