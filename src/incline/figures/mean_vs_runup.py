"""Fig. 7 (`rectas`): the mean stopping distance L̃ vs run-up X_i (∝ V_i²), with the linear fit.

The line is the fitted constant-deceleration part L̃ = V²/2K + j, drawn (solid) over the range the fit
used (V ≥ K_linear_from) and extended (dotted) to X_i = 0; j follows from (K, V_l, a, V_min). Where the fit
lacks V_l, a or V_min, j is the SE-weighted mean of L̃ − V²/2K over the linear range, and the legend says so.
"""
import numpy as np

from incline.figures._common import (
    CM,
    LMEAN,
    XI,
    D_label,
    engine_title,
    marker_for_D,
    marker_kw,
    new_figure,
    pick,
    point_errorbars,
    scalar,
    styled,
    values,
)
from incline.fit import linear_intercept
from incline.launch import runup_from_speed, speed_from_runup


def linear_part(fit, D, theta, x_grid, V_points, L_points, L_err):
    """(x, line, x_from, note) of the fitted linear part at D, or None when K is missing."""
    K = scalar(fit, "K", D=D)
    if not np.isfinite(K) or K <= 0:
        return None
    V_from = scalar(fit, "K_linear_from", D=D)
    V_from = V_from if np.isfinite(V_from) else 0.0
    j = scalar(fit, "phenom_j", D=D)
    if not np.isfinite(j):
        j = linear_intercept(K, scalar(fit, "V_l", D=D), scalar(fit, "a", D=D), scalar(fit, "V_min", D=D))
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


@styled
def plot(cube, fit, theta=None):
    """L̃ ± SE (cm) vs X_i (cm) for every D of the fit at one θ (default the first)."""
    theta = pick(fit, "theta", theta)
    fig, axes = new_figure()
    ax = axes[0, 0]
    Xi = values(fit["Xi"])
    x_grid = np.linspace(0.0, float(np.max(Xi)) * 1.05, 200)
    for k, D in enumerate(values(fit["D"])[::-1]):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k)
        L, yerr = point_errorbars(fit, "L_mean", CM, D=D, theta=theta)
        ax.errorbar(Xi * CM, L, yerr=yerr, ls="none", label=f"{LMEAN} ± SE, {D_label(D)}",
                    **marker_kw(marker, filled, color))
        V = values(fit["V_i"].sel(D=D, theta=theta)) if "V_i" in fit else speed_from_runup(Xi, theta)
        part = linear_part(fit, D, theta, x_grid, V, L / CM, yerr[0] / CM)
        if part is None:
            continue
        line, x_from, label = part
        solid = x_grid >= x_from
        ax.plot(x_grid[solid] * CM, line[solid] * CM, color=color, label=label)
        ax.plot(x_grid[~solid] * CM, line[~solid] * CM, color=color, ls=":")
    ax.set_xlabel(f"run-up {XI} (cm)   [$V_i^2 \\propto X_i$]")
    ax.set_ylabel(f"mean stopping distance {LMEAN} (cm)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="upper left")
    ax.set_title(engine_title(cube, f"Mean stopping distance vs run-up, θ = {theta:g}°"))
    return fig
