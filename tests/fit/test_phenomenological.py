"""The friction model of Sec. IV.B: K, V_l, a, V_min recovered from synthetic L̃(V) with noise."""
import numpy as np
import pytest

from incline import fit

TRUTH = {"K": 0.5, "V_l": 0.2, "a": 1.0, "V_min": 0.03}   # SI; K > a V_l: friction drops at V_l
V = np.linspace(0.05, 0.6, 24)
NOISE = 0.005  # relative SE of each L̃


def draw(seed, noise=NOISE):
    L = fit.model_L(V, **TRUTH)
    se = noise * L
    return L + se * np.random.default_rng(seed).standard_normal(V.size), se


def test_model_is_continuous_at_V_l():
    eps = 1e-9
    lo, hi = fit.model_L([TRUTH["V_l"] - eps, TRUTH["V_l"] + eps], **TRUTH)
    assert hi == pytest.approx(lo, abs=1e-7)


def test_model_is_zero_at_and_below_V_min():
    """A ball launched at or below V_min is trapped at once: L̃ = 0 there (exactly), never negative, and the
    viscous line (V − V_min)/a above it; the linear part's intercept j makes L̃ = V²/2K + j above V_l."""
    V_low = np.array([0.0, 0.01, TRUTH["V_min"]])
    np.testing.assert_array_equal(fit.model_L(V_low, **TRUTH), 0.0)
    assert fit.model_L(0.1, **TRUTH) == pytest.approx((0.1 - TRUTH["V_min"]) / TRUTH["a"], rel=1e-12)
    j = fit.linear_intercept(**TRUTH)
    assert fit.model_L(0.5, **TRUTH) == pytest.approx(0.5**2 / (2 * TRUTH["K"]) + j, rel=1e-12)


def test_parameters_recovered_within_5_percent():
    """From 24 speeds with 0.5% noise, the paper's procedure recovers all four parameters within 5%."""
    L, se = draw(1)
    r = fit.phenomenological(V, L, se, n_boot=500, seed=0)
    assert r.reason == ""
    for name, value in TRUTH.items():
        assert getattr(r, name) == pytest.approx(value, rel=0.05), name
        lo, hi = getattr(r, name + "_ci")
        assert lo < getattr(r, name) < hi, name
    assert TRUTH["V_l"] <= r.linear_from <= TRUTH["V_l"] + np.diff(V)[0] + 1e-12


def test_V_l_is_the_smaller_root():
    """The intercept equation has two roots, V_l and 2K/a − V_l; the fit returns the smaller."""
    L, se = draw(2)
    r = fit.phenomenological(V, L, se, n_boot=100)
    other = 2 * r.K / r.a - r.V_l
    assert r.V_l < other
    j = -r.V_l**2 / (2 * r.K) + (r.V_l - r.V_min) / r.a
    assert j == pytest.approx(r.j, rel=1e-9)


def test_unweighted_fit_without_se():
    L, _ = draw(3, noise=0.002)
    r = fit.phenomenological(V, L, None, n_boot=200)
    assert r.K == pytest.approx(TRUTH["K"], rel=0.05) and np.isfinite(r.K_ci[0])


def test_degenerate_phenomenological():
    r = fit.phenomenological([0.1, 0.2], [0.1, 0.2], None)
    assert np.isnan(r.K) and "too few" in r.reason
    r = fit.phenomenological([0.1, 0.2, 0.3, 0.4], [0.1, 0.12, 0.15, 0.2], None)
    assert np.isfinite(r.K) and np.isnan(r.V_l) and "only 4 speeds" in r.reason


@pytest.mark.slow
def test_phenomenological_ci_coverage():
    """The bootstrap CIs of K and V_l cover the truth in about 95% of repeated draws (2% noise)."""
    reps = 150
    hits = {"K": 0, "V_l": 0}
    for k in range(reps):
        L, se = draw(200 + k, noise=0.02)
        r = fit.phenomenological(V, L, se, n_boot=300, seed=k)
        for name in hits:
            lo, hi = getattr(r, name + "_ci")
            hits[name] += lo <= TRUTH[name] <= hi
    for name, h in hits.items():
        assert 0.88 <= h / reps <= 0.995, name


