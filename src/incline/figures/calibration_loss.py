"""The calibration's loss and each metric over the searched parameters (results/calibration/loss.png).

One panel per quantity (the loss, then θ_T, θ_AB, K), against the numeric parameter with the most
values; one line per combination of the other parameters (search, roughness, the rest), the target
± σ shaded, the best point starred. A point missing a metric is drawn open in the loss panel.
"""
import numpy as np

from ._common import new_figure, styled

LABELS = {"loss": "loss", "theta_T": r"$\theta_T$ (°)", "theta_AB": r"$\theta_{AB}$ (°)",
          "K": r"$K$ (m s$^{-2}$)"}


def _parameters(points):
    return [name for name in points.data_vars if "." in name]


def _x_axis(points):
    """The numeric parameter with the most distinct values, or None (then the point index)."""
    best, count = None, 1
    for name in _parameters(points):
        values = points[name].values
        if values.dtype.kind == "f":
            n = np.unique(values[np.isfinite(values)]).size
            if n > count:
                best, count = name, n
    return best


def _series(points, x_name):
    """{label: point indices} grouping the points that differ only along x."""
    keys = ["search", "roughness"] + [p for p in _parameters(points) if p != x_name]
    varying = [k for k in keys if np.unique(points[k].values.astype(str)).size > 1]
    groups = {}
    for i in range(points.sizes["point"]):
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
    fig, axes = new_figure(len(rows), 1, figsize=(6.0, 1.9 * len(rows) + 0.6), sharex=True)
    x_name = _x_axis(points)
    x = points[x_name].values if x_name else np.arange(points.sizes["point"], dtype=float)
    best = int(np.flatnonzero(points["rank"].values == 1)[0])
    missing = points["n_missing"].values > 0
    for label, idx in _series(points, x_name).items():
        idx = np.asarray(idx)[np.argsort(x[idx], kind="stable")]
        for row, name in enumerate(rows):
            ax = axes[row, 0]
            y = points[name].values[idx]
            line, = ax.plot(x[idx], y, marker="o", ms=4, label=label if row == 0 else None)
            if name == "loss":
                open_ = missing[idx]
                ax.plot(x[idx][open_], y[open_], ls="none", marker="o", ms=6, mfc="white",
                        mec=line.get_color())
    for row, name in enumerate(rows):
        ax = axes[row, 0]
        ax.set_ylabel(LABELS[name])
        if name == "loss":
            ax.set_yscale("log")
        else:
            _target_band(ax, name, targets[name])
        ax.plot([x[best]], [points[name].values[best]], ls="none", marker="*", ms=12, color="k", zorder=5)
    axes[0, 0].legend(fontsize="x-small", loc="best")
    bottom = axes[-1, 0]
    if x_name:
        bottom.set_xlabel(x_name)
    else:
        bottom.set_xticks(x)
        bottom.set_xticklabels(points["point"].values, rotation=60, ha="right", fontsize="xx-small")
    fig.suptitle(f"calibration: {points.sizes['point']} points, best ★ {points['point'].values[best]}",
                 fontsize="small")
    return fig
