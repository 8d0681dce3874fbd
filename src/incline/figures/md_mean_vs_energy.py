"""Fig. 9 (`Lsim`): the simulated (MD) mean stopping distance vs the ball's initial kinetic energy.

The ball leaves the sheet rolling (ω = V_i/R), so E = ½ m V_i² + ½ (2/5) m R² ω² = (7/10) m V_i²,
with m from D and the steel density. The fitted linear part L̃ = V²/2K + j is drawn where the fit
has K (solid over its range, dotted below); the top axis gives V_i.

Paper layer: the text gives no number for the curve; it says Fig. 10(a)'s start, v_i = 20 cm/s, lies near
the lower end of the linear region, drawn as that energy.
"""
import numpy as np

from incline.constants import STEEL_DENSITY
from incline.figures import _common as c
from incline.figures.mean_vs_runup import linear_part
from incline.launch import speed_from_runup

MICROJOULE = 1e6


@c.styled
def plot(cube, fit, theta=None, density=None, paper=None):
    """L̃ ± SE (cm) vs E (µJ) for every D of the fit at one θ (default the first);
    paper: the parsed paper_values.yaml."""
    theta = c.pick(fit, "theta", theta)
    density = density or float(cube.attrs.get("ball_density", STEEL_DENSITY))
    fig, ax = c.single_panel()
    Xi = c.values(fit["Xi"])
    energy_to_speed = None
    for _, D, color, marker in c.per_D(fit):
        mass = density * np.pi * D**3 / 6
        rolling = 0.7 * mass
        V = c.values(fit["V_i"].sel(D=D, theta=theta))
        E = rolling * V**2
        L, yerr = c.point_errorbars(fit, "L_mean", c.CM, D=D, theta=theta)
        n = c.values(fit["n"].sel(D=D, theta=theta)) if "n" in fit else np.array([np.nan])
        per_speed = f", {np.nanmedian(n):.0f} balls per speed" if np.isfinite(n).any() else ""
        ax.errorbar(E * MICROJOULE, L, yerr=yerr, ls="none", label=f"{c.LMEAN} ± SE, {c.D_label(D)}{per_speed}",
                    **marker)
        x_grid = np.linspace(0.0, float(np.nanmax(Xi)) * 1.05, 200)
        part = linear_part(fit, D, theta, x_grid, V, L / c.CM, yerr[0] / c.CM)
        if part is not None:
            line, x_from, label = part
            E_grid = rolling * speed_from_runup(x_grid, theta) ** 2
            solid = x_grid >= x_from
            ax.plot(E_grid[solid] * MICROJOULE, line[solid] * c.CM, color=color, label=label)
            ax.plot(E_grid[~solid] * MICROJOULE, line[~solid] * c.CM, color=color, ls=":")
        if energy_to_speed is None:
            energy_to_speed = rolling
    V_linear = c.paper_number(c.paper_entry(paper, "md", "linear_region_from_cm_s")) / c.CM
    if energy_to_speed is not None and np.isfinite(V_linear):
        c.paper_vline(ax, energy_to_speed * V_linear**2 * MICROJOULE,
                      f"linear region from about {c.VI} = {V_linear * c.CM:g} cm/s (Sec. V)")
    if energy_to_speed is not None:
        m7 = energy_to_speed

        def forward(E_uJ):
            return np.sqrt(np.clip(np.asarray(E_uJ, dtype=float), 0, None) / MICROJOULE / m7) * c.CM

        def inverse(V_cm):
            return m7 * (np.asarray(V_cm, dtype=float) / c.CM) ** 2 * MICROJOULE

        top = ax.secondary_xaxis("top", functions=(forward, inverse))
        V_max = forward(ax.get_xlim()[1])
        step = 10.0 if V_max > 25 else 5.0
        top.set_xticks(np.arange(step, V_max + 1e-9, step) if np.isfinite(V_max) else [])
        top.set_xlabel(f"launch speed {c.VI} (cm/s)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    c.finish(ax, r"initial kinetic energy $E = \frac{1}{2}mV_i^2 + \frac{1}{2}I\omega^2$ (µJ)",
             f"mean stopping distance {c.LMEAN} (cm)",
             c.engine_title(cube, f"Mean stopping distance vs kinetic energy, θ = {theta:g}°"), loc="upper left")
    return fig
