"""The ledger's per-length rates (incline.fit.ledger) on hand-made balls with known energies."""
import numpy as np
import pytest
import xarray as xr

from incline.constants import G
from incline.fit import ledger
from incline.records import ESCAPED, TRAPPED


def _cube(L, losses, status, D=(0.002,), Xi=(0.045, 0.165), theta=2.0):
    dims = ("D", "theta", "Xi", "ball")
    shape = (len(D), 1, len(Xi), np.shape(L)[-1])
    data = {"stop_distance": np.broadcast_to(L, shape), "status": np.broadcast_to(status, shape).astype(float),
            "energy_residual": np.zeros(shape), "n_flights_long": np.ones(shape), "flight_share": np.full(shape, 0.5),
            "grains_touched_per_length": np.full(shape, 2000.0)}
    for k, name in enumerate(ledger.CHANNELS):
        data[name] = np.broadcast_to(losses, shape) * (k + 1)
    return xr.Dataset({k: (dims, np.array(v, dtype=float)) for k, v in data.items()},
                      coords={"D": list(D), "theta": [theta], "Xi": list(Xi), "ball": np.arange(shape[-1])})


def test_channels_are_dem3d_losses():
    """The rates read every dissipation channel dem3d writes, and only those."""
    from incline.dem3d.api import LOSSES
    assert ledger.CHANNELS == LOSSES


def test_rates_pool_the_trapped_balls():
    """Σ loss / Σ L over the trapped balls: an escaped ball and its loss are left out."""
    L = np.array([[0.01, 0.03, 0.5]])
    cube = _cube(L, np.array([[1e-6, 5e-6, 9.0]]), np.array([[TRAPPED, TRAPPED, ESCAPED]]))
    rates = ledger.ledger_rates(cube).isel(D=0, theta=0, Xi=0)
    first = 6e-6 / 0.04
    assert float(rates[ledger.CHANNELS[0]]) == pytest.approx(first)
    assert float(rates["total"]) == pytest.approx(first * 15)
    assert float(rates["flights_per_length"]) == pytest.approx(2 / 0.04)
    assert float(rates["flight_share"]) == pytest.approx(0.5)


def test_stretch_dissipation_matches_K():
    """A rolling ball that loses its kinetic energy (7/10 m V²) and gravity's work over L̃ = V²/2K + j:
    on the stretch between two run-ups the channels dissipate 7/5 K + g sin θ per length and mass."""
    K, j, theta, D = 0.8, 0.01, 2.0, 0.004
    m = float(ledger.ball_mass(D))
    V = np.array([0.15, 0.28])
    L = V**2 / (2 * K) + j
    lost = 0.7 * m * V**2 + m * G * np.sin(np.radians(theta)) * L
    cube = _cube(L[None, :, None], lost[None, :, None] / 15, TRAPPED, D=(D,), theta=theta)
    cube["V_i"] = (("D", "theta", "Xi"), V[None, None, :])
    stretch = ledger.ledger_rates_between(cube, 0.045, 0.165).isel(D=0, theta=0)
    assert float(stretch["total"]) / m == pytest.approx(ledger.dissipation_of_K(K, theta))
    assert float(ledger.K_between(cube, 0.045, 0.165).isel(D=0, theta=0)) == pytest.approx(K)
