"""α(θ) across angles: the transition angle θ_T and the divergence of L* (paper Sec. III).

Public: TransitionFit, transition_angle, DivergenceFit, L_star_divergence, DivergenceAngleFit,
divergence_angle, ALPHA_EXP_PREFACTOR, alpha_linear, alpha_exponential (the two branches, for the figures).
θ_AB is where L* = A/(θ_AB − θ) diverges (divergence_angle), measured on L* alone.
Low branch: α = b − a′ sin θ, so θ_T = arcsin(b/a′) where it crosses zero. High branch:
α = exp(−a D³ sin²θ) (paper eq. 2). The split is the one with the least total weighted SSE.
"""
from dataclasses import dataclass, replace

import numpy as np
from scipy import stats

# Paper eq. 2 is written without a prefactor and read in the paper's units, α in cm-1; in SI
# the high branch is α = 100 m-1 · exp(−a D³ sin²θ).
ALPHA_EXP_PREFACTOR = 100.0  # m-1
MIN_LOW = 3    # points on the linear branch (two would always fit exactly)
MIN_HIGH = 2   # points on the exponential branch when there is one (one would fit exactly)
_GN_ITER = 20


def alpha_linear(theta_deg, b, a_prime):
    """The low-angle branch α = b − a′ sin θ, m-1."""
    return b - a_prime * np.sin(np.radians(theta_deg))


def alpha_exponential(theta_deg, a, D, prefactor=ALPHA_EXP_PREFACTOR):
    """The high-angle branch α = exp(−a D³ sin²θ), in cm-1 as the paper writes it; m-1."""
    return prefactor * np.exp(-a * D**3 * np.sin(np.radians(theta_deg)) ** 2)


@dataclass(frozen=True)
class TransitionFit:
    theta_T: float            # degree, zero of the low branch
    theta_T_ci: tuple         # (low, high) degree, 95% bootstrap
    branch_theta: float       # degree, midpoint between the last low-branch and first high-branch θ
    b: float                  # m-1
    a_prime: float            # m-1
    a_exp: float              # m-3, NaN without D
    exp_rate: float           # a D³ (1), the high branch's rate in sin²θ
    n_low: int
    n_high: int
    ci_method: str            # "balls" (bootstrap replicates of α) or "parametric" (α ± SE)
    reason: str = ""


def _weights(alpha_se, n):
    se = np.full(n, np.nan) if alpha_se is None else np.asarray(alpha_se, dtype=np.float64)
    ok = np.isfinite(se) & (se > 0)
    if not ok.any():
        return np.ones(n)
    w = np.where(ok, 1.0 / np.where(ok, se, 1.0) ** 2, np.nan)
    return np.where(ok, w, np.median(w[ok]))


def _low_fit(s, w, A):
    """Weighted fit of α = b − a′ s for every row of A (R, k): (b, a′, SSE) arrays of length R."""
    X = np.column_stack([np.ones_like(s), -s])
    XtW = X.T * w
    beta = np.linalg.solve(XtW @ X, XtW @ A.T)  # (2, R)
    resid = A - (X @ beta).T
    return beta[0], beta[1], (w * resid**2).sum(axis=1)


def _high_fit(s2, w, A):
    """Weighted least squares of α = P exp(−c s²) (P fixed) for every row of A: (c, SSE)."""
    P = ALPHA_EXP_PREFACTOR
    y = -np.log(np.clip(A, 1e-12 * P, None) / P)
    wl = w * np.clip(A, 1e-12 * P, None) ** 2  # weights of ln α: (α/σ)²
    c = (wl * s2 * y).sum(axis=1) / (wl * s2**2).sum(axis=1)
    for _ in range(_GN_ITER):  # Gauss–Newton in α itself, so the SSE is comparable with the line's
        model = P * np.exp(-np.outer(c, s2))
        J = -s2 * model
        r = A - model
        c = c + (w * J * r).sum(axis=1) / np.maximum((w * J * J).sum(axis=1), 1e-300)
    resid = A - P * np.exp(-np.outer(c, s2))
    return c, (w * resid**2).sum(axis=1)


