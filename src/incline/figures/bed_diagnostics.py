"""Bed diagnostics (not in the paper): is the bed a dense, disordered monolayer like glued sand?

(a) top view of a patch of grains, coloured by the local bond order |ψ6|; (b) the radial distribution
g(r); (c) the histogram of |ψ6| with the global order parameter; (d) the radii of the largest empty
circles, in grain radii, the holes a ball can fall into.

Paper layer: its surface fraction (≈ 0.8) on the top view's title line, and its grain radii (0.20–0.25 mm)
as a band on the radius axis of (d)'s scale, both in the paper's colour.
"""
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle, Rectangle

from incline.figures._common import MM, new_figure, no_data, paper_entry, paper_note, paper_number, styled, values


def _get(diagnostics, name):
    try:
        return np.asarray(diagnostics[name])
    except KeyError:
        return None


def _attr_or_var(diagnostics, name):
    value = _get(diagnostics, name)
    if value is None:
        value = getattr(diagnostics, "attrs", {}).get(name)
    return None if value is None else np.asarray(value)


@styled
def plot(bed, diagnostics, patch_mm=(8.0, 4.0), paper=None):
    """Four panels from the bed Dataset and its diagnostics (a Dataset or a dict from diagnose(bed));
    paper: the parsed paper_values.yaml."""
    fig, axes = new_figure(2, 2, figsize=(8.0, 6.4))
    (ax_top, ax_g), (ax_psi, ax_hole) = axes
    x, y, r = values(bed["x"]) * MM, values(bed["y"]) * MM, values(bed["r"]) * MM
    r_mean = float(np.mean(r)) if r.size else np.nan
    psi_local = _get(diagnostics, "psi6_local")
    psi_abs = np.abs(psi_local) if psi_local is not None and psi_local.shape == x.shape else None
    px, py = patch_mm
    inside = (x < px + r) & (y < py + r)
    circles = [Circle((xi, yi), ri) for xi, yi, ri in zip(x[inside], y[inside], r[inside], strict=True)]
    if circles:
        coll = PatchCollection(circles, cmap="viridis", edgecolor="k", linewidth=0.3)
        if psi_abs is not None:
            coll.set_array(psi_abs[inside])
            coll.set_clim(0.0, 1.0)
            fig.colorbar(coll, ax=ax_top, label=r"local $|\psi_6|$", shrink=0.8)
        else:
            coll.set_facecolor("0.75")
        ax_top.add_collection(coll)
    else:
        no_data(ax_top, "no grains")
    ax_top.add_patch(Rectangle((0, 0), px, py, fill=False, ls=":", lw=0.8, color="0.4"))
    ax_top.set_xlim(0.0, px)
    ax_top.set_ylim(0.0, py)
    ax_top.set_aspect("equal")
    ax_top.set_xlabel("x, downhill (mm)")
    ax_top.set_ylabel("y (mm)")
    fraction = _attr_or_var(diagnostics, "fraction")
    fraction = float(fraction) if fraction is not None else float(bed.attrs.get("fraction", np.nan))
    ax_top.set_title(f"(a) top view, area fraction {fraction:.3f}", loc="left")
    paper_fraction = paper_number(paper_entry(paper, "setup", "surface_fraction"))
    radii = paper_entry(paper, "setup", "grain_radius_mm", default={})
    if np.isfinite(paper_fraction) or radii:
        text = [f"surface fraction ≈ {paper_fraction:g}"] if np.isfinite(paper_fraction) else []
        text += [f"grain radii {radii['min']:g}–{radii['max']:g} mm"] if radii else []
        paper_note(ax_psi, ", ".join(text) + " (Sec. II)", x=0.02, y=0.9)

    g = _get(diagnostics, "g_r")
    r_bin = _get(diagnostics, "r_bin")
    if g is not None and r_bin is not None and np.isfinite(g).any():
        ax_g.plot(r_bin * MM / (2 * r_mean), g, color="C0")
        ax_g.axhline(1.0, color="0.5", lw=0.8, ls=":")
    else:
        no_data(ax_g)
    ax_g.set_xlabel("r / mean grain diameter")
    ax_g.set_ylabel("g(r)")
    ax_g.set_title("(b) radial distribution", loc="left")

    if psi_local is not None and np.isfinite(np.abs(psi_local)).any():
        magnitude = np.abs(psi_local)
        ax_psi.hist(magnitude[np.isfinite(magnitude)], bins=np.linspace(0, 1, 26), color="C2",
                    histtype="stepfilled", alpha=0.8)
    else:
        no_data(ax_psi)
    psi_global = _attr_or_var(diagnostics, "psi6_global")
    text = f"global $|\\psi_6|$ = {float(np.abs(psi_global)):.3f}" if psi_global is not None else ""
    ax_psi.set_xlabel(r"local $|\psi_6|$")
    ax_psi.set_ylabel("grains")
    ax_psi.set_title(f"(c) bond order  {text}", loc="left")

    holes = _get(diagnostics, "empty_circle_radius")
    if holes is not None and np.isfinite(holes).any():
        h = holes[np.isfinite(holes)] * MM / r_mean
        ax_hole.hist(h, bins=25, color="C3", histtype="stepfilled", alpha=0.8)
        ax_hole.axvline(float(np.max(h)), color="k", ls=":", lw=0.8,
                        label=f"largest: {np.max(h):.2f} mean radii")
        ax_hole.legend(loc="upper right")
    else:
        no_data(ax_hole)
    ax_hole.set_xlabel("empty-circle radius / mean grain radius")
    ax_hole.set_ylabel("circles")
    ax_hole.set_title("(d) largest empty circles", loc="left")
    fig.suptitle(f"Bed diagnostics: {len(x)} grains, r = {np.min(r):.3g}–{np.max(r):.3g} mm"
                 if r.size else "Bed diagnostics")
    return fig
