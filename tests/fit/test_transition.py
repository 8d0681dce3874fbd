"""θ_T from a piecewise α(θ), the exponential branch, the divergence of L* and its angle θ_AB."""
import numpy as np
import pytest

from incline import fit

D = 0.002
THETA_T = 4.6                                   # degree, the paper's θ_T at D = 2 mm
B = 1211.0                                      # m-1: α(3.5°) = 2.9 cm-1 on the line
A_PRIME = B / np.sin(np.radians(THETA_T))
RATE = 91.0                                     # a D³: α(5°) ≈ 0.5 cm-1
LOW = np.arange(1.5, 4.01, 0.5)
HIGH = np.arange(5.0, 8.01, 0.5)


def alpha_true(theta):
    theta = np.asarray(theta, dtype=float)
    return np.where(theta <= 4.0, B - A_PRIME * np.sin(np.radians(theta)),
                    100.0 * np.exp(-RATE * np.sin(np.radians(theta)) ** 2))


def noisy(seed, rel=0.03):
    theta = np.r_[LOW, HIGH]
    a = alpha_true(theta)
    se = rel * a
    return theta, a + se * np.random.default_rng(seed).standard_normal(a.size), se


def test_theta_T_recovered_from_piecewise_alpha():
    """θ_T from α = b − a′ sin θ (3% noise, branch split unknown) within 0.1°; the split is found."""
    theta, a, se = noisy(1)
    r = fit.transition_angle(theta, a, se, D=D, n_boot=500, seed=0)
    assert r.reason == ""
    assert abs(r.theta_T - THETA_T) < 0.1
    assert r.theta_T_ci[0] < r.theta_T < r.theta_T_ci[1]
    assert 4.0 < r.branch_theta < 5.0 and r.n_low == LOW.size and r.n_high == HIGH.size
    assert r.b == pytest.approx(B, rel=0.05) and r.a_prime == pytest.approx(A_PRIME, rel=0.05)
    assert r.a_exp == pytest.approx(RATE / D**3, rel=0.05)
    assert r.ci_method == "parametric"


def test_theta_T_bootstrap_over_balls():
    """Given per-θ bootstrap replicates of α, the CI comes from them and brackets θ_T."""
    theta, a, se = noisy(2)
    rng = np.random.default_rng(3)
    boot = a[:, None] + se[:, None] * rng.standard_normal((a.size, 400))
    r = fit.transition_angle(theta, a, se, D=D, alpha_boot=boot)
    assert r.ci_method == "balls"
    assert r.theta_T_ci[0] < THETA_T < r.theta_T_ci[1]


def test_regime_B_points_without_alpha_are_left_out():
    """Angles with no trapped ball (α NaN) do not stop the fit."""
    theta, a, se = noisy(4)
    theta, a, se = np.r_[theta, 9, 10], np.r_[a, np.nan, np.nan], np.r_[se, np.nan, np.nan]
    assert abs(fit.transition_angle(theta, a, se, D=D, n_boot=200).theta_T - THETA_T) < 0.1


@pytest.mark.parametrize("theta, alpha, expect", [
    ([3.0], [100.0], "single θ"),
    ([3.0, 3.0, 3.0], [100.0, 110.0, 90.0], "single θ"),
    ([2.0, 3.0, 4.0], [np.nan, np.nan, np.nan], "single θ"),
    ([2.0, 3.0], [100.0, 50.0], "too few θ"),
    ([2.0, 3.0, 4.0, 5.0], [10.0, 20.0, 30.0, 40.0], "does not cross zero"),
])
def test_degenerate_transition(theta, alpha, expect):
    r = fit.transition_angle(theta, alpha, np.full(len(theta), 1.0), D=D, n_boot=100)
    assert np.isnan(r.theta_T) and expect in r.reason


def test_L_star_divergence():
    """L* = A/|θ − θ_T| with 5% scatter: A within 5% and exponent 1 within 0.1."""
    theta = np.linspace(2.0, 4.4, 9)
    A = 0.01  # m degree
    rng = np.random.default_rng(6)
    L = A / (THETA_T - theta) * np.exp(0.05 * rng.standard_normal(theta.size))
    r = fit.L_star_divergence(np.r_[theta, 5.0, 6.0], np.r_[L, 0.3, 0.5], THETA_T)
    assert r.n == theta.size
    assert r.amplitude == pytest.approx(A, rel=0.05)
    assert r.amplitude_ci[0] < A < r.amplitude_ci[1]
    assert abs(r.exponent - 1.0) < 0.1
    assert "θ_T" in fit.L_star_divergence(theta, L, np.nan).reason