def _best_split(theta, w, A, min_low, min_high):
    """For every row of A choose the split; return per-row k, b, a′, c and the candidate list."""
    n = theta.size
    s = np.sin(np.radians(theta))
    ks = [k for k in range(min_low, n + 1) if n - k == 0 or n - k >= min_high]
    R = A.shape[0]
    sse = np.empty((len(ks), R))
    b, ap, c = (np.full((len(ks), R), np.nan) for _ in range(3))
    for i, k in enumerate(ks):
        b[i], ap[i], sse_low = _low_fit(s[:k], w[:k], A[:, :k])
        if k < n:
            c[i], sse_high = _high_fit(s[k:] ** 2, w[k:], A[:, k:])
        else:
            sse_high = 0.0
        sse[i] = sse_low + sse_high
    best = np.argmin(np.where(np.isfinite(sse), sse, np.inf), axis=0)
    cols = np.arange(R)
    return np.asarray(ks)[best], b[best, cols], ap[best, cols], c[best, cols]


def _theta_T(b, a_prime):
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = b / a_prime
    ok = (a_prime > 0) & (ratio > 0) & (ratio <= 1)
    return np.where(ok, np.degrees(np.arcsin(np.where(ok, ratio, 0.0))), np.nan)


def _nan_transition(reason, n_low=0, n_high=0, ci_method=""):
    return TransitionFit(np.nan, (np.nan, np.nan), np.nan, np.nan, np.nan, np.nan, np.nan,
                         n_low, n_high, ci_method, reason)


def transition_angle(theta_deg, alpha, alpha_se=None, *, D=None, alpha_boot=None, n_boot=1000,
                     seed=0, min_low=MIN_LOW, min_high=MIN_HIGH):
    """θ_T from a piecewise fit of α(θ): a line in sin θ below the split, eq. 2 above it.

    theta_deg, alpha, alpha_se: one value per angle (degree, m-1, m-1); NaN α (no trapped balls,
      e.g. regime B) are left out. Weights are 1/SE² (unit weights if no SE is usable).
    D: ball diameter (m), needed to turn the high branch's rate a D³ into a (m-3).
    alpha_boot: optional (n_theta, R) bootstrap replicates of α over balls (TailFit.alpha_boot);
      if given the CI bootstraps over balls, otherwise it is parametric over α ± SE (n_boot, seed).
      The split is re-chosen in every replicate, so its uncertainty enters the CI.
    """
    theta = np.asarray(theta_deg, dtype=np.float64).ravel()
    alpha = np.asarray(alpha, dtype=np.float64).ravel()
    se = None if alpha_se is None else np.asarray(alpha_se, dtype=np.float64).ravel()
    ok = np.isfinite(theta) & np.isfinite(alpha)
    if np.unique(theta[ok]).size < 2:
        return _nan_transition("a single θ (or none) with a finite α: no transition can be fitted")
    if ok.sum() < min_low:
        return _nan_transition(f"too few θ with a finite α ({int(ok.sum())} < {min_low})")
    order = np.argsort(theta[ok], kind="stable")
    theta_f, alpha_f = theta[ok][order], alpha[ok][order]
    w = _weights(None if se is None else se[ok][order], theta_f.size)

    k, b, ap, c = _best_split(theta_f, w, alpha_f[None, :], min_low, min_high)
    k, b, ap, c = int(k[0]), float(b[0]), float(ap[0]), float(c[0])
    n = theta_f.size
    branch = 0.5 * (theta_f[k - 1] + theta_f[k]) if k < n else float(theta_f[-1])
    a_exp = c / D**3 if (D is not None and k < n and np.isfinite(c)) else np.nan
    theta_T = float(_theta_T(np.array([b]), np.array([ap]))[0])

    if alpha_boot is not None:
        boot = np.asarray(alpha_boot, dtype=np.float64)[ok][order].T  # (R, n)
        boot = boot[np.all(np.isfinite(boot), axis=1)]
        ci_method = "balls"
    else:
        rng = np.random.default_rng(seed)
        sig = np.where(np.isfinite(1.0 / np.sqrt(w)), 1.0 / np.sqrt(w), 0.0)
        boot = alpha_f + sig * rng.standard_normal((int(n_boot), n))
        ci_method = "parametric"
    ci = (np.nan, np.nan)
    reason = ""
    if boot.shape[0] >= 20:
        _, bb, bap, _ = _best_split(theta_f, w, boot, min_low, min_high)
        tt = _theta_T(bb, bap)
        if np.isfinite(tt).mean() >= 0.5:
            ci = (float(np.nanpercentile(tt, 2.5)), float(np.nanpercentile(tt, 97.5)))
        else:
            reason = "fewer than half of the bootstrap replicates cross zero: no CI"
    else:
        reason = "too few usable bootstrap replicates for a CI"
    if not np.isfinite(theta_T):
        reason = "the low branch does not cross zero (a′ ≤ 0 or b/a′ outside (0, 1])"
    return TransitionFit(theta_T, ci, float(branch), b, ap, float(a_exp), c, k, n - k, ci_method, reason)


