"""Shared pieces of the figure modules: the styled Figure factory, units, selections, markers.

The model curves come from incline.fit and the launch from incline.launch, never from here.

Data are SI (angles in degrees); these helpers turn them into the paper's units for the axes.
"""
import functools

import numpy as np
from matplotlib.figure import Figure

from incline.figures import style
from incline.records import TRAPPED

MM = 1e3          # m -> mm
CM = 1e2          # m -> cm, m/s -> cm/s, m-1 -> cm-1 (divide)

# The paper's symbols per ball diameter (Figs. 7, 8; Fig. 4 has its own): D (mm) -> (marker, filled).
FIG4_MARKERS = {10.3: ("D", False), 3.0: ("o", False), 1.6: (">", False)}
PAPER_MARKERS = {10.3: ("^", False), 7.1: ("o", False), 6.3: (">", False), 4.7: ("o", True),
                 3.0: ("<", False), 2.0: ("D", False), 1.6: (">", False)}
LINESTYLES = ["-", "--", "-.", ":"]
PANEL_LETTERS = "abcdefghijklmnopqrstuvwxyz"

# Paper symbols in axis labels and legends (mathtext, drawn with the style's DejaVu fonts)
XI, VI, LSTAR, LMEAN = "$X_i$", "$V_i$", "$L^*$", r"$\tilde{L}$"
THETA_T, V_L, V_MIN, L_0 = r"$\theta_T$", "$V_l$", r"$V_{\min}$", "$L_0$"


def styled(plot):
    """Run a plot function inside the repository's style, so its Figure is built in that style."""
    @functools.wraps(plot)
    def wrapper(*args, **kwargs):
        with style():
            return plot(*args, **kwargs)
    return wrapper


def new_figure(nrows=1, ncols=1, figsize=None, **subplot_kw):
    """A Figure outside pyplot's registry (nothing global is kept) and its axes array."""
    fig = Figure(figsize=figsize)
    axes = fig.subplots(nrows, ncols, squeeze=False, **subplot_kw)
    return fig, axes


def values(da):
    return np.asarray(da, dtype=np.float64)


def scalar(ds, name, default=np.nan, **sel):
    """A float from ds[name] at sel (nearest coordinates), NaN when the variable is absent."""
    if name not in ds:
        return float(default)
    da = ds[name]
    sel = {k: v for k, v in sel.items() if k in da.dims}
    if sel:
        da = da.sel(sel, method="nearest")
    return float(np.asarray(da).reshape(-1)[0]) if da.size else float(default)


def pick(ds, dim, value=None, index=0):
    """The coordinate of ds along dim nearest to value (SI), or the index-th one."""
    coord = values(ds[dim])
    if value is None:
        return float(coord[index])
    return float(coord[np.argmin(np.abs(coord - value))])


def nearest_values(ds, dim, wanted):
    """Coordinates of ds along dim nearest to each wanted value (SI), without repeats, in order."""
    coord = values(ds[dim])
    chosen = []
    for w in wanted:
        c = float(coord[np.argmin(np.abs(coord - w))])
        if c not in chosen:
            chosen.append(c)
    return chosen


def yerr_from_ci(value, low, high, se=None):
    """Asymmetric error bars from a CI; the SE where the CI is missing; 0 where both are."""
    value, low, high = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (value, low, high))
    lower, upper = value - low, high - value
    if se is not None:
        se = np.atleast_1d(np.asarray(se, dtype=float))
        lower = np.where(np.isfinite(lower), lower, se)
        upper = np.where(np.isfinite(upper), upper, se)
    err = np.vstack([lower, upper])
    return np.where(np.isfinite(err) & (err > 0), err, 0.0)


def fit_var(fit, name, like):
    """fit[name] as an array shaped like the variable `like`, NaN where the fit lacks it."""
    if name in fit:
        return values(fit[name])
    return np.full(np.shape(like), np.nan)


def point_errorbars(fit, prefix, scale, **sel):
    """(value, yerr) of fit[prefix] with its CI (or SE) at the selection, scaled to paper units."""
    sub = fit.sel(sel) if sel else fit
    value = values(sub[prefix])
    low = fit_var(sub, f"{prefix}_ci_low", value)
    high = fit_var(sub, f"{prefix}_ci_high", value)
    se = fit_var(sub, f"{prefix}_se", value)
    return value * scale, yerr_from_ci(value, low, high, se) * scale


def marker_for_D(D, index, table=PAPER_MARKERS):
    """The paper's marker for the nearest paper diameter, else one from a cycle."""
    D_mm = D * MM
    nearest = min(table, key=lambda d: abs(d - D_mm))
    if abs(nearest - D_mm) < 0.15:
        return table[nearest]
    return ("osD^v<>"[index % 7], False)


def marker_kw(marker, filled, color):
    return dict(marker=marker, color=color, markeredgecolor=color,
                markerfacecolor=color if filled else "white")


def D_label(D):
    return f"D = {D * MM:.3g} mm"


def engine_title(cube, what):
    """Two lines: what the figure shows, then where the data come from (engine, bed, campaign)."""
    engine = cube.attrs.get("engine", "")
    bed = cube.attrs.get("bed", "")
    campaign = cube.attrs.get("campaign", "")
    if engine == "bds2d":
        source = "2D stochastic model (bds2d)"
    elif engine == "dem3d":
        source = "3D soft-sphere DEM (dem3d)"
    else:
        source = engine or "simulation"
    return (f"{what}\n{source}" + (f", bed {bed}" if bed else "")
            + (f", campaign {campaign}" if campaign else ""))


def mark_theta_T(ax, fit, color, row=0, **sel):
    """θ_T as a triangle on the θ axis with its CI as a horizontal bar; a dotted line across."""
    theta_T = scalar(fit, "theta_T", **sel)
    if not np.isfinite(theta_T):
        return None, theta_T
    low = scalar(fit, "theta_T_ci_low", **sel)
    high = scalar(fit, "theta_T_ci_high", **sel)
    ax.axvline(theta_T, color=color, ls=":", lw=0.9)
    has_ci = np.isfinite(low) and np.isfinite(high)
    xerr = [[max(theta_T - low, 0.0)], [max(high - theta_T, 0.0)]] if has_ci else None
    text = f"{THETA_T} = {theta_T:.2f}°" + (f" [{low:.2f}, {high:.2f}]" if has_ci else "")
    handle = ax.errorbar([theta_T], [0.03 + 0.035 * row], xerr=xerr, marker="v", color=color, ls="none", capsize=3,
                         transform=ax.get_xaxis_transform(), clip_on=False, label=text)
    return handle, theta_T


def finite(*arrays):
    mask = np.ones(np.shape(arrays[0]), dtype=bool)
    for a in arrays:
        mask &= np.isfinite(np.asarray(a, dtype=float))
    return mask


def no_data(ax, text="no finite data"):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.4")


def labelled(handles):
    """The handles that carry a label (for an explicitly ordered legend)."""
    return [h for h in handles if h is not None and not str(h.get_label()).startswith("_")]


def trapped_distances(cube, **sel):
    """stop_distance (m) of the trapped balls at one point, and the count of the others."""
    point = cube.sel(sel)
    L = values(point["stop_distance"])
    status = values(point["status"])
    trapped = L[(status == TRAPPED) & np.isfinite(L)]
    real = np.isfinite(status)
    return trapped, int(np.sum(real & (status != TRAPPED)))
