"""Energy ledger (not in the paper): the energy a ball loses per cm of path, by channel, against D.

One column per run-up X_i (default 0.5, 4.5, 16.5 cm) and one for the stretch between the two run-ups K
is read from (4.5 → 16.5 cm, the increments: the part a faster ball adds). Top row: J per cm of
stop_distance L, pooled over the trapped balls (incline.fit.ledger); middle row: the same per ball mass,
in m s-2 like K. Black: the paper's Table I K as the dissipation it implies for a rolling ball, m (7/5 K +
g sin θ) (dashed), and its F = mK (dotted); grey: the same of our K from the two run-ups. The residual
of the balance is drawn where it exceeds 1 % of the total. Bottom row: the flight statistics per D.
"""
import numpy as np
from matplotlib.ticker import FixedLocator, NullLocator

from incline.figures._common import (
    CM,
    MM,
    PAPER_GID,
    PAPER_ZORDER,
    VI,
    XI,
    engine_title,
    nearest_values,
    new_figure,
    no_data,
    paper_entry,
    paper_number,
    pick,
    styled,
    values,
)
from incline.fit import ledger

CHANNEL_STYLE = {   # cube variable -> (legend label, colour, marker)
    "loss_normal_dashpot": ("normal dashpot (impacts)", "C0", "o"),
    "loss_tangential_dashpot": ("tangential dashpot", "C2", "v"),
    "loss_sliding": ("Coulomb sliding", "C4", "^"),
    "loss_rolling_friction": ("rolling friction (at its cap)", "C1", "s"),
    "loss_rolling_dashpot": ("rolling dashpot", "C3", "D"),
}
RESIDUAL_SHOWN = 0.01   # share of the total above which the balance's residual is drawn
PER_CM = 1.0 / CM       # J m-1 -> J cm-1


def _ticks(ax, D_mm):
    """Log axes with a tick at every D, labelled where the label clears its left neighbour's."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(FixedLocator(D_mm))
    ax.xaxis.set_minor_locator(NullLocator())
    shown = np.concatenate([[True], D_mm[1:] / D_mm[:-1] > 1.15]) if len(D_mm) else []
    ax.set_xticklabels([f"{d:g}" if keep else "" for d, keep in zip(D_mm, shown, strict=True)])
    if len(D_mm):
        ax.set_xlim(D_mm[0] / 1.15, D_mm[-1] * 1.15)


def _positive(y):
    y = np.asarray(y, dtype=float)
    return np.where(np.isfinite(y) & (y > 0), y, np.nan)


def _draw_column(ax_J, ax_m, rates, D_mm, mass, comparators):
    """The channels, their total and the residual (where large) of one column, and the comparators."""
    drawn = False
    for name in ledger.CHANNELS:
        label, color, marker = CHANNEL_STYLE[name]
        y = _positive(values(rates[name]))
        drawn |= bool(np.isfinite(y).any())
        for ax, scale in ((ax_J, PER_CM), (ax_m, 1.0 / mass)):
            ax.plot(D_mm, y * scale, color=color, marker=marker, ms=4, lw=1.0, label=label)
    total = _positive(values(rates["total"]))
    residual = values(rates["energy_residual"])
    with np.errstate(invalid="ignore", divide="ignore"):
        share = np.abs(residual) / total
    large = np.isfinite(share) & (share > RESIDUAL_SHOWN)
    for ax, scale in ((ax_J, PER_CM), (ax_m, 1.0 / mass)):
        ax.plot(D_mm, total * scale, color="k", lw=2.0, label="total of the channels")
        ax.plot(D_mm[large], (np.abs(residual) * scale)[large], ls="none", marker="x", ms=6, color="0.4",
                label=f"|residual| (where > {RESIDUAL_SHOWN:.0%} of total)")
        for label, per_mass, style in comparators:
            ax.plot(D_mm, per_mass * (mass * PER_CM if ax is ax_J else 1.0), label=label, **style)
    return drawn, (float(np.nanmax(share)) if np.isfinite(share).any() else np.nan)


def _mark_gap(ax, D_mm, ours, paper):
    """Say at the smallest D with both how many times our dissipation the paper's K implies."""
    both = np.flatnonzero(np.isfinite(ours) & np.isfinite(paper) & (ours > 0))
    if both.size:
        k = both[0]
        ax.text(0.97, 0.97, f"D = {D_mm[k]:g} mm: the paper's\n{paper[k]:.2g} m/s² is {paper[k] / ours[k]:.1f} × ours"
                f" ({ours[k]:.2g})", transform=ax.transAxes, ha="right", va="top", fontsize=7.5)


