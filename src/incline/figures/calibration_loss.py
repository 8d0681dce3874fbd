"""The calibration's loss and each metric over the searched parameters (results/calibration/loss.png).

One row per quantity (the loss, then θ_T, θ_AB, K) and one column per search; in a column, the x axis is
the search's numeric parameter with the most values, and each line one combination of the others
(roughness, the rest). The target ± σ is shaded, the best point starred; a point missing a metric is
drawn open in the loss row.
"""
import numpy as np

from ._common import new_figure, styled

LABELS = {"loss": "loss", "theta_T": r"$\theta_T$ (°)", "theta_AB": r"$\theta_{AB}$ (°)",
          "K": r"$K$ (m s$^{-2}$)"}


def _parameters(points):
    return [name for name in points.data_vars if "." in name]


def _x_axis(points, idx):
    """The numeric parameter with the most distinct values among points idx, or None (the point index)."""
    best, count = None, 1
    for name in _parameters(points):
        values = points[name].values[idx]
        if values.dtype.kind == "f":
            n = np.unique(values[np.isfinite(values)]).size
            if n > count:
                best, count = name, n
    return best


def _series(points, idx, x_name):
    """{label: point indices} grouping the points idx that differ only along x."""
    keys = ["roughness"] + [p for p in _parameters(points) if p != x_name]
    varying = [k for k in keys if np.unique(points[k].values[idx].astype(str)).size > 1]
    groups = {}
    for i in idx:
        label = ", ".join(f"{k.rsplit('.', 1)[-1]} {points[k].values[i]}" for k in varying) or "all points"
        groups.setdefault(label, []).append(i)
    return groups


def _target_band(ax, name, target):
    if name == "K":
        centre, f = target["target_m_s2"], target["sigma_factor"]
        lo, hi = centre / f, centre * f
        ax.set_yscale("log")
    else:
        centre, s = target["target_deg"], target["sigma_deg"]
        lo, hi = centre - s, centre + s
    ax.axhspan(lo, hi, color="0.85", zorder=0)
    ax.axhline(centre, color="0.5", lw=0.8, zorder=0)


@styled
def plot(points, targets):
    """Figure of the points Dataset (calibration.stage.gather) against the metrics' targets."""
    rows = ["loss"] + [name for name in ("theta_T", "theta_AB", "K") if name in targets and name in points]
    searches = list(dict.fromkeys(points["search"].values.tolist()))
    fig, axes = new_figure(len(rows), len(searches), figsize=(3.4 * len(searches) + 1.2, 1.9 * len(rows) + 0.8),
                           sharex="col", sharey="row")
    best = int(np.flatnonzero(points["rank"].values == 1)[0])
    missing = points["n_missing"].values > 0
    for col, search in enumerate(searches):
        idx = np.flatnonzero(points["search"].values == search)
        x_name = _x_axis(points, idx)
        x = points[x_name].values if x_name else np.arange(points.sizes["point"], dtype=float)
        for k, (label, group) in enumerate(_series(points, idx, x_name).items()):
            group = np.asarray(group)[np.argsort(x[group], kind="stable")]
            colour = f"C{k % 7}"
            for row, name in enumerate(rows):
                ax = axes[row, col]
                y = points[name].values[group]
                ax.plot(x[group], y, marker="o", ms=4, color=colour, label=label if row == 0 else None)
                if name == "loss":
                    ax.plot(x[group][missing[group]], y[missing[group]], ls="none", marker="o", ms=6,
                            mfc="white", mec=colour)
        for row, name in enumerate(rows):
            ax = axes[row, col]
            if name == "loss":
                ax.set_yscale("log")
            else:
                _target_band(ax, name, targets[name])
            if best in idx:
                ax.plot([x[best]], [points[name].values[best]], ls="none", marker="*", ms=12, color="k", zorder=5)
        axes[0, col].set_title(search)
        axes[0, col].legend(fontsize="x-small", loc="best")
        bottom = axes[-1, col]
        if x_name:
            bottom.set_xlabel(x_name.rsplit(".", 1)[-1])
        else:
            bottom.set_xticks(x[idx])
            bottom.set_xticklabels(points["point"].values[idx], rotation=60, ha="right", fontsize="xx-small")
    for row, name in enumerate(rows):
        axes[row, 0].set_ylabel(LABELS[name])
    fig.suptitle(f"calibration: {points.sizes['point']} points, best ★ {points['point'].values[best]}",
                 fontsize="small")
    return fig
