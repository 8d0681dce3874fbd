"""Censored exponential tails (α) and the Kaplan–Meier median L*: recovery from synthetic samples."""
import numpy as np
import pytest

from incline import fit

ALPHA = 290.0   # m-1, the paper's 2.9 cm-1 (D = 2 mm, θ = 3.5°)
L_START = 0.002  # m, the tail starts at about D


def escaped_sample(n, alpha, censored_fraction, seed):
    """Exponential stopping distances above L_START; balls past the plane's end escape (censored there)."""
    rng = np.random.default_rng(seed)
    L = L_START + rng.exponential(1.0 / alpha, n)
    L_plane = L_START - np.log(censored_fraction) / alpha  # P(L > L_plane) = censored_fraction
    return np.minimum(L, L_plane), L > L_plane


@pytest.mark.parametrize("L0", [L_START, "auto"])
def test_alpha_recovered_with_20_percent_censored(L0):
    """At n = 20 000 with 20% escaped, the censored MLE recovers α within 3%."""
    L, cens = escaped_sample(20_000, ALPHA, 0.2, seed=1)
    assert cens.mean() == pytest.approx(0.2, abs=0.01)
    r = fit.exponential_tail(L, cens, L0, n_boot=100, seed=0)
    assert r.reason == ""
    assert r.alpha == pytest.approx(ALPHA, rel=0.03)
    assert r.alpha_ci[0] < r.alpha < r.alpha_ci[1]
    assert r.alpha_se == pytest.approx(r.alpha / np.sqrt(r.n_events))


def test_ignoring_censoring_would_fail():
    """Dropping the escaped balls instead of using their survival term biases α by far more than 3%."""
    L, cens = escaped_sample(20_000, ALPHA, 0.2, seed=1)
    naive = fit.exponential_tail(L[~cens], np.zeros((~cens).sum(), bool), L_START, n_boot=0)
    assert abs(naive.alpha / ALPHA - 1) > 0.1


def test_padding_is_ignored():
    """NaN distances (cube padding) do not enter the fit."""
    L, cens = escaped_sample(2_000, ALPHA, 0.2, seed=2)
    a = fit.exponential_tail(L, cens, L_START, n_boot=50, seed=0)
    b = fit.exponential_tail(np.r_[L, np.full(300, np.nan)], np.r_[cens, np.ones(300, bool)], L_START,
                             n_boot=50, seed=0)
    assert a.alpha == b.alpha and a.n_tail == b.n_tail


def test_goodness_of_fit_separates_exponential_from_gamma():
    """The LR test against a Weibull tail accepts an exponential sample and rejects a gamma(k=3) one."""
    L, cens = escaped_sample(3_000, ALPHA, 0.2, seed=3)
    assert fit.exponential_tail(L, cens, L_START, n_boot=0).pvalue > 0.01
    rng = np.random.default_rng(3)
    G = L_START + rng.gamma(3.0, 1.0 / ALPHA, 3_000)
    assert fit.exponential_tail(G, np.zeros(G.size, bool), L_START, n_boot=0).pvalue < 1e-3


@pytest.mark.parametrize("case, expect", [
    ("all_censored", "all balls censored"),
    ("empty", "no balls"),
    ("no_tail", "no tail"),
    ("few", "too few trapped"),
])
def test_degenerate_samples_give_nan_with_reason(case, expect):
    L, cens = escaped_sample(500, ALPHA, 0.2, seed=4)
    args = {"all_censored": (L, np.ones(L.size, bool), "auto"),
            "empty": (np.array([]), np.array([], bool), "auto"),
            "no_tail": (L, cens, 10.0),
            "few": (L[:3], np.zeros(3, bool), L_START)}[case]
    r = fit.exponential_tail(*args, n_boot=50, seed=0)
    assert np.isnan(r.alpha) and np.isnan(r.alpha_se) and np.isnan(r.alpha_ci[0])
    assert expect in r.reason


def test_kaplan_meier_median_with_censoring():
    """The KM median of a censored exponential sample is L_START + ln2/α (within 3%), inside its CI."""
    rng = np.random.default_rng(5)
    n = 5_000
    L = L_START + rng.exponential(1.0 / ALPHA, n)
    C = L_START + rng.exponential(4.0 / ALPHA, n)  # random censoring, about 20%
    obs, cens = np.minimum(L, C), C < L
    truth = L_START + np.log(2) / ALPHA
    r = fit.kaplan_meier_median(obs, cens, alpha=ALPHA)
    assert r.L_star == pytest.approx(truth, rel=0.03)
    assert r.L_star_ci[0] < r.L_star < r.L_star_ci[1]
    # asymptotic SE of a median: 1 / (2 f(median) √n), f = α/2 there; censoring widens it a little
    half_width = 0.5 * (r.L_star_ci[1] - r.L_star_ci[0])
    assert 0.8 <= half_width / (1.96 / (ALPHA * np.sqrt(n))) <= 1.5
    assert r.L_star_alpha == pytest.approx(np.log(2) / ALPHA)
    naive = np.median(obs[~cens])  # ignoring censoring pulls the median down
    assert naive < r.L_star_ci[0]


def test_kaplan_meier_degenerate():
    r = fit.kaplan_meier_median([0.1, 0.2], [True, True])
    assert np.isnan(r.L_star) and "censored" in r.reason
    r = fit.kaplan_meier_median([0.1, 0.2, 0.3, 0.4], [False, True, True, True])
    assert np.isnan(r.L_star) and "never falls to 1/2" in r.reason


def test_mean_trapped():
    m, se, sd = fit.mean_trapped([1.0, 2.0, 3.0, 100.0], [False, False, False, True])
    assert (m, sd) == (2.0, 1.0) and se == pytest.approx(1 / np.sqrt(3))


@pytest.mark.slow
def test_alpha_bootstrap_ci_coverage():
    """The 95% bootstrap CI of α covers the truth in about 95% of repeated synthetic draws."""
    reps, hits = 300, 0
    for k in range(reps):
        L, cens = escaped_sample(400, ALPHA, 0.2, seed=1000 + k)
        lo, hi = fit.exponential_tail(L, cens, L_START, n_boot=300, seed=k).alpha_ci
        hits += lo <= ALPHA <= hi
    assert 0.91 <= hits / reps <= 0.98


@pytest.mark.slow
def test_kaplan_meier_ci_coverage():
    """The Greenwood-band CI of L* covers the true median in about 95% of repeated censored draws."""
    reps, hits = 300, 0
    truth = L_START + np.log(2) / ALPHA
    for k in range(reps):
        rng = np.random.default_rng(5000 + k)
        L = L_START + rng.exponential(1.0 / ALPHA, 400)
        C = L_START + rng.exponential(4.0 / ALPHA, 400)
        lo, hi = fit.kaplan_meier_median(np.minimum(L, C), C < L).L_star_ci
        hits += lo <= truth <= hi
    assert 0.91 <= hits / reps <= 0.985
