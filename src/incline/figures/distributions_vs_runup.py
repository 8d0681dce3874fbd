"""Fig. 6 (`fantasmitas`): stopping-distance distributions at four run-ups X_i (V_i² ∝ X_i).

At a small θ (2° in the paper) the distributions are narrow and shift to larger L as X_i grows.
Each is drawn with its mean L̃ ± SE from the fit file marked above it.

Paper layer: the paper prints no number for these distributions; it gives the linear-from X_i of this D
(10 cm for 10.3 mm) and Table I's K, so where our run-ups lie above it, the centres the paper's K puts
them at, L̃ + Δ(V²)/2K from our first such centre, are drawn as stars.
"""
import numpy as np

from incline.figures import _common as c
from incline.figures.mean_vs_runup import paper_K
from incline.launch import speed_from_runup

PAPER_RUNUPS = (0.005, 0.045, 0.105, 0.165)   # m, Fig. 6


def draw_paper(ax, paper, D, theta, marks, height):
    """Stars where Table I's K puts the centres of the run-ups above the paper's linear-from X_i, counted
    from our first centre there; a note where fewer than two of ours lie there."""
    row = c.paper_row(c.paper_entry(paper, "energy", "linear_L_vs_Xi_above_cm"), D_mm=D * c.MM)
    K = paper_K(paper, D)
    if not row or not np.isfinite(K):
        return
    linear = [(x, mean) for x, mean in marks if x * c.CM >= c.paper_number(row) and np.isfinite(mean)]
    if len(linear) < 2:
        c.paper_note(ax, f"linear in {c.XI} above {c.paper_number(row):g} cm with K = {K:g} m/s² (Table I): "
                     "fewer than two of these run-ups there")
        return
    (x0, L0), V0 = linear[0], speed_from_runup(linear[0][0], theta)
    x = np.array([x for x, _ in linear[1:]])
    centres = L0 + (speed_from_runup(x, theta) ** 2 - V0**2) / (2 * K)
    c.paper_points(ax, centres * c.CM, np.full(x.shape, height),
                   f"centres from K = {K:g} m/s² (Table I), from ours at {c.XI} = {x0 * c.CM:.3g} cm")


@c.styled
def plot(cube, fit, bins=20, D=None, theta=None, Xi=PAPER_RUNUPS, paper=None):
    """Histograms of L (cm) for the run-ups nearest to Xi (m), at one D and θ (default: largest D, first θ).

    Xi=None shows every run-up of the cube; paper: the parsed paper_values.yaml.
    """
    D = c.pick(cube, "D", D, index=-1)
    theta = c.pick(cube, "theta", theta)
    runups = c.values(cube["Xi"]) if Xi is None else c.nearest_values(cube, "Xi", Xi)
    fig, ax = c.single_panel()
    samples = [c.trapped_distances(cube, D=D, theta=theta, Xi=x) for x in runups]
    pooled = np.concatenate([s[0] for s in samples]) * c.CM
    if pooled.size == 0:
        c.no_data(ax, "no trapped balls")
        edges = np.linspace(0.0, 1.0, bins + 1)
    else:
        edges = np.linspace(0.0, float(np.max(pooled)) * 1.05, bins + 1)
    top = 0.0
    for k, (x, (trapped, others)) in enumerate(zip(runups, samples, strict=True)):
        color = f"C{k}"
        V = c.scalar(fit, "V_i", D=D, theta=theta, Xi=x)
        label = f"{c.XI} = {x * c.CM:.3g} cm" + (f" ({c.VI} = {V * c.CM:.2g} cm/s)" if np.isfinite(V) else "")
        if others:
            label += f", {others} not trapped"
        counts, _, _ = ax.hist(trapped * c.CM, bins=edges, histtype="step", color=color, lw=1.4,
                               label=label)
        top = max(top, float(np.max(counts)) if counts.size else 0.0)
        mean = c.scalar(fit, "L_mean", D=D, theta=theta, Xi=x)
        se = c.scalar(fit, "L_mean_se", D=D, theta=theta, Xi=x)
        samples[k] = (mean, se, color)
    for mean, se, color in samples:
        if np.isfinite(mean):
            ax.errorbar([mean * c.CM], [top * 1.08], xerr=[[se * c.CM if np.isfinite(se) else 0.0]] * 2,
                        marker="v", color=color, ls="none")
    draw_paper(ax, paper, D, theta, [(x, s[0]) for x, s in zip(runups, samples, strict=True)], top * 1.2)
    ax.set_ylim(0.0, top * 1.6 + 1.0)
    ax.set_xlim(edges[0], edges[-1])
    c.finish(ax, "stopping distance L (cm)", "balls per bin",
             c.engine_title(cube, f"Distributions vs run-up, {c.D_label(D)}, θ = {theta:g}°"), loc="upper right",
             title=f"▼ mean {c.LMEAN} ± SE", fontsize=7)
    return fig
