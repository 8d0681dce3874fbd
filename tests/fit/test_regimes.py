"""Regimes A (trapped), B (steady), C (airborne) from per-ball status and airborne fraction."""
import numpy as np

from incline import fit


def test_classify_regime():
    nan = np.nan
    status = np.array([
        [0, 0, 0, 1, nan],        # mostly trapped -> A
        [1, 1, 2, 0, nan],        # mostly escaped, rolling -> B
        [1, 1, 1, 1, 1],          # escaped, airborne -> C
        [nan, nan, nan, nan, nan],  # no ball
        [3, 3, 0, 1, 1],          # errors ignored: 1 of 3 trapped -> B
    ])
    air = np.array([
        [0.1] * 5, [0.2] * 5, [0.8] * 5, [nan] * 5, [0.1] * 5,
    ])
    got = fit.classify_regime(status, air)
    assert got.dtype == np.int8
    assert list(got) == [fit.REGIME_A, fit.REGIME_B, fit.REGIME_C, fit.REGIME_NONE, fit.REGIME_B]


def test_thresholds_are_parameters():
    status = np.array([[0, 0, 1, 1]], dtype=float)
    air = np.full((1, 4), 0.3)
    assert fit.classify_regime(status, air)[0] == fit.REGIME_A
    assert fit.classify_regime(status, air, trapped_A=0.75)[0] == fit.REGIME_B
    assert fit.classify_regime(status, air, airborne_C=0.25)[0] == fit.REGIME_C


def test_grain_to_grain_hops_are_not_regime_C():
    """Airborne most of the time but in hops shorter than a radius (a ball rolling over small grains) is B;
    the same airborne time in jumps of several radii is C."""
    status = np.ones((2, 4))
    air = np.full((2, 4), 0.9)
    spacing = np.array([[0.1] * 4, [3.0] * 4])
    assert list(fit.classify_regime(status, air, spacing)) == [fit.REGIME_B, fit.REGIME_C]
    assert fit.classify_regime(status, air, spacing, jump_C=5.0)[1] == fit.REGIME_B
