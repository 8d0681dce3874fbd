"""Fig. 8 (`curvas`): L̃ vs launch speed V_i for several D, with the phenomenological model curves.

Each curve is the model's L̃(V) (incline.fit.model_L): (V² − V_l²)/2K + (V_l − V_min)/a above V_l and
(V − V_min)/a below, with the fitted K(D), V_l(D), a, V_min of the fit file (Table I), drawn from
max(V_min, 0); V_l is marked on each curve.
"""
import numpy as np

from incline.figures._common import (
    CM,
    LMEAN,
    V_L,
    VI,
    D_label,
    engine_title,
    finite,
    marker_for_D,
    marker_kw,
    new_figure,
    pick,
    point_errorbars,
    scalar,
    styled,
    values,
)
from incline.fit import model_L


@styled
def plot(cube, fit, theta=None):
    """L̃ ± SE (cm) vs V_i (cm/s) for every D of the fit at one θ (default the first)."""
    theta = pick(fit, "theta", theta)
    fig, axes = new_figure(figsize=(6.4, 4.8))
    ax = axes[0, 0]
    V_top = 0.0
    for k, D in enumerate(values(fit["D"])[::-1]):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k)
        L, yerr = point_errorbars(fit, "L_mean", CM, D=D, theta=theta)
        V = values(fit["V_i"].sel(D=D, theta=theta))
        ax.errorbar(V * CM, L, yerr=yerr, ls="none", label=D_label(D), **marker_kw(marker, filled, color))
        if np.isfinite(V).any():
            V_top = max(V_top, float(np.nanmax(V)))
        K, V_l, a, V_min = (scalar(fit, name, D=D) for name in ("K", "V_l", "a", "V_min"))
        if not finite([K, V_l, a, V_min]).all() or K <= 0 or a <= 0 or not np.isfinite(V).any():
            continue
        grid = np.linspace(max(V_min, 0.0), float(np.nanmax(V)) * 1.05, 300)
        ax.plot(grid * CM, model_L(grid, K, V_l, a, V_min) * CM, color=color, lw=1.0)
        ax.plot([V_l * CM], [model_L(V_l, K, V_l, a, V_min) * CM], marker="|",
                color=color, markersize=10, ls="none")
    ax.plot([], [], color="0.3", lw=1.0, label=f"model: K above {V_L} (|), viscous a below")
    ax.set_xlabel(f"launch speed {VI} (cm/s)")
    ax.set_ylabel(f"mean stopping distance {LMEAN} (cm)")
    ax.set_xlim(0.0, V_top * CM * 1.08 if V_top > 0 else None)
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="upper left", ncols=2)
    ax.set_title(engine_title(cube, f"Mean stopping distance vs launch speed, θ = {theta:g}°"))
    return fig
