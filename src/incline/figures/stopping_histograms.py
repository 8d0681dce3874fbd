"""Fig. 1 (`expo`): histograms of the stopping distance L with the exponential-tail fits drawn over them.

One panel per θ, for one ball diameter D and run-up X_i. The curve is the fitted tail
N(L) = n_tail α w exp(−α (L − L0)) above the threshold L0 (w the bin width, n_tail the balls beyond L0,
escaped ones included), so it is the maximum-likelihood fit, not a fit to the bins.

Paper layer: the paper's tail (α = 2.9 and 0.5 cm⁻¹ at 3.5° and 5°) with the same normalisation above
the same L0, and the paper's peak, L ≈ D.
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
    paper_entry,
    paper_line,
    paper_number,
    paper_row,
    paper_vline,
    pick,
    scalar,
    styled,
    trapped_distances,
    values,
)


def _paper_tail(ax, paper, D, theta, L0, n_tail, width, top):
    """The paper's α at this (D, θ) as a tail normalised like ours (n_tail balls beyond L0, m), if it has one."""
    if abs(paper_number(paper_entry(paper, "histograms", "D_mm")) - D * MM) > 0.15:
        return
    row = paper_row(paper_entry(paper, "histograms", "alpha_per_cm"), tol={"theta_deg": 0.3}, theta_deg=theta)
    alpha = paper_number(row) * CM if row else np.nan
    if not np.isfinite(alpha) or alpha <= 0 or n_tail <= 0:
        return
    x = np.linspace(L0 * MM, top, 200)
    paper_line(ax, x, n_tail * alpha * width * np.exp(-alpha * (x / MM - L0)),
               f"tail α = {alpha / CM:g} cm⁻¹ (scaled as ours)")


@styled
def plot(cube, fit, bins=30, D=None, Xi=None, log=False, paper=None):
    """Histograms of L (mm) per θ at one (D, X_i) of the cube, with the fitted exponential tails.

    D, Xi: the point to show (m, nearest; default the first); bins: bins per panel; log: log counts;
    paper: the parsed paper_values.yaml (its tails and peak drawn where given).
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
        counts, _, _ = ax.hist(L_mm, bins=edges, histtype="stepfilled", color="0.8", edgecolor="0.3",
                label=f"trapped: {trapped.size} balls" + (f" ({others} not trapped)" if others else ""))
        alpha = scalar(fit, "alpha", **sel)
        alpha_se = scalar(fit, "alpha_se", **sel)
        L0 = scalar(fit, "L0", **sel)
        L_all = values(cube.sel(sel)["stop_distance"])
        width = (edges[1] - edges[0]) / MM
        L0_paper = L0 if np.isfinite(L0) else 0.0
        _paper_tail(ax, paper, D, theta, L0_paper, int(np.sum(np.isfinite(L_all) & (L_all > L0_paper))), width, top)
        if paper is not None and paper_entry(paper, "histograms", "peak_distance") is not None:
            paper_vline(ax, D * MM, f"peak near L ≈ D = {D * MM:.2g} mm", ls=":")
        if np.isfinite(alpha) and np.isfinite(L0) and alpha > 0:
            n_tail = int(np.sum(np.isfinite(L_all) & (L_all > L0)))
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
            ax.set_ylim(0.0, float(np.max(counts)) * 1.6)   # room for the legend above the bars
        ax.legend(loc="upper right")
    fig.suptitle(engine_title(cube, f"Stopping distances, {D_label(D)}, {XI} = {Xi * CM:.2g} cm"))
    return fig
