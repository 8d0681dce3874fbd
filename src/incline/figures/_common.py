"""Shared pieces of the figure modules: the styled Figure factory, units, selections, markers, the
one-panel preamble and finish, and the paper layer.

The model curves come from incline.fit and the launch from incline.launch, never from here.

Data are SI (angles in degrees); these helpers turn them into the paper's units for the axes.

The paper layer: every figure draws the paper's published numbers (config/paper_values.yaml, handed to
plot() as `paper`, the parsed file) in one language: black, dashed or dotted lines and star markers,
labelled "paper: ...", under our data (PAPER_ZORDER), each artist with gid "paper" (paper_artists()).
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
THETA_AB = r"$\theta_{AB}$"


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


PAPER_COLOR = "k"
PAPER_ZORDER = 1.5     # above filled histograms (1), below our points and curves (2)
PAPER_GID = "paper"
PAPER_LINESTYLES = ["--", ":", "-.", (0, (6, 2, 1, 2))]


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
    return [h for h in handles if h is not None and str(h.get_label() or "_").lstrip()[:1] not in ("_", "")]


def trapped_distances(cube, **sel):
    """stop_distance (m) of the trapped balls at one point, and the count of the others."""
    point = cube.sel(sel)
    L = values(point["stop_distance"])
    status = values(point["status"])
    trapped = L[(status == TRAPPED) & np.isfinite(L)]
    real = np.isfinite(status)
    return trapped, int(np.sum(real & (status != TRAPPED)))


def single_panel(figsize=None):
    """A one-panel Figure and its axes."""
    fig, axes = new_figure(figsize=figsize)
    return fig, axes[0, 0]


def per_D(fit, markers=PAPER_MARKERS, reverse=False):
    """(k, D, colour, marker keywords) for each D of the fit, in the paper's symbols (largest first
    when reverse)."""
    diameters = values(fit["D"])
    for k, D in enumerate(diameters[::-1] if reverse else diameters):
        color = f"C{k}"
        marker, filled = marker_for_D(D, k, markers)
        yield k, D, color, marker_kw(marker, filled, color)


def finish(ax, xlabel, ylabel, axes_title, handles=None, **legend):
    """Axis labels, the legend (of handles, in order, where given; legend keywords) and the axes' title."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(**({"handles": labelled(handles)} if handles is not None else {}), **legend)
    ax.set_title(axes_title)


def paper_entry(paper, *keys, default=None):
    """paper[key0][key1]... (the parsed paper_values.yaml), default where any level is missing."""
    node = paper
    for key in keys:
        if not isinstance(node, dict) or key not in node:
            return default
        node = node[key]
    return node


def paper_number(entry, default=np.nan):
    """The float of a paper entry ({value: ...} or a number); default where it is not a number."""
    value = entry.get("value") if isinstance(entry, dict) else entry
    try:
        return float(value)
    except (TypeError, ValueError):
        return float(default)


def paper_row(rows, tol=None, **match):
    """The entry of a list of paper rows nearest in each matched key (e.g. D_mm=10.3), or None when
    none lies within tol of each (tol: key -> largest difference, default 0.15)."""
    tol = tol or {}
    best, best_distance = None, np.inf
    for row in rows or []:
        distance = 0.0
        for key, want in match.items():
            if key not in row:
                distance = np.inf
                break
            gap = abs(float(row[key]) - float(want))
            distance = distance + gap if gap <= tol.get(key, 0.15) else np.inf
        if distance < best_distance:
            best, best_distance = row, distance
    return best


def _paper_style(style, line=True):
    base = dict(color=PAPER_COLOR, zorder=PAPER_ZORDER, gid=PAPER_GID)
    base.update(dict(ls="--", lw=1.1) if line else dict(marker="*", ms=10, ls="none", markerfacecolor="white",
                                                        markeredgewidth=1.0))
    base.update(style)
    return base


def paper_line(ax, x, y, label, **style):
    """The paper's curve or line (dashed black unless style says otherwise), under our data."""
    return ax.plot(x, y, label=f"paper: {label}" if label else "_paper", **_paper_style(style))[0]


def paper_points(ax, x, y, label, **style):
    """The paper's numbers as black open stars, under our data."""
    return ax.plot(np.atleast_1d(x), np.atleast_1d(y), label=f"paper: {label}" if label else "_paper",
                   **_paper_style(style, line=False))[0]


def paper_vline(ax, x, label, **style):
    """A paper value on the x axis, as a vertical dashed black line."""
    return ax.axvline(x, label=f"paper: {label}" if label else "_paper", **_paper_style(style))


def paper_hline(ax, y, label, **style):
    """A paper value on the y axis, as a horizontal dashed black line."""
    return ax.axhline(y, label=f"paper: {label}" if label else "_paper", **_paper_style(style))


def paper_note(ax, text, x=0.02, y=0.02, **kw):
    """What the paper says where it gives no number to draw, in the paper's colour (axes coordinates unless
    transform says otherwise)."""
    kw = dict(dict(transform=ax.transAxes, fontsize=7, ha="left", va="bottom"), **kw)
    return ax.text(x, y, f"paper: {text}", color=PAPER_COLOR, gid=PAPER_GID, zorder=PAPER_ZORDER, **kw)


def paper_artists(fig):
    """Every artist of the figure's paper layer (gid "paper")."""
    return [a for ax in fig.axes for a in ax.get_children() if a.get_gid() == PAPER_GID]
