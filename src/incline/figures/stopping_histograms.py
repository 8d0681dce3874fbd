"""Fig. 1 (`expo`): histograms of the stopping distance L with the exponential-tail fits drawn over them.

One panel per θ, for one ball diameter D and run-up X_i. The curve is the fitted tail
N(L) = n_tail α w exp(−α (L − L0)) above the threshold L0 (w the bin width, n_tail the balls beyond L0,
escaped ones included), so it is the maximum-likelihood fit, not a fit to the bins.
"""
import numpy as np

from incline.figures._common import (
    CM,
    L_0,
    MM,
    PANEL_LETTERS,
    XI,
    D_label,
    engine_title,
    new_figure,
    no_data,
    pick,
    scalar,
    styled,
    trapped_distances,
    values,
)


@styled
def plot(cube, fit, bins=30, D=None, Xi=None, log=False):
    """Histograms of L (mm) per θ at one (D, X_i) of the cube, with the fitted exponential tails.

    D, Xi: the point to show (m, nearest; default the first); bins: bins per panel; log: log counts.
    """
    D = pick(cube, "D", D)
    Xi = pick(cube, "Xi", Xi)
    thetas = values(cube["theta"])
    ncols = min(len(thetas), 3)
    nrows = int(np.ceil(len(thetas) / ncols))
    fig, axes = new_figure(nrows, ncols, figsize=(3.3 * ncols, 3.0 * nrows))
    for k, ax in enumerate(axes.flat):
        if k >= len(thetas):
            ax.set_visible(False)
            continue
        theta = float(thetas[k])
        sel = dict(D=D, theta=theta, Xi=Xi)
        trapped, others = trapped_distances(cube, **sel)
        ax.set_title(f"({PANEL_LETTERS[k]}) θ = {theta:g}°")
        ax.set_xlabel("stopping distance L (mm)")
        ax.set_ylabel("balls per bin")
        if trapped.size == 0:
            no_data(ax, "no trapped balls")
            continue
        L_mm = trapped * MM
        top = float(np.quantile(L_mm, 0.99)) * 1.05 or 1.0
        edges = np.linspace(0.0, top, bins + 1)
        ax.hist(L_mm, bins=edges, histtype="stepfilled", color="0.8", edgecolor="0.3",
                label=f"trapped: {trapped.size} balls" + (f" ({others} not trapped)" if others else ""))
        alpha = scalar(fit, "alpha", **sel)
        alpha_se = scalar(fit, "alpha_se", **sel)
        L0 = scalar(fit, "L0", **sel)
        if np.isfinite(alpha) and np.isfinite(L0) and alpha > 0:
            point = cube.sel(sel)
            L_all = values(point["stop_distance"])
            n_tail = int(np.sum(np.isfinite(L_all) & (L_all > L0)))
            width = (edges[1] - edges[0]) / MM
            x = np.linspace(L0 * MM, top, 200)
            curve = n_tail * alpha * width * np.exp(-alpha * (x / MM - L0))
            se = f" ± {alpha_se / CM:.1g}" if np.isfinite(alpha_se) else ""
            ax.plot(x, curve, color="C1", label=f"exponential tail, α = {alpha / CM:.2g}{se} cm⁻¹")
            ax.axvline(L0 * MM, color="C1", ls=":", lw=0.8, label=f"{L_0} = {L0 * MM:.2g} mm")
        else:
            ax.text(0.97, 0.6, "no tail fit", transform=ax.transAxes, ha="right", color="C1")
        if log:
            ax.set_yscale("log")
        ax.set_xlim(0.0, top)
        if not log:
            ax.set_ylim(0.0, ax.get_ylim()[1] * 1.45)   # room for the legend above the bars
        ax.legend(loc="upper right")
    fig.suptitle(engine_title(cube, f"Stopping distances, {D_label(D)}, {XI} = {Xi * CM:.2g} cm"))
    return fig
