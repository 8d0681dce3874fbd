"""The median stopping distance L* (paper eq. 3) from the Kaplan–Meier survival curve.

Public: MedianFit, kaplan_meier, kaplan_meier_median, mean_trapped.
Escaped and timed-out balls are right-censored. The CI is where the Greenwood 95% pointwise band
of S(L) crosses 1/2 (the band-inversion form of Brookmeyer & Crowley).
"""
from dataclasses import dataclass

import numpy as np

from .tails import clean_sample

LN2 = float(np.log(2.0))
Z95 = 1.959963984540054


@dataclass(frozen=True)
class MedianFit:
    L_star: float          # m, Kaplan–Meier median
    L_star_ci: tuple       # (low, high) m
    L_star_alpha: float    # m, ln 2 / α (paper eq. 3), NaN when no α is given
    n: int
    n_events: int
    reason: str = ""


def kaplan_meier(distances, censored):
    """Event distances t_j, survival S(t_j) just after t_j, and its Greenwood standard error."""
    L, c = clean_sample(distances, censored)
    order = np.argsort(L, kind="stable")
    L, c = L[order], c[order]
    t, d = np.unique(L[~c], return_counts=True)
    at_risk = L.size - np.searchsorted(L, t, side="left")
    frac = 1.0 - d / at_risk
    S = np.cumprod(frac)
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = np.where(at_risk > d, d / (at_risk * (at_risk - d)), 0.0)
    se = S * np.sqrt(np.cumsum(terms))
    return t, S, se


def _first_below_half(t, curve):
    hit = np.nonzero(curve <= 0.5)[0]
    return float(t[hit[0]]) if hit.size else np.nan


def kaplan_meier_median(distances, censored, alpha=None):
    """L* = the smallest L where the Kaplan–Meier S(L) reaches 1/2, with a 95% CI.

    alpha: optional tail α (m-1); L_star_alpha = ln 2 / α is returned alongside, as the paper uses.
    NaN with a reason when there are no balls, none trapped, or S never falls to 1/2 (too many
    censored). An upper CI limit that the data cannot reach is NaN (noted in the reason).
    """
    L_alpha = LN2 / alpha if alpha is not None and np.isfinite(alpha) and alpha > 0 else np.nan
    L, c = clean_sample(distances, censored)
    n, n_events = int(L.size), int((~c).sum())
    if n == 0:
        return MedianFit(np.nan, (np.nan, np.nan), L_alpha, 0, 0, "no balls")
    if n_events == 0:
        return MedianFit(np.nan, (np.nan, np.nan), L_alpha, n, 0, "all balls censored (no trapped ball)")
    t, S, se = kaplan_meier(L, c)
    median = _first_below_half(t, S)
    low = _first_below_half(t, S - Z95 * se)   # the lower band reaches 1/2 first
    high = _first_below_half(t, S + Z95 * se)
    reason = ""
    if not np.isfinite(median):
        reason = "survival never falls to 1/2: more than half of the balls censored before trapping"
    elif not np.isfinite(high):
        reason = "upper CI limit beyond the last trapped ball (censoring)"
    return MedianFit(median, (low, high), L_alpha, n, n_events, reason)


def mean_trapped(distances, censored):
    """Mean L̃ of the trapped balls, its standard error and the sample standard deviation (m)."""
    L, c = clean_sample(distances, censored)
    ev = L[~c]
    if ev.size == 0:
        return np.nan, np.nan, np.nan
    if ev.size == 1:
        return float(ev[0]), np.nan, np.nan
    sd = float(ev.std(ddof=1))
    return float(ev.mean()), sd / np.sqrt(ev.size), sd
