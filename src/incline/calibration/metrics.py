"""The calibration's three metrics, from per-condition statistics, and the loss over them.

Public: Metric, KINDS, UNITS, theta_T, theta_AB, K, V_l, travel, single, term, loss, rank.
- θ_T: the transition angle of the pipeline's own fit (fit.transition_angle on censored-MLE α(θ)),
  the zero of α = b − a′ sin θ, so the calibration and the scorecard measure it the same way.
- θ_AB: the angle where the median stopping distance L* = A/(θ_AB − θ) diverges (paper Sec. III, Fig. 4),
  fit.divergence_angle, so the calibration, the map and the scorecard measure it the same way.
- K: the paper's constant deceleration, 1/(2 × slope) of the mean stopping distance L̃ against V_i²;
  with two run-ups that is (V₂² − V₁²) / 2(L̃₂ − L̃₁), the paper's extraction from the linear part.
The sensitivity stage measures more of the scorecard's quantities the same way (KINDS): V_l (the
phenomenological fit of one D's L̃(V_i), free, per D), travel (the median L̃ over run-ups), and a
condition's α, peak position L_peak/D or trapped fraction as they are.
Units SI, angles in degrees. A metric that cannot be measured is NaN with a reason, never an exception.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from incline.fit import divergence_angle, phenomenological, transition_angle

ANGLES = ("theta_T", "theta_AB")   # metrics scored on a linear scale, σ in degrees
LOGARITHMIC = ("K",)               # metrics scored on ln, σ = ln(sigma_factor)
UNITS = {"theta_T": "degree", "theta_AB": "degree", "K": "m s-2", "V_l": "m s-1", "alpha": "m-1",
         "peak": "1", "travel": "m", "trapped_fraction": "1"}
KINDS = tuple(UNITS)


@dataclass(frozen=True)
class Metric:
    value: float
    ci: tuple = (math.nan, math.nan)   # 95% interval, NaN where there is none
    reason: str = ""                   # why the value is NaN ("" when it is not)


def theta_T(theta_deg, alpha, alpha_se, D, alpha_boot=None):
    """θ_T (degree) from α(θ) (m-1) at the protocol's angles, as fit.transition_angle fits it.

    alpha_boot: (n_theta, R) bootstrap replicates of α over balls, for the CI (none without it).
    """
    fit = transition_angle(theta_deg, alpha, alpha_se, D=D, alpha_boot=alpha_boot, n_boot=0)
    return Metric(fit.theta_T, fit.theta_T_ci, fit.reason if not np.isfinite(fit.theta_T) else "")


def theta_AB(theta_deg, L_star, L_star_ci_low, L_star_ci_high):
    """θ_AB (degree): where the median stopping distance diverges, L* = A/(θ_AB − θ), fitted on the angles
    with a finite L* (fit.divergence_angle: the scorecard's and Fig. 4's measure). No CI here: the
    sensitivity stage resamples balls."""
    ab = divergence_angle(theta_deg, L_star, L_star_ci_low, L_star_ci_high, ci=False)
    return Metric(ab.theta_AB, reason=ab.reason if not np.isfinite(ab.theta_AB) else "")


def K(V_i, L_mean, L_mean_se, trapped_fraction, min_trapped_fraction):
    """K (m s-2) from the weighted line L̃ = j + V_i²/2K through the protocol's run-ups.

    L̃ is the mean over trapped balls; a run-up with fewer than min_trapped_fraction of its balls
    trapped is left out, its mean being biased by the balls that escaped. Weights 1/SE² where every
    SE is usable, else uniform; the CI is the line's slope ± 1.96 SE carried through 1/(2 slope)
    (from the residuals with uniform weights, none with two points).
    """
    V2 = np.asarray(V_i, dtype=np.float64) ** 2
    L = np.asarray(L_mean, dtype=np.float64)
    se = np.asarray(L_mean_se, dtype=np.float64)
    use = np.isfinite(V2) & np.isfinite(L) & (np.asarray(trapped_fraction) >= min_trapped_fraction)
    if np.unique(V2[use]).size < 2:
        return Metric(math.nan, reason=f"fewer than two run-ups with ≥ {min_trapped_fraction} of the balls "
                                       f"trapped ({int(use.sum())} usable)")
    x, y, s = V2[use], L[use], se[use]
    weighted = bool(np.all(np.isfinite(s) & (s > 0)))
    w = 1.0 / s**2 if weighted else np.ones_like(x)
    X = np.column_stack([np.ones_like(x), x])
    try:
        cov = np.linalg.inv((X.T * w) @ X)
    except np.linalg.LinAlgError:   # SEs of ~1e-18 from identical distances (a resample of one ball)
        return Metric(math.nan, reason="the weighted line through the run-ups is singular")
    slope = float((cov @ ((X.T * w) @ y))[1])
    if slope <= 0:
        return Metric(math.nan, reason=f"L̃ does not grow with V_i² (slope {slope:.3g} s² m-1): no deceleration")
    if weighted:
        slope_se = math.sqrt(cov[1, 1])
    elif x.size > 2:
        resid = y - X @ (cov @ (X.T @ y))
        slope_se = math.sqrt(cov[1, 1] * (resid @ resid) / (x.size - 2))
    else:
        slope_se = math.nan
    z = stats.norm.ppf(0.975)
    hi = slope - z * slope_se
    ci = (1 / (2 * (slope + z * slope_se)), 1 / (2 * hi) if hi > 0 else math.inf)
    return Metric(1 / (2 * slope), ci if np.isfinite(slope_se) else (math.nan, math.nan))


def V_l(V_i, L_mean, L_mean_se):
    """V_l (m s-1): the smaller root of the phenomenological model fitted to one D's L̃(V_i) (free V_min).

    Unlike the default run's fit (which may lend a and V_min from the largest D), each D is fitted on
    its own run-ups; no CI (the sensitivity stage bootstraps over balls).
    """
    fit = phenomenological(V_i, L_mean, L_mean_se, n_boot=0)
    if fit.reason or not np.isfinite(fit.V_l):
        return Metric(math.nan, reason=fit.reason or "no V_l")
    return Metric(float(fit.V_l))


def travel(L_mean):
    """The median L̃ (m) over the run-ups: the travel before trapping of the 6 mm video claim."""
    L = np.asarray(L_mean, dtype=np.float64)
    if not np.any(np.isfinite(L)):
        return Metric(math.nan, reason="no run-up with a trapped ball")
    return Metric(float(np.nanmedian(L)))


def single(value, reason):
    """A quantity read off one condition as it is: NaN carries the given reason."""
    value = float(value)
    return Metric(value) if np.isfinite(value) else Metric(math.nan, reason=reason)


def term(name, value, target):
    """One metric's contribution ((ours − target)/σ)², NaN where the value is missing.

    target: the metric's config entry: target_deg and sigma_deg for an angle, target_m_s2 and
    sigma_factor for K (scored on ln K, so a factor sigma_factor either way is one σ).
    """
    if not np.isfinite(value):
        return math.nan
    if name in ANGLES:
        return ((value - target["target_deg"]) / target["sigma_deg"]) ** 2
    if name in LOGARITHMIC:
        if value <= 0:
            return math.nan
        return (math.log(value / target["target_m_s2"]) / math.log(target["sigma_factor"])) ** 2
    raise ValueError(f"unknown calibration metric {name!r}")


def loss(values, targets, missing_penalty):
    """(loss, terms, n_missing): loss = Σ terms, a missing metric counting missing_penalty.

    values: metric name → value; targets: metric name → its config entry (the metrics scored).
    """
    terms = {name: term(name, values[name], target) for name, target in targets.items()}
    n_missing = sum(not np.isfinite(t) for t in terms.values())
    total = sum(t for t in terms.values() if np.isfinite(t)) + n_missing * missing_penalty
    return float(total), terms, int(n_missing)


def rank(losses, n_missing):
    """Indices of points, best first: fewer missing metrics first, then lower loss, then grid order.

    So no point that fails a metric can beat one that measures them all, whatever the penalty.
    """
    return sorted(range(len(losses)), key=lambda i: (n_missing[i], losses[i], i))