@pytest.mark.slow
def test_theta_T_ci_coverage():
    """The parametric-bootstrap CI of θ_T covers the truth in about 95% of repeated draws."""
    reps, hits = 200, 0
    for k in range(reps):
        theta, a, se = noisy(100 + k, rel=0.1)
        lo, hi = fit.transition_angle(theta, a, se, D=D, n_boot=400, seed=k).theta_T_ci
        hits += lo <= THETA_T <= hi
    assert 0.90 <= hits / reps <= 0.99


def test_divergence_angle_recovers_theta_AB_from_noisy_L_star():
    """L* = A/(θ_AB − θ) with 10% log-normal scatter at seven angles below θ_AB = 4.4°: θ_AB within 0.15°
    and A within 15%, the 95% CI covering the truth, the angles above (no L*) ignored."""
    rng = np.random.default_rng(3)
    theta = np.array([2.5, 3.0, 3.25, 3.5, 3.75, 4.0, 4.2, 4.6, 5.0])
    A = 0.01                                          # m·degree
    L = np.where(theta < 4.4, A / (4.4 - theta), np.nan) * np.exp(0.10 * rng.standard_normal(theta.size))
    ab = fit.divergence_angle(theta, L, L * np.exp(-1.96 * 0.1), L * np.exp(1.96 * 0.1))
    assert ab.n == 7 and not ab.reason
    assert ab.theta_AB == pytest.approx(4.4, abs=0.15)
    assert ab.amplitude == pytest.approx(A, rel=0.15)
    assert ab.theta_AB_ci[0] < 4.4 < ab.theta_AB_ci[1]


def test_divergence_angle_coverage():
    """Over 200 noisy data sets of the right form the 95% CI covers the true θ_AB in 88-99% of them."""
    rng = np.random.default_rng(11)
    theta = np.array([1.5, 1.75, 2.0, 2.25, 2.4])
    hits = 0
    for _ in range(200):
        L = 0.05 / (2.6 - theta) * np.exp(0.15 * rng.standard_normal(theta.size))
        ab = fit.divergence_angle(theta, L, L * np.exp(-1.96 * 0.15), L * np.exp(1.96 * 0.15))
        hits += ab.theta_AB_ci[0] <= 2.6 <= ab.theta_AB_ci[1]
    assert 0.88 <= hits / 200 <= 0.99


def test_divergence_angle_ci_carries_the_form_error():
    """L* of another form, A/(θ_AB − θ)², precise to 2%: the line in 1/L* misfits, and θ_AB rests on the
    highest angles. The CI (the delete-one-angle jackknife) covers the θ_AB fitted without the highest
    angle, which a bootstrap over the L* errors alone (±0.002° here) did not."""
    theta = np.array([2.5, 3.0, 3.25, 3.5, 3.75, 4.0, 4.2])
    L = 0.01 / (4.4 - theta) ** 2
    band = (L * np.exp(-1.96 * 0.02), L * np.exp(1.96 * 0.02))
    ab = fit.divergence_angle(theta, L, *band)
    without_top = fit.divergence_angle(theta[:-1], L[:-1], band[0][:-1], band[1][:-1], ci=False)
    assert abs(without_top.theta_AB - ab.theta_AB) > 0.05
    assert ab.theta_AB_ci[0] <= without_top.theta_AB <= ab.theta_AB_ci[1]
    assert np.isnan(fit.divergence_angle(theta, L, *band, ci=False).theta_AB_ci[0])


def test_divergence_angle_without_a_divergence_for_some_angle_has_no_ci():
    """1/L* = 100, 40, 60 m-1 at 2, 3, 4°: the line falls, but without the 2° point it rises, so the
    jackknife has no θ_AB there: θ_AB stands, its CI is NaN and the reason says why."""
    ab = fit.divergence_angle([2.0, 3.0, 4.0], [0.01, 0.025, 1 / 60])
    assert np.isfinite(ab.theta_AB) and np.isnan(ab.theta_AB_ci).all() and "no CI" in ab.reason


@pytest.mark.parametrize("L, word", [([0.01, np.nan, np.nan, np.nan], "fewer than 3"),
                                     ([0.05, 0.04, 0.03, 0.02], "does not fall")])
def test_divergence_angle_degenerate(L, word):
    ab = fit.divergence_angle([2.0, 2.5, 3.0, 3.5], L)
    assert np.isnan(ab.theta_AB) and word in ab.reason
