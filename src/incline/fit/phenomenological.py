"""The phenomenological friction model of paper Sec. IV.B, fitted to the mean stopping distance L̃(V).

Public: PhenomFit, phenomenological, model_L, linear_intercept.
Above V_l the friction is constant (deceleration K), between V_min and V_l it is viscous (a V):
  L̃ = (V² − V_l²)/2K + (V_l − V_min)/a   for V > V_l   (eq. Xb, linear in V²)
  L̃ = (V − V_min)/a                      for V_min < V ≤ V_l   (eq. Xs, linear in V)
  L̃ = 0                                  for V ≤ V_min (trapped at once)

K is extracted as the paper does ("fitting to the linear part of the L̃ versus V_i² curves"): K =
1/(2 × slope) and j (the intercept) of the weighted straight line of L̃ against V_i² through the
points of the linear part only, the highest launch speeds (at least MIN_LINEAR of them). Where the
linear part begins is chosen by the data: of every split of the speeds into a V² line above and the
viscous line (eq. Xs) below, the one with the least total weighted SSE. The viscous line decides only
where the linear part starts, never the line K is read from. a and V_min come from the viscous line
through the curved part, and V_l is the smaller root of j = −V_l²/2K + (V_l − V_min)/a.

V_min is a trapping speed, and a negative one is never returned silently. By default the fit is free
and a V_min < 0 is flagged (V_min_negative): simulated and measured L̃ keep an offset of about D as
V → 0 (a ball travels about a diameter before it settles; the paper notes L̃ < D is unmeasurable), and
the viscous line's intercept absorbs it as a negative V_min while its slope a, and V_l, stay right.
Holding V_min ≥ 0 instead (V_min_bound=True: the constrained least-squares optimum lies on the bound,
so the viscous line is refitted through the origin, L̃ = V/a, in every split and bootstrap replicate;
flagged V_min_at_bound) forces that offset into a and the split. Measured on the synthetic Fig. 8 data
of tests/data (truth V_min = 0.5 cm/s plus an offset ~D): at D = 10.3 mm the free fit gives V_l = 20.9
cm/s and K = 0.505 m s-2 against a truth of 20.8 and 0.50, the bounded one 12.6 and 0.476 (its split
moves one curved point onto the V² line). So the free fit, flagged, is the default.
"""
from dataclasses import dataclass

import numpy as np

MIN_LINEAR = 3   # points on the V² line
MIN_CURVED = 2   # points on the curved (viscous) part


@dataclass(frozen=True)
class PhenomFit:
    K: float                  # m s-2
    K_ci: tuple
    V_l: float                # m/s
    V_l_ci: tuple
    a: float                  # s-1
    a_ci: tuple
    V_min: float              # m/s
    V_min_ci: tuple
    j: float                  # m, intercept of the V² line
    linear_from: float        # m/s, the lowest V of the linear range
    n_linear: int
    n_curved: int
    reason: str = ""
    V_min_negative: bool = False   # V_min < 0 (free fit, or held at a donor's): an offset of L̃, no trapping speed
    V_min_at_bound: bool = False   # V_min_bound: the free fit gave V_min < 0 and V_min was held at 0
    V_min_free: float = np.nan     # m/s, the unconstrained V_min of the chosen split (NaN when held fixed)


def model_L(V, K, V_l, a, V_min):
    """L̃(V) of the model (m), for arrays of V (m/s).

    V_min is the speed at which the model's ball is trapped, so one launched at or below it travels
    no distance: L̃ = 0 there, never the negative (V − V_min)/a of the viscous line extended.
    """
    V = np.asarray(V, dtype=np.float64)
    return np.where(V > V_l, (V**2 - V_l**2) / (2 * K) + (V_l - V_min) / a, np.maximum((V - V_min) / a, 0.0))


def linear_intercept(K, V_l, a, V_min):
    """j of the model's linear part L̃ = V²/2K + j above V_l (m): j = −V_l²/2K + (V_l − V_min)/a."""
    return -V_l**2 / (2 * K) + (V_l - V_min) / a


def _wls(x, w, Y):
    """Weighted fit Y ≈ c0 + c1 x for every row of Y: (c0, c1, SSE)."""
    X = np.column_stack([np.ones_like(x), x])
    XtW = X.T * w
    beta = np.linalg.solve(XtW @ X, XtW @ Y.T)
    resid = Y - (X @ beta).T
    return beta[0], beta[1], (w * resid**2).sum(axis=1)