@dataclass(frozen=True)
class DivergenceFit:
    amplitude: float        # m·degree, L* = A / |θ − θ_T|
    amplitude_ci: tuple
    exponent: float         # p of L* = A′ / |θ − θ_T|^p (the paper's value is 1)
    exponent_ci: tuple
    n: int
    reason: str = ""


def L_star_divergence(theta_deg, L_star, theta_T):
    """Fit L* = A/|θ − θ_T| on the angles below θ_T (the paper's approach from below).

    Least squares in ln L* (the scatter of L* grows with L*), so ln A is the mean of
    ln L* + ln|θ − θ_T|, with a t-interval. The exponent p of a free power law is fitted alongside.
    """
    theta = np.asarray(theta_deg, dtype=np.float64).ravel()
    L = np.asarray(L_star, dtype=np.float64).ravel()
    if theta_T is None or not np.isfinite(theta_T):
        return DivergenceFit(np.nan, (np.nan, np.nan), np.nan, (np.nan, np.nan), 0, "no θ_T")
    use = np.isfinite(theta) & np.isfinite(L) & (L > 0) & (theta < theta_T)
    m = int(use.sum())
    if m < 2:
        return DivergenceFit(np.nan, (np.nan, np.nan), np.nan, (np.nan, np.nan), m,
                             f"too few finite L* below θ_T ({m} < 2)")
    x = np.log(theta_T - theta[use])
    y = np.log(L[use])
    lnA = y + x
    mean, sem = lnA.mean(), lnA.std(ddof=1) / np.sqrt(m)
    t = stats.t.ppf(0.975, m - 1)
    amp_ci = (float(np.exp(mean - t * sem)), float(np.exp(mean + t * sem)))
    p, p_ci, reason = np.nan, (np.nan, np.nan), ""
    if m >= 3 and np.ptp(x) > 0:
        res = stats.linregress(x, y)
        tp = stats.t.ppf(0.975, m - 2)
        p = -res.slope
        p_ci = (float(p - tp * res.stderr), float(p + tp * res.stderr))
    else:
        reason = "exponent needs at least 3 angles below θ_T"
    return DivergenceFit(float(np.exp(mean)), amp_ci, float(p), p_ci, m, reason)


@dataclass(frozen=True)
class DivergenceAngleFit:
    theta_AB: float         # degree, where L* = A/(θ_AB − θ) diverges
    theta_AB_ci: tuple      # (low, high) degree, 95%: the delete-one-angle jackknife
    amplitude: float        # m·degree, A
    n: int                  # angles with a finite L* in the fit
    reason: str = ""


_Z95 = 1.959963984540054
MIN_DIVERGENCE_ANGLES = 3   # two parameters: three angles at least


def _inverse_line(theta, inv_L, w):
    """Weighted line 1/L* = c0 + c1 θ for every row of inv_L (R, k): (c0, c1) arrays of length R."""
    X = np.column_stack([np.ones_like(theta), theta])
    XtW = X.T * w
    beta = np.linalg.solve(XtW @ X, XtW @ inv_L.T)
    return beta[0], beta[1]


