"""Fig. 4 (`L*`): the median stopping distance L* vs θ for several D, with the fits L* = A/|θ − θ_T|.

L* is the Kaplan–Meier median of the fit file, with its CI as error bars; the curves are drawn below
θ_T, where the fit applies, and θ_T is marked on the θ axis for each D.
"""
import numpy as np

from incline.figures._common import (
    CM,
    FIG4_MARKERS,
    LSTAR,
    THETA_T,
    XI,
    D_label,
    engine_title,
    labelled,
    mark_theta_T,
    marker_for_D,
    marker_kw,
    new_figure,
    pick,
    point_errorbars,
    scalar,
    styled,
    values,
)


def draw_median_curves(ax, fit, thetas, color, label, marker, row=0, **sel):
    """The L* points of one (D, X_i) with error bars, the A/|θ − θ_T| fit and θ_T: the legend handles."""
    L_star, yerr = point_errorbars(fit, "L_star", CM, **sel)
    handles = [ax.errorbar(thetas, L_star, yerr=yerr, ls="none", label=label, **marker)]
    theta_T = scalar(fit, "theta_T", **sel)
    A = scalar(fit, "L_star_amplitude", **sel)
    lo = float(np.min(thetas))
    if np.isfinite(theta_T) and np.isfinite(A) and theta_T > lo:
        grid = np.linspace(lo, theta_T - 0.03 * (theta_T - lo), 200)
        handles += ax.plot(grid, A / np.abs(grid - theta_T) * CM, color=color, ls="-", lw=1.0,
                           label=f"A/|θ − {THETA_T}|, A = {A * CM:.2g} cm·deg")
    handles.append(mark_theta_T(ax, fit, color, row=row, **sel)[0])
    return handles


@styled
def plot(cube, fit, Xi=None, log=True):
    """L* (cm) vs θ (degree) for every D of the fit at one run-up Xi (m; default the first)."""
    Xi = pick(fit, "Xi", Xi)
    fig, axes = new_figure(figsize=(6.4, 4.8))
    ax = axes[0, 0]
    thetas = values(fit["theta"])
    handles = []
    for k, D in enumerate(values(fit["D"])[::-1]):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k, FIG4_MARKERS)
        handles += draw_median_curves(ax, fit, thetas, color, f"{LSTAR} (95% CI), {D_label(D)}",
                                      marker_kw(marker, filled, color), row=k, D=D, Xi=Xi)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("θ (degree)")
    ax.set_ylabel(f"median stopping distance {LSTAR} (cm)")
    ax.legend(handles=labelled(handles), loc="upper left", fontsize=7)
    ax.set_title(engine_title(cube, f"Median stopping distance, {XI} = {Xi * CM:.2g} cm"))
    return fig
