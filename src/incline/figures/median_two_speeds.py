"""Fig. 5 (`dosvelo`): L* vs θ for one D and two launch speeds, with θ_T fitted for each speed.

The claim it shows is that θ_T does not depend on V_i; both θ_T and their CIs are marked.
"""
import numpy as np

from incline.figures._common import CM, LSTAR, VI, XI, D_label, engine_title, labelled, new_figure, pick, styled, values
from incline.figures.median_vs_theta import draw_median_curves


@styled
def plot(cube, fit, D=None, log=True):
    """L* (cm) vs θ (degree) at one D (m; default the first) for every run-up X_i of the fit."""
    D = pick(fit, "D", D)
    fig, axes = new_figure(figsize=(6.4, 4.8))
    ax = axes[0, 0]
    thetas = values(fit["theta"])
    handles = []
    for k, Xi in enumerate(values(fit["Xi"])):
        color = f"C{k}"
        V = values(fit["V_i"].sel(D=D, Xi=Xi)) if "V_i" in fit else np.array([np.nan])
        speed = f"{VI} ≈ {np.nanmean(V) * CM:.2g} cm/s, " if np.isfinite(V).any() else ""
        marker = dict(marker="o", color=color, markeredgecolor=color,
                      markerfacecolor=color if k % 2 else "white")
        handles += draw_median_curves(ax, fit, thetas, color, f"{LSTAR}, {speed}{XI} = {Xi * CM:.2g} cm",
                                      marker, row=k, D=D, Xi=Xi)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("θ (degree)")
    ax.set_ylabel(f"median stopping distance {LSTAR} (cm)")
    ax.legend(handles=labelled(handles), loc="upper left", fontsize=7)
    ax.set_title(engine_title(cube, f"{LSTAR} at two launch speeds, {D_label(D)}"))
    return fig