def _divergence(theta, L, w):
    """(θ_AB, A) of the weighted line through 1/L*: where it falls to zero, θ_AB = −c0/c1, A = −1/c1;
    NaN where it does not fall (c1 ≥ 0)."""
    c0, c1 = (float(c[0]) for c in _inverse_line(theta, 1.0 / L[None, :], w))
    return (-c0 / c1, -1.0 / c1) if c1 < 0 else (np.nan, np.nan)


def _jackknife_ci(theta, L, w, theta_AB):
    """95% CI of θ_AB by the delete-one-angle jackknife, t with m − 1 degrees of freedom: NaN, and why,
    if a fit without one of the angles has no divergence."""
    m = theta.size
    keep = ~np.eye(m, dtype=bool)
    loo = np.array([_divergence(theta[k], L[k], w[k])[0] for k in keep])
    if not np.isfinite(loo).all():
        return (np.nan, np.nan), "without one of the angles 1/L* does not fall: no CI"
    half = stats.t.ppf(0.975, m - 1) * np.sqrt((m - 1) / m * np.sum((loo - loo.mean()) ** 2))
    return (float(theta_AB - half), float(theta_AB + half)), ""


def divergence_angle(theta_deg, L_star, L_star_ci_low=None, L_star_ci_high=None, *, ci=True):
    """θ_AB (degree): the angle where the median stopping distance diverges, L* = A/(θ_AB − θ) (paper
    Sec. III, Fig. 4), fitted on the angles with a finite L* (regime A: more than half the balls trapped).

    The form is a line in 1/L* = (θ_AB − θ)/A, fitted by weighted least squares; θ_AB is where it falls
    to zero, as θ_T is where α's line does. Each L*'s error is relative, s = ln(high/low)/(2 × 1.96)
    from its 95% interval (Kaplan–Meier's Greenwood band), so 1/L* carries s/L*; where no interval is
    finite every angle weighs alike in ln L*. The weights put θ_AB on the angles nearest it, and the
    CI (ci=True) is the delete-one-angle jackknife: it carries how far θ_AB rests on any one angle, the
    form's error with the L*s' own. A bootstrap over the L* errors alone holds the form fixed, and its
    CI can be a hundred times narrower than the shift from dropping one angle (docs/physics.md).
    """
    theta = np.asarray(theta_deg, dtype=np.float64).ravel()
    L = np.asarray(L_star, dtype=np.float64).ravel()
    use = np.isfinite(theta) & np.isfinite(L) & (L > 0)
    m = int(use.sum())
    nan = DivergenceAngleFit(np.nan, (np.nan, np.nan), np.nan, m)
    if np.unique(theta[use]).size < MIN_DIVERGENCE_ANGLES:
        return replace(nan, reason=f"fewer than {MIN_DIVERGENCE_ANGLES} angles with a finite L* ({m})")
    theta, L = theta[use], L[use]
    s = np.full(m, np.nan)
    if L_star_ci_low is not None and L_star_ci_high is not None:
        lo = np.asarray(L_star_ci_low, dtype=np.float64).ravel()[use]
        hi = np.asarray(L_star_ci_high, dtype=np.float64).ravel()[use]
        with np.errstate(divide="ignore", invalid="ignore"):
            s = np.log(hi / lo) / (2 * _Z95)
    good = np.isfinite(s) & (s > 0)
    s = np.where(good, s, np.median(s[good]) if good.any() else 1.0)
    w = (L / s) ** 2                                  # 1/σ² of 1/L*, σ = s/L
    theta_AB, A = _divergence(theta, L, w)
    if not np.isfinite(theta_AB):
        return replace(nan, reason="1/L* does not fall with θ: no divergence ahead")
    band, reason = _jackknife_ci(theta, L, w, theta_AB) if ci else ((np.nan, np.nan), "")
    return DivergenceAngleFit(theta_AB, band, A, m, reason)
