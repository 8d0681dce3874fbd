"""The sensitivity map as a heatmap (results/sensitivity/heatmap.png).

One row per scorecard row, one column per parameter; a cell is the row's change per step (central
difference, or the one-sided one) in units of the row's scorecard tolerance, signed, on a diverging
colormap clipped at ±3; its number is written in it. A cell whose 95% paired-bootstrap interval
contains 0 is hatched; a row that fails at the default point is labelled in bold, a one-sided
parameter's column marked "(+ only)".
"""
import numpy as np
from matplotlib.colors import TwoSlopeNorm

from ._common import new_figure, styled

CLIP = 3.0


@styled
def plot(jacobian):
    z = np.asarray(jacobian["central_over_tolerance"].values, dtype=np.float64)
    rows = [str(r) for r in jacobian["row"].values]
    params = [str(p) + ("" if not s else f"\n({'+' if s == 'up' else '−'} only)")
              for p, s in zip(jacobian["parameter"].values, jacobian["one_sided"].values, strict=True)]
    n_row, n_par = z.shape
    fig, axes = new_figure(figsize=(max(4.5, 2.6 + 0.6 * n_par), 1.4 + 0.22 * n_row))
    ax = axes[0, 0]
    shown = np.clip(np.where(np.isfinite(z), z, 0.0), -CLIP, CLIP)
    image = ax.imshow(shown, cmap="RdBu_r", norm=TwoSlopeNorm(0.0, -CLIP, CLIP), aspect="auto")
    unresolved = np.asarray(jacobian["ci_spans_zero"].values, dtype=bool)
    for i in range(n_row):
        for j in range(n_par):
            if unresolved[i, j]:
                ax.add_patch(_hatch(j, i))
            text = "—" if not np.isfinite(z[i, j]) else f"{z[i, j]:+.1f}"
            ax.text(j, i, text, ha="center", va="center", fontsize=6,
                    color="white" if np.isfinite(z[i, j]) and abs(z[i, j]) > 0.6 * CLIP else "black")
    ax.set_xticks(range(n_par), params, rotation=60, ha="right", fontsize=6)
    ax.set_yticks(range(n_row), rows, fontsize=6)
    fails = np.asarray(jacobian["passes_at_default"].values) == 0
    for label, fail in zip(ax.get_yticklabels(), fails, strict=True):
        label.set_fontweight("bold" if fail else "normal")
    colorbar = fig.colorbar(image, ax=ax, shrink=0.8)
    colorbar.set_label("change per step / tolerance", fontsize=7)
    colorbar.ax.tick_params(labelsize=6)
    ax.set_title("hatched: 95% CI contains 0 · bold: fails at the default", fontsize=6)
    return fig


def _hatch(x, y):
    from matplotlib.patches import Rectangle
    return Rectangle((x - 0.5, y - 0.5), 1, 1, fill=False, hatch="///", edgecolor="0.4", linewidth=0)
