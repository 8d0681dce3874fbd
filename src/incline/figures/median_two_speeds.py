"""Fig. 5 (`dosvelo`): L* vs θ for one D and two launch speeds, with θ_T fitted for each speed.

The claim it shows is that θ_T does not depend on V_i; both θ_T and their CIs are marked.

Paper layer: its θ_AB for this D (4.4° for 3 mm), the same at both of its launch speeds (≈ 5 and 45 cm/s).
"""
import numpy as np

from incline.figures import _common as c
from incline.figures.median_vs_theta import median_figure


@c.styled
def plot(cube, fit, D=None, log=True, paper=None):
    """L* (cm) vs θ (degree) at one D (m; default the first) for every run-up X_i of the fit;
    paper: the parsed paper_values.yaml."""
    D = c.pick(fit, "D", D)
    curves = []
    for k, Xi in enumerate(c.values(fit["Xi"])):
        color = f"C{k}"
        V = c.values(fit["V_i"].sel(D=D, Xi=Xi)) if "V_i" in fit else np.array([np.nan])
        speed = f"{c.VI} ≈ {np.nanmean(V) * c.CM:.2g} cm/s, " if np.isfinite(V).any() else ""
        curves.append((f"{c.LSTAR}, {speed}{c.XI} = {Xi * c.CM:.2g} cm", color, c.marker_kw("o", bool(k % 2), color),
                       dict(D=D, Xi=Xi)))
    speeds = c.paper_entry(paper, "transition", "theta_T_independent_of_Vi", "Vi_cm_s", default=[])
    note = f", at {c.VI} ≈ {' and '.join(f'{v:g}' for v in speeds)} cm/s" if speeds else ""
    return median_figure(cube, fit, curves, log, paper, [D], f"{c.LSTAR} at two launch speeds, {c.D_label(D)}", note)
