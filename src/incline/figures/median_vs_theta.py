"""Fig. 4 (`L*`): the median stopping distance L* vs θ for several D, with the fits L* = A/|θ − θ_T|.

L* is the Kaplan–Meier median of the fit file, with its CI as error bars; the curves are drawn below
θ_T, where the fit applies, and θ_T is marked on the θ axis for each D. Where the fit file has θ_AB (the
angle at which a fit of L* = A/(θ_AB − θ) diverges, the scorecard's A–B transition), it is marked at the
top of the axes with its CI, beside the paper's.

Paper layer: its A–B transition angles θ_AB (2.5° for 10.3 mm, 4.4° for 3 mm) for the D it gives them.
"""
import numpy as np

from incline.figures import _common as c


def draw_median_curves(ax, fit, thetas, color, label, marker, row=0, **sel):
    """The L* points of one (D, X_i) with error bars, the A/|θ − θ_T| fit and θ_T: the legend handles."""
    L_star, yerr = c.point_errorbars(fit, "L_star", c.CM, **sel)
    handles = [ax.errorbar(thetas, L_star, yerr=yerr, ls="none", label=label, **marker)]
    theta_T = c.scalar(fit, "theta_T", **sel)
    A = c.scalar(fit, "L_star_amplitude", **sel)
    lo = float(np.min(thetas))
    if np.isfinite(theta_T) and np.isfinite(A) and theta_T > lo:
        grid = np.linspace(lo, theta_T - 0.03 * (theta_T - lo), 200)
        handles += ax.plot(grid, A / np.abs(grid - theta_T) * c.CM, color=color, ls="-", lw=1.0,
                           label=f"A/|θ − {c.THETA_T}|, A = {A * c.CM:.2g} cm·deg")
    handles.append(c.mark_theta_T(ax, fit, color, row=row, **sel)[0])
    theta_AB = c.scalar(fit, "theta_AB", **sel)
    if np.isfinite(theta_AB):
        low, high = c.scalar(fit, "theta_AB_ci_low", **sel), c.scalar(fit, "theta_AB_ci_high", **sel)
        has_ci = np.isfinite(low) and np.isfinite(high)
        xerr = [[max(theta_AB - low, 0.0)], [max(high - theta_AB, 0.0)]] if has_ci else None
        handles.append(ax.errorbar([theta_AB], [0.97 - 0.035 * row], xerr=xerr, marker="^", color=color, ls="none",
                                   capsize=3, transform=ax.get_xaxis_transform(), clip_on=False,
                                   label=f"{c.THETA_AB} = {theta_AB:.2f}°" + (f" [{low:.2f}, {high:.2f}]" if has_ci
                                                                          else "") + f" (L* = A/({c.THETA_AB} − θ))"))
    return handles


def draw_paper_theta_AB(ax, paper, D_values, note=""):
    """The paper's θ_AB for each D it gives one (a dashed black line each, a line style per D)."""
    handles = []
    for k, D in enumerate(D_values):
        row = c.paper_row(c.paper_entry(paper, "transition", "theta_AB_deg"), D_mm=D * c.MM)
        if row:
            value = c.paper_number(row)
            handles.append(c.paper_vline(ax, value, f"{c.THETA_AB} = {value:g}° (D = {row['D_mm']:g} mm){note}",
                                         ls=c.PAPER_LINESTYLES[k % len(c.PAPER_LINESTYLES)]))
    return handles


def median_figure(cube, fit, curves, log, paper, paper_D, title, note=""):
    """Figs. 4 and 5: one L* curve per (label, colour, marker keywords, selection) of curves, θ_T of each,
    the paper's θ_AB for the diameters paper_D (m), on a log L* axis unless log is False."""
    fig, ax = c.single_panel(figsize=(9.0, 4.8))   # the legend (up to ~15 entries) beside the axes, not over the data
    if log:   # before the data: an axis with no positive value then keeps its default limits
        ax.set_yscale("log")
    thetas = c.values(fit["theta"])
    handles = []
    for k, (label, color, marker, sel) in enumerate(curves):
        handles += draw_median_curves(ax, fit, thetas, color, label, marker, row=k, **sel)
    handles += draw_paper_theta_AB(ax, paper, paper_D, note)
    c.finish(ax, "θ (degree)", f"median stopping distance {c.LSTAR} (cm)", c.engine_title(cube, title), handles,
             loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=7)
    return fig


@c.styled
def plot(cube, fit, Xi=None, log=True, paper=None):
    """L* (cm) vs θ (degree) for every D of the fit at one run-up Xi (m; default the first);
    paper: the parsed paper_values.yaml."""
    Xi = c.pick(fit, "Xi", Xi)
    curves = [(f"{c.LSTAR} (95% CI), {c.D_label(D)}", color, marker, dict(D=D, Xi=Xi))
              for _, D, color, marker in c.per_D(fit, c.FIG4_MARKERS, reverse=True)]
    return median_figure(cube, fit, curves, log, paper, c.values(fit["D"])[::-1],
                         f"Median stopping distance, {c.XI} = {Xi * c.CM:.2g} cm")