def test_fixed_viscous_parameters_as_in_the_paper():
    """With a and V_min held (the paper's D = 10.3 mm values for every D), K and V_l are still
    recovered within 5% even when no speed lies on the viscous part."""
    V_hi = np.linspace(0.25, 0.6, 10)
    L = fit.model_L(V_hi, **TRUTH)
    se = NOISE * L
    L = L + se * np.random.default_rng(7).standard_normal(V_hi.size)
    r = fit.phenomenological(V_hi, L, se, n_boot=200, a=TRUTH["a"], V_min=TRUTH["V_min"])
    assert r.K == pytest.approx(TRUTH["K"], rel=0.05) and r.V_l == pytest.approx(TRUTH["V_l"], rel=0.05)
    assert r.a == TRUTH["a"] and np.isnan(r.a_ci[0]) and r.n_curved == 0


def test_K_is_read_from_the_linear_part_alone():
    """K = 1/(2 × slope) of the weighted V² line through the linear points only, as the paper extracts it:
    refitting those points alone gives the same K and intercept to rounding."""
    L, se = draw(4)
    r = fit.phenomenological(V, L, se, n_boot=50)
    lin = V >= r.linear_from
    assert lin.sum() == r.n_linear
    slope, j = np.polyfit(V[lin] ** 2, L[lin], 1, w=1 / se[lin])
    assert r.K == pytest.approx(1 / (2 * slope), rel=1e-9) and r.j == pytest.approx(j, rel=1e-9)


# Table I's big-ball values: a slow ball keeps about a diameter of L̃ as V → 0 (it travels before it settles)
SLOW = {"K": 0.5, "V_l": 0.2, "a": 2.0, "V_min": 0.005}
OFFSET = 0.01   # m


def draw_offset(seed):
    L = fit.model_L(V, **SLOW) + OFFSET
    se = NOISE * L
    return L + se * np.random.default_rng(seed).standard_normal(V.size), se


def test_negative_V_min_is_flagged_not_hidden():
    """An offset of L̃ makes the free viscous line's V_min negative; the fit flags it and keeps a, V_l right."""
    L, se = draw_offset(5)
    r = fit.phenomenological(V, L, se, n_boot=100)
    assert r.V_min == pytest.approx(SLOW["V_min"] - SLOW["a"] * OFFSET, abs=0.003)
    assert r.V_min < 0 and r.V_min_negative and not r.V_min_at_bound and r.V_min_free == r.V_min
    assert r.V_l == pytest.approx(SLOW["V_l"], rel=0.05) and r.K == pytest.approx(SLOW["K"], rel=0.05)
    clean = fit.phenomenological(V, *draw(5), n_boot=100)
    assert clean.V_min > 0 and not clean.V_min_negative


def test_bounded_V_min_holds_zero_and_says_so():
    """V_min_bound=True: where the free V_min < 0 the viscous line goes through the origin (V_min = 0 in the
    estimate and every replicate), the row is flagged, and the free value is kept."""
    L, se = draw_offset(5)
    free = fit.phenomenological(V, L, se, n_boot=100)
    r = fit.phenomenological(V, L, se, n_boot=100, V_min_bound=True)
    assert r.V_min == 0.0 and r.V_min_at_bound and not r.V_min_negative
    assert r.V_min_free < 0 and r.V_min_ci[0] >= 0.0
    k = r.n_curved
    a = np.sum(V[:k] ** 2 / se[:k] ** 2) / np.sum(V[:k] * L[:k] / se[:k] ** 2)
    assert r.a == pytest.approx(a, rel=1e-9)   # the weighted line L̃ = V/a through the origin
    assert abs(r.a - SLOW["a"]) > abs(free.a - SLOW["a"])   # the offset goes into a


def test_bounded_V_min_is_inactive_when_the_free_fit_is_positive():
    L, se = draw(6)
    free = fit.phenomenological(V, L, se, n_boot=50, seed=1)
    bounded = fit.phenomenological(V, L, se, n_boot=50, seed=1, V_min_bound=True)
    assert free.V_min > 0 and bounded == free
