"""An empty bed is valid input for the library: a ball on the bare base rolls as on a flat incline."""
import math

import numpy as np
import pytest

from incline import beds, dem3d, records

THETA = 3.0
D = 2.0e-3


@pytest.fixture(scope="module")
def bare():
    return beds.make_bed([], [], [], length=0.05, width=0.01)


def test_a_traced_ball_on_the_bare_base_rolls_at_five_sevenths_g_sin_theta(bare):
    """Rolling without slip from v0: x(t) = x0 + v0 t + (5/14) g sin(theta) t^2 (within 1%)."""
    params = dem3d.Params(t_max=0.1)
    v0 = 0.05
    pos, vel, omega = dem3d.launch_state(bare, D, v0, 0.005, params, THETA)
    run = dem3d.trace(bare, D, THETA, pos, vel, omega, params, t_max=0.1, sample_dt=1e-3)
    t, x = run["time"].values, run["x"].values
    expected = x[0] + v0 * t + 5 / 14 * params.g * math.sin(math.radians(THETA)) * t**2
    assert np.max(np.abs(x - expected)) == pytest.approx(0.0, abs=0.01 * (expected[-1] - x[0]))


def test_a_batch_on_the_bare_base_escapes_every_ball(bare):
    """Nothing can trap a ball on a smooth incline: each one runs off the strip's end."""
    balls = dem3d.run_batch(bare, D, THETA, 0.05, 4, 1, dem3d.Params(t_max=2.0))
    assert (balls["status"].values == records.ESCAPED).all()
