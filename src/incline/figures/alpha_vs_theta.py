"""Figs. 2 and 3 (`alpha`, `alphaggb`): the decay constant α of the stopping-distance tails vs θ.

Both fitted branches are drawn: the linear α = b − a′ sin θ below the data-chosen split, whose zero
is θ_T (marked on the θ axis, with its CI), and α = exp(−a D³ sin²θ) (in cm⁻¹, as the paper reads it)
above it. The same function draws the DEM campaign (Fig. 2) and the 2D stochastic model's (Fig. 3);
the title names the engine.

Paper layer (Fig. 2): its α(3.5°) and α(5°) of Fig. 1 and its θ_T, for the D it gives them. Fig. 3 gets
none: the paper says the model's values differ from the experiment's and prints none (a note says so).
"""
import numpy as np

from incline.figures import _common as c
from incline.fit import alpha_exponential, alpha_linear


def draw_paper(ax, cube, paper, D_values):
    """The paper's α points and θ_T of Fig. 2 for the D it gives them, or the note for the 2D model."""
    if not paper:
        return []
    if cube.attrs.get("engine") == "bds2d":
        return [c.paper_note(ax, "no numbers for the stochastic model (its values differ from the experiment's)")]
    handles = []
    for D in D_values:
        D_mm = D * c.MM
        if abs(c.paper_number(c.paper_entry(paper, "histograms", "D_mm")) - D_mm) <= 0.15:
            rows = c.paper_entry(paper, "histograms", "alpha_per_cm", default=[])
            at = ", ".join(f"{r['theta_deg']:g}°" for r in rows)
            handles.append(c.paper_points(ax, [r["theta_deg"] for r in rows], [c.paper_number(r) for r in rows],
                                          f"α at {at} (Fig. 1)"))
        row = c.paper_row(c.paper_entry(paper, "transition", "theta_T_deg"), D_mm=D_mm)
        if row:
            handles.append(c.paper_vline(ax, c.paper_number(row), f"{c.THETA_T} = {c.paper_number(row):g}° "
                                         f"(D = {row['D_mm']:g} mm)"))
    return handles


@c.styled
def plot(cube, fit, Xi=None, title=None, paper=None):
    """α (cm⁻¹) vs θ (degree) for every D of the fit at one run-up Xi (m; default the first);
    paper: the parsed paper_values.yaml."""
    Xi = c.pick(fit, "Xi", Xi)
    fig, ax = c.single_panel()
    thetas = c.values(fit["theta"])
    lo, hi = float(np.min(thetas)), float(np.max(thetas))
    handles = []
    for k, D, color, marker in c.per_D(fit):
        alpha, yerr = c.point_errorbars(fit, "alpha", 1 / c.CM, D=D, Xi=Xi)
        handles.append(ax.errorbar(thetas, alpha, yerr=yerr, ls="none", **marker,
                                   label=f"α of the tail fits (95% CI), {c.D_label(D)}"))
        sel = dict(D=D, Xi=Xi)
        theta_T = c.scalar(fit, "theta_T", **sel)
        split = c.scalar(fit, "branch_theta", **sel)
        b, a_prime = c.scalar(fit, "alpha_b", **sel), c.scalar(fit, "alpha_a_prime", **sel)
        a_exp = c.scalar(fit, "alpha_a_exp", **sel)
        if np.isfinite(b) and np.isfinite(a_prime):
            end = theta_T if np.isfinite(theta_T) else (split if np.isfinite(split) else hi)
            grid = np.linspace(lo, end, 100)
            handles += ax.plot(grid, alpha_linear(grid, b, a_prime) / c.CM, color=color, ls="--",
                               label=f"b − a′ sin θ: b = {b / c.CM:.3g}, a′ = {a_prime / c.CM:.3g} cm⁻¹")
        if np.isfinite(a_exp):
            start = split if np.isfinite(split) else lo
            grid = np.linspace(start, hi, 100)
            handles += ax.plot(grid, alpha_exponential(grid, a_exp, D) / c.CM, color=color, ls="-",
                               label=f"exp(−a D³ sin²θ) cm⁻¹: a = {a_exp:.3g} m⁻³")
        handles.append(c.mark_theta_T(ax, fit, color, row=k, **sel)[0])
    handles += draw_paper(ax, cube, paper, c.values(fit["D"]))
    ax.set_ylim(bottom=0.0)
    ax.set_xlim(lo - 0.3, hi + 0.3)
    c.finish(ax, "θ (degree)", "α (cm⁻¹)",
             title or c.engine_title(cube, f"Decay constant α of the stopping distances, {c.XI} = {Xi * c.CM:.2g} cm"),
             handles, loc="upper right")
    return fig