def _flight_table(rates, D_mm, residual_share):
    """Monospace lines: per D, the long flights per cm, the share of path flown, grains touched per cm."""
    lines = ["  D    flights  flown  grains",
             " (mm)   /cm      %      /cm"]
    for k, d in enumerate(D_mm):
        flights = values(rates["flights_per_length"])[k] / CM
        share = values(rates["flight_share"])[k] * 100
        grains = values(rates["grains_touched_per_length"])[k] / CM
        lines.append(f"{d:5.3g} {flights:6.2f}  {share:5.1f}  {grains:6.1f}")
    if np.isfinite(residual_share):
        lines.append(f"residual ≤ {residual_share:.2%} of total")
    return "\n".join(lines)


@styled
def plot(cube, paper=None, theta=None, Xi_cm=(0.5, 4.5, 16.5), K_Xi_cm=(4.5, 16.5)):
    """Energy lost per cm by channel vs D (mm) at the run-ups Xi_cm and between the pair K_Xi_cm, at one θ.

    paper: the parsed paper_values.yaml; its Table I K (m s-2) by D (mm), at its θ, drawn where given.
    """
    paper_K = {float(row["D_mm"]): float(row["K_m_s2"]) for row in paper_entry(paper, "table1", "rows", default=[])}
    paper_theta = paper_number(paper_entry(paper, "table1", "theta_deg"), 2.0)
    theta = pick(cube, "theta", theta)
    point = cube.sel(theta=[theta])
    D = values(cube["D"])
    D_mm, mass = D * MM, ledger.ball_mass(D)
    columns = nearest_values(cube, "Xi", [x / CM for x in Xi_cm])
    pair = nearest_values(cube, "Xi", [x / CM for x in K_Xi_cm])
    has_stretch = len(pair) == 2 and pair[1] > pair[0]
    ncols = len(columns) + has_stretch
    fig, axes = new_figure(3, ncols + 1, figsize=(2.9 * ncols + 2.6, 8.6),
                           gridspec_kw={"height_ratios": [1.0, 1.0, 0.5], "width_ratios": [1.0] * ncols + [0.8]})
    # the last column holds the legends; the figure's first axes stays the top-left panel
    grid = axes[0, 0].get_gridspec()
    for ax in axes[:, -1]:
        ax.remove()
    axes = axes[:, :-1]
    keys = fig.add_subplot(grid[:, -1])
    keys.axis("off")
    fig.suptitle(engine_title(cube, f"Energy lost per cm of path, by channel, vs D, θ = {theta:g}°"),
                 fontsize=10)
    has_ledger = all(name in cube for name in ledger.CHANNELS + ("energy_residual",))

    comparators = []
    if paper_K:
        K_paper = np.array([paper_K.get(min(paper_K, key=lambda p, d=d: abs(p - d)), np.nan)
                            if min(abs(p - d) for p in paper_K) < 0.15 else np.nan for d in D_mm])
        comparators += [
            (f"paper, Table I (θ = {paper_theta:g}°):\n7/5 K + g sin θ, what a rolling\nball dissipates",
             ledger.dissipation_of_K(K_paper, paper_theta),
             dict(color="k", ls="--", lw=1.2, gid=PAPER_GID, zorder=PAPER_ZORDER)),
            ("paper: K (its friction F = mK)", K_paper, dict(color="k", ls=":", lw=1.2, marker="*", ms=7,
                                                    markerfacecolor="white", gid=PAPER_GID,
                                                    zorder=PAPER_ZORDER)),
        ]
    if has_ledger and has_stretch:
        K_ours = values(ledger.K_between(point, pair[0], pair[1]).isel(theta=0))
        comparators.append((f"ours: 7/5 K + g sin θ, K from\n{XI} = {pair[0] * CM:g} and {pair[1] * CM:g} cm",
                            ledger.dissipation_of_K(K_ours, theta),
                            dict(color="0.55", ls="none", marker="s", ms=6, markerfacecolor="none")))

    panels = [(f"{XI} = {x * CM:g} cm", x) for x in columns]
    if panels and len(columns) > 1:
        panels[0] = (panels[0][0] + ", slowest", panels[0][1])
    if has_stretch:
        panels.append((f"between {XI} = {pair[0] * CM:g} and {pair[1] * CM:g} cm\n(the stretch K measures)", None))
    for j, (title, Xi) in enumerate(panels):
        ax_J, ax_m, ax_t = axes[0, j], axes[1, j], axes[2, j]
        for ax in (ax_J, ax_m):
            _ticks(ax, D_mm)
        ax_t.axis("off")
        if Xi is not None and "V_i" in cube:
            V = values(cube["V_i"].sel(theta=theta, Xi=Xi))
            if np.isfinite(V).any():
                title += f" ({VI} = {np.nanmean(V) * CM:.0f} cm/s)"
        ax_J.set_title(title)
        ax_J.set_xlabel("D (mm)", labelpad=1)
        if not has_ledger:
            for ax in (ax_J, ax_m):
                no_data(ax, "no energy ledger in this cube\n(engines.dem3d.ledger_every, or a campaign's ledger: true)")
            continue
        if Xi is None:
            rates = ledger.ledger_rates_between(point, pair[0], pair[1]).isel(theta=0)
        else:
            rates = ledger.ledger_rates(point.sel(Xi=[Xi])).isel(theta=0, Xi=0)
        drawn, residual_share = _draw_column(ax_J, ax_m, rates, D_mm, mass, comparators)
        if Xi is None and paper_K:
            _mark_gap(ax_m, D_mm, values(rates["total"]) / mass, comparators[0][1])
        if not drawn:
            for ax in (ax_J, ax_m):
                no_data(ax, "no trapped ball with a ledger")
        ax_t.text(0.02, 0.98, _flight_table(rates, D_mm, residual_share), transform=ax_t.transAxes,
                  ha="left", va="top", family="DejaVu Sans Mono", fontsize=7.5)
        ax_m.set_xlabel("ball diameter D (mm)")
    axes[0, 0].set_ylabel("energy lost per cm (J/cm)")
    axes[1, 0].set_ylabel("per ball mass (J/kg/m = m/s²)")
    # The legends belong to the first panels (one for the channels, one for the comparators) but sit in
    # the legend column, left out of the layout so that they do not squeeze their panels.
    named = {label for label, _, _ in comparators}
    handles, labels = axes[0, 0].get_legend_handles_labels()
    split = [[(h, lab) for h, lab in zip(handles, labels, strict=True) if (lab in named) == second]
             for second in (False, True)]
    titles = (("channels (dem3d)", 1.0), ("K, as energy lost per length", 0.42))
    for ax, pairs, (title, top) in zip(axes[:2, 0], split, titles, strict=True):
        if ax is axes[0, 0] or pairs:
            legend = ax.legend(*(zip(*pairs, strict=True) if pairs else ([], [])), title=title, fontsize=7,
                               title_fontsize=8, loc="upper left", bbox_to_anchor=(0.0, top),
                               bbox_transform=keys.transAxes, alignment="left")
            legend.set_in_layout(False)
    keys.text(0.0, 0.0, "below each column, per D:\nflights: long flights per cm\nflown: share of the path\n"
              "  they cover\ngrains: distinct grains\n  touched per cm\n(pooled over trapped balls)",
              transform=keys.transAxes, ha="left", va="bottom", fontsize=7)
    return fig
