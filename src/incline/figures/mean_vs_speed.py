"""Fig. 8 (`curvas`): L̃ vs launch speed V_i for several D, with the phenomenological model curves.

Each curve is the model's L̃(V) (incline.fit.model_L): (V² − V_l²)/2K + (V_l − V_min)/a above V_l and
(V − V_min)/a below, with the fitted K(D), V_l(D), a, V_min of the fit file (Table I), drawn from
max(V_min, 0); V_l is marked on each curve.

Paper layer: the same model with Table I's K and V_l per D and its a and V_min (0.03 s⁻¹, and zero, as
the paper gives them), dashed. Its a contradicts its own distances (V_l/a is metres of viscous travel),
so its curves lie far above the data; the axes keep to ours and a note gives where the paper's curves are.
"""
import numpy as np

from incline.figures import _common as c
from incline.fit import model_L


def paper_model(paper):
    """(a in s-1, V_min in m/s, note) of the paper's model: its a, and V_min = 0 where it says 'zero'."""
    a = c.paper_number(c.paper_entry(paper, "table1", "a_per_s"))
    V_min = c.paper_number(c.paper_entry(paper, "table1", "V_min"), 0.0) / c.CM
    return a, V_min


def draw_paper(ax, paper, D, grid, style):
    """The paper's model curve at D (Table I's K, V_l; its a, V_min): the handle and its lowest L̃ (m)."""
    row = c.paper_row(c.paper_entry(paper, "table1", "rows"), D_mm=D * c.MM)
    a, V_min = paper_model(paper)
    if not row or not np.isfinite(a) or a <= 0:
        return None, np.nan
    K, V_l = float(row["K_m_s2"]), float(row["V_l_cm_s"]) / c.CM
    L = model_L(grid, K, V_l, a, V_min)
    handle = c.paper_line(ax, grid * c.CM, L * c.CM, f"{row['D_mm']:g} mm (K = {K:g} m/s², "
                          f"{c.V_L} = {V_l * c.CM:g} cm/s)", **style)
    return handle, float(model_L(np.array([max(V_l, V_min)]), K, V_l, a, V_min)[0])


@c.styled
def plot(cube, fit, theta=None, paper=None):
    """L̃ ± SE (cm) vs V_i (cm/s) for every D of the fit at one θ (default the first); with paper (the parsed
    paper_values.yaml) a second panel, log L̃, holds ours beside the paper's Table I curves."""
    theta = c.pick(fit, "theta", theta)
    has_paper = c.paper_entry(paper, "table1", "rows") is not None
    fig, axes = c.new_figure(1, 1 + has_paper, figsize=(11.0 if has_paper else 6.4, 4.8))
    ax = axes[0, 0]
    V_top = 0.0
    handles, points = [], []
    for _, D, color, marker in c.per_D(fit, reverse=True):
        L, yerr = c.point_errorbars(fit, "L_mean", c.CM, D=D, theta=theta)
        V = c.values(fit["V_i"].sel(D=D, theta=theta))
        handles.append(ax.errorbar(V * c.CM, L, yerr=yerr, ls="none", label=c.D_label(D), **marker))
        points.append((D, V, L, marker))
        if np.isfinite(V).any():
            V_top = max(V_top, float(np.nanmax(V)))
        K, V_l, a, V_min = (c.scalar(fit, name, D=D) for name in ("K", "V_l", "a", "V_min"))
        if not c.finite([K, V_l, a, V_min]).all() or K <= 0 or a <= 0 or not np.isfinite(V).any():
            continue
        grid = np.linspace(max(V_min, 0.0), float(np.nanmax(V)) * 1.05, 300)
        ax.plot(grid * c.CM, model_L(grid, K, V_l, a, V_min) * c.CM, color=color, lw=1.0)
        ax.plot([V_l * c.CM], [model_L(V_l, K, V_l, a, V_min) * c.CM], marker="|",
                color=color, markersize=10, ls="none")
    handles += ax.plot([], [], color="0.3", lw=1.0, label=f"model: K above {c.V_L} (|), viscous a below")
    V_axis = V_top * 1.08 if V_top > 0 else 1.0
    ax.set_xlim(0.0, V_axis * c.CM)
    ax.set_ylim(bottom=0.0)
    c.finish(ax, f"launch speed {c.VI} (cm/s)", f"mean stopping distance {c.LMEAN} (cm)",
             f"(a) ours, θ = {theta:g}°", handles, loc="upper left", ncols=2)
    if has_paper:
        _paper_panel(axes[0, 1], paper, points, V_axis)
    fig.suptitle(c.engine_title(cube, f"Mean stopping distance vs launch speed, θ = {theta:g}°"))
    return fig


def _paper_panel(ax, paper, points, V_axis):
    """Ours (points) beside the paper's Table I model curves, on a log L̃ axis that holds both."""
    handles = []
    grid = np.linspace(0.0, V_axis, 300)
    for k, (D, V, L, marker) in enumerate(points):   # ours first: the paper's curves lie under them
        ax.plot(V * c.CM, np.where(L > 0, L, np.nan), ls="none", **marker)
        handle, _ = draw_paper(ax, paper, D, grid, dict(ls=c.PAPER_LINESTYLES[k % len(c.PAPER_LINESTYLES)], lw=1.0))
        if handle is not None:
            handles.append(handle)
    a, V_min = paper_model(paper)
    ax.set_yscale("log")
    ax.set_xlim(0.0, V_axis * c.CM)
    ax.set_ylim(top=ax.get_ylim()[1] * 60)   # room for the legend above the paper's curves
    c.paper_note(ax, f"Table I's model with a = {a:g} s⁻¹ and {c.V_MIN} = {V_min * c.CM:g}, as printed:\n"
                 "(V_l − V_min)/a is metres of viscous travel, against ~15 cm\nmeasured "
                 "(the scorecard's note on a). Points: ours, as in (a).", x=0.25 * V_axis * c.CM, y=26.0,
                 transform=ax.transData, va="center", fontsize=6.5)
    c.finish(ax, f"launch speed {c.VI} (cm/s)", f"{c.LMEAN} (cm, log)", "(b) beside the paper's Table I model",
             handles, loc="upper left", ncols=2, fontsize=6)
