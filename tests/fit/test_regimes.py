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
