"""Fig. 5 (`dosvelo`): L* vs θ for one D and two launch speeds, with θ_T fitted for each speed.

The claim it shows is that θ_T does not depend on V_i; both θ_T and their CIs are marked.
"""
import numpy as np

from incline.figures._common import CM, D_label, engine_title, new_figure, pick, styled, values
from incline.figures.median_vs_theta import draw_median_curves


@styled
def plot(cube, fit, D=None, log=True):
    """L* (cm) vs θ (degree) at one D (m; default the first) for every run-up X_i of the fit."""
    D = pick(fit, "D", D)
    fig, axes = new_figure()
    ax = axes[0, 0]
    thetas = values(fit["theta"])
    for k, Xi in enumerate(values(fit["Xi"])):
        color = f"C{k}"
        V = values(fit["V_i"].sel(D=D, Xi=Xi)) if "V_i" in fit else np.array([np.nan])
        speed = f"V_i ≈ {np.nanmean(V) * CM:.2g} cm/s, " if np.isfinite(V).any() else ""
        filled = k % 2 == 1
        style = dict(marker="o", color=color, markeredgecolor=color,
                     markerfacecolor=color if filled else "white")
        draw_median_curves(ax, fit, thetas, color,
                           {"points": f"L*, {speed}X_i = {Xi * CM:.2g} cm", "marker": style},
                           D=D, Xi=Xi)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("θ (degree)")
    ax.set_ylabel("median stopping distance L* (cm)")
    ax.legend(loc="upper left")
    ax.set_title(engine_title(cube, f"L* at two launch speeds, {D_label(D)}"))
    return fig