def _viscous(V, w, Y, bounded):
    """The viscous line Y ≈ c0 + c1 V for every row: (c0, c1, SSE, at_bound, the free line's V_min).

    bounded: hold V_min = −c0/c1 ≥ 0. Where the free line has a > 0 and V_min < 0 (c1 > 0, c0 > 0),
    the constrained optimum of this convex problem lies on c0 = 0, so those rows are refitted as
    Y ≈ c1 V through the origin.
    """
    c0, c1, sse = _wls(V, w, Y)
    with np.errstate(divide="ignore", invalid="ignore"):
        V_min_free = -c0 / c1
    bound = (c1 > 0) & (c0 > 0) & bounded
    c1_origin = (w * V * Y[bound]).sum(axis=1) / (w * V**2).sum()
    c0, c1, sse = c0.copy(), c1.copy(), sse.copy()
    c0[bound], c1[bound] = 0.0, c1_origin
    sse[bound] = (w * (Y[bound] - c1_origin[:, None] * V) ** 2).sum(axis=1)
    return c0, c1, sse, bound, V_min_free


def _params(j, slope_lin, c0, c1):
    """(K, a, V_min, V_l) from the two straight lines; V_l NaN where they do not cross."""
    with np.errstate(divide="ignore", invalid="ignore"):
        K = 1.0 / (2.0 * slope_lin)
        a = 1.0 / c1
        V_min = np.where(c0 == 0, 0.0, -c0 / c1)  # on the bound: 0, not −0
        # V_l²/2K − V_l/a + (V_min/a + j) = 0; smaller root in the cancellation-free form
        q = V_min / a + j
        disc = (K / a) ** 2 - 2.0 * K * q
        V_l = 2.0 * K * q / (K / a + np.sqrt(disc))
        bad = ~((disc >= 0) & (K > 0) & (a > 0) & (V_l > 0))  # a negative root is no crossover
    return K, a, V_min, np.where(bad, np.nan, V_l)


def _fit_rows(V, w, Y, min_linear, min_curved, fixed=None, bounded=False):
    """Best split per row of Y; `fixed` = (c0, c1) holds the viscous line instead of fitting it.

    Returns per row: the split k, j and slope of the V² line, c0 and c1 of the viscous line, the SSE,
    whether V_min sits at its bound 0, and the free line's V_min (NaN with a fixed line).
    """
    n = V.size
    ks = list(range(0 if fixed else min_curved, n - min_linear + 1))
    R = Y.shape[0]
    sse = np.empty((len(ks), R))
    coef = np.empty((len(ks), 6, R))
    for i, k in enumerate(ks):
        if fixed is None:
            c0, c1, s_cur, bound, V_min_free = _viscous(V[:k], w[:k], Y[:, :k], bounded)
        else:
            c0, c1 = np.full(R, fixed[0]), np.full(R, fixed[1])
            s_cur = (w[:k] * (Y[:, :k] - (fixed[0] + fixed[1] * V[:k])) ** 2).sum(axis=1)
            bound, V_min_free = np.zeros(R, dtype=bool), np.full(R, np.nan)
        j, sl, s_lin = _wls(V[k:] ** 2, w[k:], Y[:, k:])
        sse[i] = s_cur + s_lin
        coef[i] = (j, sl, c0, c1, bound, V_min_free)
    best = np.argmin(sse, axis=0)
    cols = np.arange(R)
    j, sl, c0, c1, bound, V_min_free = (coef[best, m, cols] for m in range(6))
    return np.asarray(ks)[best], j, sl, c0, c1, sse[best, cols], bound.astype(bool), V_min_free


def _ci(x):
    x = x[np.isfinite(x)]
    if x.size < 20:
        return (np.nan, np.nan)
    return (float(np.percentile(x, 2.5)), float(np.percentile(x, 97.5)))


def _nan_phenom(reason, K=np.nan, j=np.nan, linear_from=np.nan, n_linear=0):
    nan2 = (np.nan, np.nan)
    return PhenomFit(K, nan2, np.nan, nan2, np.nan, nan2, np.nan, nan2, j, linear_from, n_linear, 0, reason)


