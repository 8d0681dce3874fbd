"""Fig. 9 (`Lsim`): the simulated (MD) mean stopping distance vs the ball's initial kinetic energy.

The ball leaves the sheet rolling (ω = V_i/R), so E = ½ m V_i² + ½ (2/5) m R² ω² = (7/10) m V_i²,
with m from D and the steel density. The fitted linear part L̃ = V²/2K + j is drawn where the fit
has K (solid over its range, dotted below); the top axis gives V_i.
"""
import numpy as np

from incline.constants import STEEL_DENSITY
from incline.figures._common import (
    CM,
    LMEAN,
    VI,
    D_label,
    engine_title,
    marker_for_D,
    marker_kw,
    new_figure,
    pick,
    point_errorbars,
    styled,
    values,
)
from incline.figures.mean_vs_runup import linear_part
from incline.launch import speed_from_runup

MICROJOULE = 1e6


@styled
def plot(cube, fit, theta=None, density=None):
    """L̃ ± SE (cm) vs E (µJ) for every D of the fit at one θ (default the first)."""
    theta = pick(fit, "theta", theta)
    density = density or float(cube.attrs.get("ball_density", STEEL_DENSITY))
    fig, axes = new_figure()
    ax = axes[0, 0]
    Xi = values(fit["Xi"])
    energy_to_speed = None
    for k, D in enumerate(values(fit["D"])):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k)
        mass = density * np.pi * D**3 / 6
        rolling = 0.7 * mass
        V = values(fit["V_i"].sel(D=D, theta=theta))
        E = rolling * V**2
        L, yerr = point_errorbars(fit, "L_mean", CM, D=D, theta=theta)
        n = values(fit["n"].sel(D=D, theta=theta)) if "n" in fit else np.array([np.nan])
        per_speed = f", {np.nanmedian(n):.0f} balls per speed" if np.isfinite(n).any() else ""
        ax.errorbar(E * MICROJOULE, L, yerr=yerr, ls="none", label=f"{LMEAN} ± SE, {D_label(D)}{per_speed}",
                    **marker_kw(marker, filled, color))
        x_grid = np.linspace(0.0, float(np.nanmax(Xi)) * 1.05, 200)
        part = linear_part(fit, D, theta, x_grid, V, L / CM, yerr[0] / CM)
        if part is not None:
            line, x_from, label = part
            E_grid = rolling * speed_from_runup(x_grid, theta) ** 2
            solid = x_grid >= x_from
            ax.plot(E_grid[solid] * MICROJOULE, line[solid] * CM, color=color, label=label)
            ax.plot(E_grid[~solid] * MICROJOULE, line[~solid] * CM, color=color, ls=":")
        if energy_to_speed is None:
            energy_to_speed = rolling
    if energy_to_speed is not None:
        m7 = energy_to_speed

        def forward(E_uJ):
            return np.sqrt(np.clip(np.asarray(E_uJ, dtype=float), 0, None) / MICROJOULE / m7) * CM

        def inverse(V_cm):
            return m7 * (np.asarray(V_cm, dtype=float) / CM) ** 2 * MICROJOULE

        top = ax.secondary_xaxis("top", functions=(forward, inverse))
        V_max = forward(ax.get_xlim()[1])
        step = 10.0 if V_max > 25 else 5.0
        top.set_xticks(np.arange(step, V_max + 1e-9, step) if np.isfinite(V_max) else [])
        top.set_xlabel(f"launch speed {VI} (cm/s)")
    ax.set_xlabel(r"initial kinetic energy $E = \frac{1}{2}mV_i^2 + \frac{1}{2}I\omega^2$ (µJ)")
    ax.set_ylabel(f"mean stopping distance {LMEAN} (cm)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="upper left")
    ax.set_title(engine_title(cube, f"Mean stopping distance vs kinetic energy, θ = {theta:g}°"))
    return fig
