"""Regime map (not in the paper): the regime A/B/C of every (D, θ) point of every campaign.

Colour is the fit file's regime flag (A trapped, B steady motion, C bouncing), marker shape the
campaign; the fitted θ_T(D) with its CI is drawn over them. Points of several run-ups overlap.

Paper layer: its θ_T (2 mm, a filled star) and θ_AB (3 and 10.3 mm, open stars) at their D.
"""
import numpy as np

from incline.figures._common import MM, new_figure, no_data, paper_entry, paper_number, paper_points, styled, values


def draw_paper(ax, paper):
    """The paper's θ_T(D) and θ_AB(D) as stars (θ_T filled)."""
    for key, name, face in (("theta_T_deg", r"$\theta_T$", "k"), ("theta_AB_deg", r"$\theta_{AB}$", "white")):
        rows = paper_entry(paper, "transition", key, default=[])
        if rows:
            D_mm = [float(r["D_mm"]) for r in rows]
            paper_points(ax, D_mm, [paper_number(r) for r in rows],
                         f"{name} ({', '.join(f'{d:g}' for d in D_mm)} mm)", markerfacecolor=face)

REGIME_COLORS = {"A": "#0072B2", "B": "#E69F00", "C": "#D55E00"}
CAMPAIGN_MARKERS = "osD^v<>ph*"


def regime_names(fit):
    """flag value -> (letter, meaning) from the regime flag attrs, e.g. 0 -> ('A', 'trapped')."""
    attrs = fit["regime"].attrs
    flags = attrs.get("flag_values", [0, 1, 2])
    meanings = str(attrs.get("flag_meanings", "A B C")).split()
    names = {}
    for value, meaning in zip(np.atleast_1d(flags), meanings, strict=False):
        letter, _, words = meaning.partition("_")
        names[int(value)] = (letter, words.replace("_", " "))
    return names


@styled
def plot(fits, paper=None):
    """θ (degree) vs D (mm) for each campaign of fits (name -> fit Dataset), coloured by regime;
    paper: the parsed paper_values.yaml."""
    fig, axes = new_figure(figsize=(6.4, 4.8))
    ax = axes[0, 0]
    seen = set()
    meanings = {}
    for k, (name, fit) in enumerate(sorted(fits.items())):
        marker = CAMPAIGN_MARKERS[k % len(CAMPAIGN_MARKERS)]
        if "regime" not in fit:
            continue
        names = regime_names(fit)
        regime = fit["regime"].transpose("D", "theta", ...)
        D, theta = np.meshgrid(values(fit["D"]), values(fit["theta"]), indexing="ij")
        flags = values(regime).reshape(D.shape + (-1,))
        ax.plot([], [], marker=marker, color="0.3", markerfacecolor="none", ls="none", label=name)
        for j in range(flags.shape[-1]):
            for value in np.unique(flags[..., j][np.isfinite(flags[..., j])]):
                letter, meaning = names.get(int(value), ("?", "no regime"))
                where = flags[..., j] == value
                color = REGIME_COLORS.get(letter, "0.6")
                ax.scatter(D[where] * MM, theta[where], marker=marker, s=36, facecolors="none",
                           edgecolors=color, linewidths=1.2)
                seen.add(letter)
                meanings[letter] = meaning
            unknown = ~np.isfinite(flags[..., j])
            if unknown.any():
                ax.scatter(D[unknown] * MM, theta[unknown], marker="x", s=20, color="0.6", linewidths=0.8)
                seen.add("?")
        if "theta_T" in fit:
            theta_T = fit["theta_T"]
            for Xi in (values(fit["Xi"]) if "Xi" in theta_T.dims else [None]):
                t = theta_T.sel(Xi=Xi) if Xi is not None else theta_T
                low = fit["theta_T_ci_low"].sel(Xi=Xi) if "theta_T_ci_low" in fit and Xi is not None else t
                high = fit["theta_T_ci_high"].sel(Xi=Xi) if "theta_T_ci_high" in fit and Xi is not None else t
                t, low, high = values(t), values(low), values(high)
                err = np.vstack([t - low, high - t])
                err = np.where(np.isfinite(err) & (err > 0), err, 0.0)
                ax.errorbar(values(fit["D"]) * MM, t, yerr=err, marker=marker, color="k", ms=4, ls="-",
                            lw=0.8)
                seen.add("theta_T")
    if not seen:
        no_data(ax, "no regime flags")
    draw_paper(ax, paper)
    for label, color in REGIME_COLORS.items():
        if label in seen:
            words = meanings.get(label, "")
            ax.scatter([], [], marker="s", color=color, label=f"regime {label}" + (f" ({words})" if words else ""))
    if "?" in seen:
        ax.scatter([], [], marker="x", color="0.6", label="no regime (fit failed)")
    if "theta_T" in seen:
        ax.errorbar([], [], yerr=[], color="k", marker=".", label=r"$\theta_T$ (α = 0), 95% CI")
    ax.set_xlabel("ball diameter D (mm)")
    ax.set_ylabel("θ (degree)")
    ax.legend(loc="upper right", ncols=2, fontsize=7)
    ax.set_title("Regimes over (D, θ), every campaign")
    return fig