def phenomenological(V, L_mean, L_se=None, *, n_boot=1000, seed=0, min_linear=MIN_LINEAR,
                     min_curved=MIN_CURVED, a=None, V_min=None, V_min_bound=False):
    """Fit K, V_l, a, V_min (SI) to mean stopping distances L̃ (m) at launch speeds V (m/s).

    L_se: standard errors of L̃ (m), used as weights 1/SE² and for the parametric bootstrap
      (n_boot replicates of L̃ ± SE, split re-chosen in each) that gives every 95% CI. Without
      usable SEs the weights are uniform and the bootstrap noise is the fit's residual scatter.
    With fewer than min_linear + min_curved points only K is fitted, from all points as a V² line.
    a, V_min: if both are given they are held fixed (the paper takes them from D = 10.3 mm for every
      D); only K and j are fitted, the split may leave no point on the viscous part, V_l follows
      from the root, and a_ci, V_min_ci are NaN.
    V_min_bound: hold the fitted V_min ≥ 0 (module docstring). Either way a V_min that is, or would
      be, negative is flagged: V_min_negative (free) or V_min_at_bound (bounded), with V_min_free the
      unconstrained value.
    """
    fixed = None
    if a is not None and V_min is not None:
        if not (np.isfinite(a) and a > 0 and np.isfinite(V_min)):
            return _nan_phenom(f"fixed viscous parameters unusable (a = {a}, V_min = {V_min})")
        fixed = (-V_min / a, 1.0 / a)
        min_curved = 0
    V = np.asarray(V, dtype=np.float64).ravel()
    L = np.asarray(L_mean, dtype=np.float64).ravel()
    se = np.full(V.shape, np.nan) if L_se is None else np.asarray(L_se, dtype=np.float64).ravel()
    ok = np.isfinite(V) & np.isfinite(L)
    order = np.argsort(V[ok], kind="stable")
    V, L, se = V[ok][order], L[ok][order], se[ok][order]
    n = V.size
    if np.unique(V).size < 3:
        return _nan_phenom(f"too few launch speeds with a finite L̃ ({np.unique(V).size} < 3)")
    good_se = np.isfinite(se) & (se > 0)
    w = np.where(good_se, 1.0 / np.where(good_se, se, 1.0) ** 2, np.nan)
    w = np.where(good_se, w, np.median(w[good_se])) if good_se.any() else np.ones(n)

    if n < min_linear + min_curved:
        j, sl, _ = _wls(V**2, w, L[None, :])
        K = float(1.0 / (2.0 * sl[0]))
        return _nan_phenom(f"only {n} speeds: K from a single V² line; a, V_min, V_l need "
                           f"{min_linear + min_curved}", K, float(j[0]), float(V[0]), n)

    k, j, sl, c0, c1, sse, bound, V_min_free = _fit_rows(V, w, L[None, :], min_linear, min_curved, fixed,
                                                         V_min_bound)
    K, a, V_min, V_l = (float(x[0]) for x in _params(j, sl, c0, c1))
    k, at_bound, V_min_free = int(k[0]), bool(bound[0]), float(V_min_free[0])

    rng = np.random.default_rng(seed)
    if good_se.any():
        sig = 1.0 / np.sqrt(w)
    else:
        sig = np.full(n, np.sqrt(sse[0] / max(n - 4, 1)))
    Y = L + sig * rng.standard_normal((int(n_boot), n))
    _, bj, bsl, bc0, bc1, _, _, _ = _fit_rows(V, w, Y, min_linear, min_curved, fixed, V_min_bound)
    bK, ba, bVmin, bVl = _params(bj, bsl, bc0, bc1)

    reason = ""
    if not np.isfinite(V_l):
        reason = "the V² line and the viscous line do not cross at a positive V (no root for V_l)"
    elif not (K > 0 and a > 0):
        reason = "non-physical slopes (K ≤ 0 or a ≤ 0)"
    a_ci, V_min_ci = ((np.nan, np.nan), (np.nan, np.nan)) if fixed else (_ci(ba), _ci(bVmin))
    return PhenomFit(K, _ci(bK), V_l, _ci(bVl), a, a_ci, V_min, V_min_ci, float(j[0]),
                     float(V[k]) if k < n else np.nan, n - k, k, reason, bool(V_min < 0),
                     at_bound, V_min_free)
