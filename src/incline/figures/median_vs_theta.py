"""Fig. 4 (`L*`): the median stopping distance L* vs θ for several D, with the fits L* = A/|θ − θ_T|.

L* is the Kaplan–Meier median of the fit file, with its CI as error bars; the curves are drawn below
θ_T, where the fit applies, and θ_T is marked for each D.
"""
import numpy as np

from incline.figures._common import (CM, D_label, engine_title, marker_for_D, marker_kw, new_figure, pick,
                                     point_errorbars, scalar, styled, values)


def draw_median_curves(ax, fit, thetas, color, label, **sel):
    """The L* points of one (D, X_i) with error bars, the A/|θ − θ_T| fit and the θ_T mark."""
    L_star, yerr = point_errorbars(fit, "L_star", CM, **sel)
    ax.errorbar(thetas, L_star, yerr=yerr, ls="none", label=label["points"], **label["marker"])
    theta_T = scalar(fit, "theta_T", **sel)
    A = scalar(fit, "L_star_amplitude", **sel)
    lo = float(np.min(thetas))
    if np.isfinite(theta_T) and np.isfinite(A) and theta_T > lo:
        grid = np.linspace(lo, theta_T - 0.02 * (theta_T - lo) - 1e-3, 200)
        ax.plot(grid, A / np.abs(grid - theta_T) * CM, color=color, ls="-", lw=1.0,
                label=f"A/|θ − θ_T|, A = {A * CM:.2g} cm·deg")
    if np.isfinite(theta_T):
        low = scalar(fit, "theta_T_ci_low", **sel)
        high = scalar(fit, "theta_T_ci_high", **sel)
        ax.axvline(theta_T, color=color, ls=":", lw=1.0, label=f"θ_T = {theta_T:.2f}°")
        if np.isfinite(low) and np.isfinite(high):
            ax.axvspan(low, high, color=color, alpha=0.12, lw=0)
    return theta_T


@styled
def plot(cube, fit, Xi=None, log=True):
    """L* (cm) vs θ (degree) for every D of the fit at one run-up Xi (m; default the first)."""
    Xi = pick(fit, "Xi", Xi)
    fig, axes = new_figure()
    ax = axes[0, 0]
    thetas = values(fit["theta"])
    for k, D in enumerate(values(fit["D"])[::-1]):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k)
        draw_median_curves(ax, fit, thetas, color,
                           {"points": f"L*, {D_label(D)}", "marker": marker_kw(marker, filled, color)},
                           D=D, Xi=Xi)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("θ (degree)")
    ax.set_ylabel("median stopping distance L* (cm)")
    ax.legend(loc="upper left", ncols=2)
    ax.set_title(engine_title(cube, f"Median stopping distance, X_i = {Xi * CM:.2g} cm"))
    return fig
