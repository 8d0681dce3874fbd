"""Figs. 2 and 3 (`alpha`, `alphaggb`): the decay constant α of the stopping-distance tails vs θ.

Both fitted branches are drawn: the linear α = b − a′ sin θ below the data-chosen split, whose zero
is θ_T (marked on the θ axis, with its CI), and α = exp(−a D³ sin²θ) (in cm⁻¹, as the paper reads it)
above it. The same function draws the DEM campaign (Fig. 2) and the 2D stochastic model's (Fig. 3);
the title names the engine.
"""
import numpy as np

from incline.figures._common import (
    CM,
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
from incline.fit import alpha_exponential, alpha_linear


@styled
def plot(cube, fit, Xi=None, title=None):
    """α (cm⁻¹) vs θ (degree) for every D of the fit at one run-up Xi (m; default the first)."""
    Xi = pick(fit, "Xi", Xi)
    fig, axes = new_figure()
    ax = axes[0, 0]
    thetas = values(fit["theta"])
    lo, hi = float(np.min(thetas)), float(np.max(thetas))
    handles = []
    for k, D in enumerate(values(fit["D"])):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k)
        alpha, yerr = point_errorbars(fit, "alpha", 1 / CM, D=D, Xi=Xi)
        handles.append(ax.errorbar(thetas, alpha, yerr=yerr, ls="none", **marker_kw(marker, filled, color),
                                   label=f"α of the tail fits (95% CI), {D_label(D)}"))
        sel = dict(D=D, Xi=Xi)
        theta_T = scalar(fit, "theta_T", **sel)
        split = scalar(fit, "branch_theta", **sel)
        b, a_prime = scalar(fit, "alpha_b", **sel), scalar(fit, "alpha_a_prime", **sel)
        a_exp = scalar(fit, "alpha_a_exp", **sel)
        if np.isfinite(b) and np.isfinite(a_prime):
            end = theta_T if np.isfinite(theta_T) else (split if np.isfinite(split) else hi)
            grid = np.linspace(lo, end, 100)
            handles += ax.plot(grid, alpha_linear(grid, b, a_prime) / CM, color=color, ls="--",
                               label=f"b − a′ sin θ: b = {b / CM:.3g}, a′ = {a_prime / CM:.3g} cm⁻¹")
        if np.isfinite(a_exp):
            start = split if np.isfinite(split) else lo
            grid = np.linspace(start, hi, 100)
            handles += ax.plot(grid, alpha_exponential(grid, a_exp, D) / CM, color=color, ls="-",
                               label=f"exp(−a D³ sin²θ) cm⁻¹: a = {a_exp:.3g} m⁻³")
        handles.append(mark_theta_T(ax, fit, color, row=k, **sel)[0])
    ax.set_xlabel("θ (degree)")
    ax.set_ylabel("α (cm⁻¹)")
    ax.set_ylim(bottom=0.0)
    ax.set_xlim(lo - 0.3, hi + 0.3)
    ax.legend(handles=labelled(handles), loc="upper right")
    ax.set_title(title or engine_title(cube, f"Decay constant α of the stopping distances, {XI} = {Xi * CM:.2g} cm"))
    return fig
