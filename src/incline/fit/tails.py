"""Exponential tail of the stopping-distance distribution, N ∝ exp(−α L) above L0 (paper eq. 1).

Public: TailFit, exponential_tail, auto_L0.
Escaped and timed-out balls are right-censored: they enter the likelihood through the survival term,
so α = n_events / Σ_tail (L − L0) (closed-form MLE). No histogram bins are fitted.
"""
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize, stats

MIN_EVENTS = 5          # fewer trapped balls in the tail than this: α is not estimated
_BOOT_CHUNK = 2_000_000  # bootstrap index draws held in memory at once


@dataclass(frozen=True)
class TailFit:
    alpha: float                 # m-1
    alpha_se: float              # m-1, from the Fisher information α/√n_events
    alpha_ci: tuple              # (low, high) m-1, 95% percentile bootstrap over balls
    n_tail: int                  # balls with L >= L0, censored ones included
    n_events: int                # trapped balls with L >= L0
    L0: float                    # m
    pvalue: float                # likelihood-ratio test of the exponential against a Weibull tail
    reason: str = ""             # why a NaN, "" when the fit is sound
    alpha_boot: np.ndarray = field(default=None, repr=False, compare=False)  # bootstrap replicates


def clean_sample(distances, censored):
    """Float distances and bool censored flags with the padding (NaN distances) removed."""
    L = np.asarray(distances, dtype=np.float64).ravel()
    c = np.asarray(censored).ravel().astype(bool)
    if c.shape != L.shape:
        raise ValueError(f"distances {L.shape} and censored {c.shape} differ in shape")
    keep = np.isfinite(L)
    return L[keep], c[keep]


def auto_L0(distances, censored):
    """The rule for L0 = "auto": the peak of a Gaussian KDE (Scott's bandwidth) of the trapped distances.

    The paper's distributions peak at L ≈ D and decay exponentially beyond (Sec. III), so the tail
    starts at the mode. For a pure exponential the mode sits at the sample's low edge (+ about a
    bandwidth), which costs a little n but no bias, the exponential being memoryless.
    Returns NaN when there are fewer than two distinct trapped distances.
    """
    L, c = clean_sample(distances, censored)
    ev = L[~c]
    if ev.size < 2 or np.ptp(ev) == 0.0:
        return np.nan
    kde = stats.gaussian_kde(ev)
    hi = np.quantile(ev, 0.99)
    grid = np.linspace(ev.min(), hi if hi > ev.min() else ev.max(), 512)
    return float(grid[np.argmax(kde(grid))])


def _weibull_lr_pvalue(x, event):
    """p-value of the LR test exponential (k = 1) vs Weibull tail, both with right-censoring.

    With the scale profiled out (θ = λ^k = Σ x^k / n_e), ℓ(k) = n_e ln k − n_e ln(Σx^k/n_e)
    + (k−1) Σ_events ln x − n_e, and 2(ℓ(k̂) − ℓ(1)) ~ χ²(1) under the exponential.
    """
    pos = x > 0
    x, event = x[pos], event[pos]
    n_e = int(event.sum())
    if n_e < MIN_EVENTS:
        return np.nan
    x = x / x.mean()  # the statistic is scale-free; this keeps x**k in range
    log_x_ev = np.log(x[event]).sum()

    def loglik(log_k):
        k = np.exp(log_k)
        return n_e * log_k - n_e * np.log(np.sum(x**k) / n_e) + (k - 1.0) * log_x_ev - n_e

    res = optimize.minimize_scalar(lambda lk: -loglik(lk), bounds=(-3.0, 3.0), method="bounded")
    lr = max(0.0, 2.0 * (-res.fun - loglik(0.0)))
    return float(stats.chi2.sf(lr, 1))


def _nan_fit(reason, L0=np.nan, n_tail=0, n_events=0):
    return TailFit(np.nan, np.nan, (np.nan, np.nan), int(n_tail), int(n_events), float(L0),
                   np.nan, reason, np.full(0, np.nan))


def exponential_tail(distances, censored, L0="auto", n_boot=200, seed=0, min_events=MIN_EVENTS):
    """α of the exponential tail of L above L0 by censored maximum likelihood.

    distances: stop distances L (m), NaN entries (padding) ignored.
    censored: True for escaped / timed-out balls (L is a lower bound on their stopping distance).
    L0: tail threshold in m, or "auto" (see auto_L0). Censored balls below L0 carry no tail
      information and are dropped.
    n_boot, seed: bootstrap over all balls (L0 held fixed) for the 95% percentile CI; the
      replicates are kept in `alpha_boot` so that across-θ fits can bootstrap over balls.
    Degenerate samples return NaN with a reason instead of raising.
    """
    L, c = clean_sample(distances, censored)
    if L.size == 0:
        return _nan_fit("no balls")
    if not np.any(~c):
        return _nan_fit("all balls censored (no trapped ball)", n_tail=L.size)
    if isinstance(L0, str):
        if L0 != "auto":
            raise ValueError(f"L0 must be a distance in m or 'auto', got {L0!r}")
        L0 = auto_L0(L, c)
        if not np.isfinite(L0):
            return _nan_fit("too few distinct trapped distances to locate the peak for L0='auto'",
                            n_tail=L.size, n_events=int((~c).sum()))
    L0 = float(L0)
    tail = L >= L0
    event = tail & ~c
    x = np.where(tail, L - L0, 0.0)
    n_tail, n_events = int(tail.sum()), int(event.sum())
    if n_tail == 0:
        return _nan_fit("no tail: no ball at or beyond L0", L0)
    if n_events < min_events:
        return _nan_fit(f"too few trapped balls in the tail ({n_events} < {min_events})", L0, n_tail, n_events)
    exposure = x.sum()
    if exposure <= 0.0:
        return _nan_fit("no tail: every tail ball sits at L0", L0, n_tail, n_events)
    alpha = n_events / exposure
    alpha_se = alpha / np.sqrt(n_events)

    boot = _bootstrap_alpha(event.astype(np.float64), x, n_boot, seed)
    ok = np.isfinite(boot)
    ci = (float(np.percentile(boot[ok], 2.5)), float(np.percentile(boot[ok], 97.5))) if ok.sum() >= 10 \
        else (np.nan, np.nan)
    pvalue = _weibull_lr_pvalue(x[tail], event[tail])
    return TailFit(float(alpha), float(alpha_se), ci, n_tail, n_events, L0, pvalue, "", boot)


def _bootstrap_alpha(event, x, n_boot, seed):
    n = event.size
    rng = np.random.default_rng(seed)
    out = np.empty(int(n_boot))
    rows = max(1, _BOOT_CHUNK // max(n, 1))
    for start in range(0, int(n_boot), rows):
        stop = min(int(n_boot), start + rows)
        idx = rng.integers(0, n, size=(stop - start, n))
        ev, ex = event[idx].sum(axis=1), x[idx].sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            out[start:stop] = np.where((ev > 0) & (ex > 0), ev / ex, np.nan)
    return out
