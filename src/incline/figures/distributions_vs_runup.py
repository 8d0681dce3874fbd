"""Fig. 6 (`fantasmitas`): stopping-distance distributions at four run-ups X_i (V_i² ∝ X_i).

At a small θ (2° in the paper) the distributions are narrow and shift to larger L as X_i grows.
Each is drawn with its mean L̃ ± SE from the fit file marked above it.
"""
import numpy as np

from incline.figures._common import (
    CM,
    LMEAN,
    VI,
    XI,
    D_label,
    engine_title,
    nearest_values,
    new_figure,
    no_data,
    pick,
    scalar,
    styled,
    trapped_distances,
    values,
)

PAPER_RUNUPS = (0.005, 0.045, 0.105, 0.165)   # m, Fig. 6


@styled
def plot(cube, fit, bins=20, D=None, theta=None, Xi=PAPER_RUNUPS):
    """Histograms of L (cm) for the run-ups nearest to Xi (m), at one D and θ (default: largest D, first θ).

    Xi=None shows every run-up of the cube.
    """
    D = pick(cube, "D", D, index=-1)
    theta = pick(cube, "theta", theta)
    runups = values(cube["Xi"]) if Xi is None else nearest_values(cube, "Xi", Xi)
    fig, axes = new_figure()
    ax = axes[0, 0]
    samples = [trapped_distances(cube, D=D, theta=theta, Xi=x) for x in runups]
    pooled = np.concatenate([s[0] for s in samples]) * CM
    if pooled.size == 0:
        no_data(ax, "no trapped balls")
        edges = np.linspace(0.0, 1.0, bins + 1)
    else:
        edges = np.linspace(0.0, float(np.max(pooled)) * 1.05, bins + 1)
    top = 0.0
    for k, (x, (trapped, others)) in enumerate(zip(runups, samples, strict=True)):
        color = f"C{k}"
        V = scalar(fit, "V_i", D=D, theta=theta, Xi=x)
        label = f"{XI} = {x * CM:.3g} cm" + (f" ({VI} = {V * CM:.2g} cm/s)" if np.isfinite(V) else "")
        if others:
            label += f", {others} not trapped"
        counts, _, _ = ax.hist(trapped * CM, bins=edges, histtype="step", color=color, lw=1.4,
                               label=label)
        top = max(top, float(np.max(counts)) if counts.size else 0.0)
        mean = scalar(fit, "L_mean", D=D, theta=theta, Xi=x)
        se = scalar(fit, "L_mean_se", D=D, theta=theta, Xi=x)
        samples[k] = (mean, se, color)
    for mean, se, color in samples:
        if np.isfinite(mean):
            ax.errorbar([mean * CM], [top * 1.08], xerr=[[se * CM if np.isfinite(se) else 0.0]] * 2,
                        marker="v", color=color, ls="none")
    ax.set_ylim(0.0, top * 1.6 + 1.0)
    ax.set_xlim(edges[0], edges[-1])
    ax.set_xlabel("stopping distance L (cm)")
    ax.set_ylabel("balls per bin")
    ax.legend(loc="upper right", title=f"▼ mean {LMEAN} ± SE")
    ax.set_title(engine_title(cube, f"Distributions vs run-up, {D_label(D)}, θ = {theta:g}°"))
    return fig
