"""dem3d's energy ledger: where each ball's energy goes, and that the balance closes.

Balance per ball: kinetic + elastic at launch + work of gravity = kinetic + elastic at the end + the
five dissipative channels + residual. The residual is the integrator's own error in the conservative
springs, which the ledger does not hide: ~1e-6 of the energy where no spring dissipates or stores at
the cap (an elastic impact, rolling on a plane), second order in dt for single impacts, and first
order in dt on a rough bed, where the tangential and rolling springs grow with the half-step velocity
while the ball's work is measured at the synchronised one (velocity Verlet's midpoint rule). For the
Hertz law it also holds what the tangential and rolling springs gain or lose as their stiffness
follows √δ (an incremental spring, not a potential): that part does not fall with dt.
"""
import math

import numpy as np
import pytest

from incline import beds, dem3d, records

R = 1e-3


def empty_bed():
    return beds.make_bed([], [], [], length=10.0, width=0.02)


@pytest.fixture(scope="module")
def sand():
    return beds.generate(0.08, 0.01, 0.20e-3, 0.25e-3, 0.8, seed=3, height_jitter=0.02e-3)


def budget(a):
    """(launch energy + gravity's work, residual) from a trace's attrs or a batch's variables."""
    scale = a["kinetic_start"] + a["elastic_start"] + abs(a["gravity_work"])
    return scale, a["energy_residual"]


def trace(params, pos, vel, omega, theta=0.0, t_max=0.2, bed=None, D=2 * R):
    ds = dem3d.trace(empty_bed() if bed is None else bed, D, theta, pos, vel, omega, params, t_max=t_max,
                     sample_dt=1e-3, stop_rule=False)
    return ds.attrs


@pytest.mark.parametrize("law, tolerance", [("linear", 1e-6), ("hertz", 1e-4)])
def test_elastic_frictionless_impact_loses_nothing(law, tolerance):
    """e = 1, μ = 0: every channel is 0 and the balance closes within 1e-6 (linear: its edge steps are
    integrated exactly) or 1e-4 (hertz: velocity Verlet's error on the δ^3/2 spring at dt = t_c/50)."""
    a = trace(dem3d.Params(e_n=1.0, mu=0.0, g=0.0, contact_law=law, ledger=True),
              [0.01, 0.01, R + 1e-4], [0.1, 0, -0.3], [0, 0, 0])
    scale, residual = budget(a)
    assert all(a[name] == 0.0 for name in dem3d.api.LOSSES)
    assert abs(residual) < tolerance * scale
    assert a["kinetic_end"] == pytest.approx(a["kinetic_start"], rel=tolerance)


@pytest.mark.parametrize("law", ["linear", "hertz"])
def test_head_on_impact_loses_one_minus_e_squared_to_the_normal_dashpot(law):
    """A head-on impact without gravity: the normal dashpot takes (1 − e_eff²) of the kinetic energy
    (within 1e-3 of it), nothing else takes anything, and the residual is below 1e-3."""
    params = dem3d.Params(e_n=0.6, g=0.0, contact_law=law, ledger=True)
    a = trace(params, [0.01, 0.01, R + 1e-4], [0, 0, -0.3], [0, 0, 0])
    e = dem3d.effective_restitution(params)
    scale, residual = budget(a)
    assert a["loss_normal_dashpot"] == pytest.approx((1 - e**2) * a["kinetic_start"], rel=1e-3)
    assert a["loss_sliding"] == a["loss_tangential_dashpot"] == 0.0
    assert abs(residual) < 1e-3 * scale


def test_a_single_impact_balance_converges_as_dt_squared():
    """An oblique impact (sliding): the residual falls at least 3.5× per halving of dt."""
    residuals = []
    for f in (50, 100, 200):
        params = dem3d.Params(e_n=0.6, g=0.0, dt=5e-5 / f, ledger=True)
        a = trace(params, [0.01, 0.01, R + 1e-4], [0.3, 0, -0.3], [0, 0, 0])
        residuals.append(abs(budget(a)[1]) / budget(a)[0])
    assert residuals[0] < 1e-3
    assert residuals[0] / residuals[1] > 3.5


def test_rolling_to_rest_on_a_plane_goes_to_rolling_friction():
    """A ball rolling without slip on the base against μ_r stops; the rolling friction takes the whole
    launch energy (within 1e-6 of it) and the balance closes within 1e-6."""
    params = dem3d.Params(mu_roll=0.05, ledger=True)
    a = trace(params, [0.01, 0.01, R - 1e-9], [0.15, 0, 0], [0, 0.15 / R, 0], t_max=1.0)
    scale, residual = budget(a)
    assert a["kinetic_end"] < 1e-12 * scale
    assert a["loss_rolling_friction"] == pytest.approx(a["kinetic_start"], rel=1e-6)
    assert abs(residual) < 1e-6 * scale


@pytest.mark.parametrize("law, mu_roll", [("linear", 0.0), ("linear", 0.04), ("hertz", 0.0), ("hertz", 0.04)])
def test_balance_closes_on_a_random_bed(sand, law, mu_roll):
    """Balls launched onto a random bed at 2° (trapped, or escaping its 8 cm): the residual is below 1% of
    the launch energy plus gravity's work at dt = t_c/50 (the bound the README states); a trapped ball's
    channels hold more than 90% of that energy. (Per ball the run is chaotic, so convergence in dt is checked
    on a row of grains.) On this bed's draw the largest is 5.5e-3 (Hertz with rolling resistance), 3.7e-3 at
    t_c/100: the integrator's error, shrinking with dt."""
    params = dem3d.Params(e_n=0.3, t_c=1e-4, mu_roll=mu_roll, contact_law=law, t_hold=0.005, t_max=5.0,
                          ledger=True)
    ds = dem3d.run_batch(sand, 2 * R, 2.0, 0.2, 3, 5, params)
    assert np.all(ds.status.values != records.ERROR)
    scale, residual = budget(ds)
    assert float(np.max(np.abs(residual) / scale)) < 1e-2
    trapped = ds.status.values == records.TRAPPED
    channels = sum(ds[name] for name in dem3d.api.LOSSES)
    assert np.all((channels > 0.9 * scale).values[trapped])


def row_of_grains(r=0.25e-3, length=0.05):
    x = np.arange(0.0, length, 2 * r) + r
    return beds.make_bed(x, np.full(x.size, 0.005), np.full(x.size, r), length=length, width=0.01)


@pytest.mark.parametrize("mu_roll, order", [(0.0, 3.0), (0.04, 1.6)])
def test_the_residual_is_the_integrators_error(mu_roll, order):
    """A ball rolling down a row of grains (a regular, non-chaotic run), linear law: the residual falls
    by more than `order` per halving of dt: ~4× without rolling resistance, ~2× with it (the rolling and
    tangential springs grow with the half-step velocity: first order in energy)."""
    bed = row_of_grains()
    residuals = []
    for f in (50, 100, 200):
        params = dem3d.Params(e_n=0.3, t_c=1e-4, dt=1e-4 / f, mu_roll=mu_roll, ledger=True)
        pos, vel, omega = dem3d.launch_state(bed, 2 * R, 0.05, 0.005, params, 4.0)
        a = dem3d.trace(bed, 2 * R, 4.0, pos, vel, omega, params, t_max=0.1, sample_dt=1e-3).attrs
        scale, residual = budget(a)
        residuals.append(abs(residual) / scale)
    assert residuals[0] < 5e-3
    assert residuals[0] / residuals[1] > order and residuals[1] / residuals[2] > order


def test_the_ledger_leaves_the_trajectories_bit_for_bit(sand):
    """The ledger only books: with it off, on every ball, or on a sample (ledger_every = 2: balls 0 and
    2 of 4) every ball ends at exactly the same place and time; a sampled ball's ledger is, bit for
    bit, the one it keeps when every ball keeps it, and the others' is NaN."""
    def run(**ledger):
        return dem3d.run_batch(sand, 3e-3, 3.0, 0.15, 4, 9, dem3d.Params(e_n=0.3, mu_roll=0.04, t_c=1e-4,
                                                                         t_max=5.0, **ledger))
    off, every, sample = run(), run(ledger=True), run(ledger_every=2)
    for name in ("stop_distance", "stop_time", "status", "n_collisions"):
        np.testing.assert_array_equal(off[name].values, every[name].values)
        np.testing.assert_array_equal(off[name].values, sample[name].values)
    assert "loss_sliding" not in off and "loss_sliding" in every
    for name in dem3d.api.LEDGER:
        np.testing.assert_array_equal(sample[name].values[[0, 2]], every[name].values[[0, 2]])
        assert np.isnan(sample[name].values[[1, 3]]).all()


def test_flight_statistics_count_only_flights_over_a_grain_spacing():
    """An elastic ball bouncing along a bare base at 0.2 m/s downhill, 2 mm high: each bounce flies
    v_x · 2 sqrt(2 h / g) = 8.1 mm (≥ R, the threshold on a bed without grains); a ball rolling on the
    base flies never (its contact chatter does not count)."""
    h = 2e-3
    a = trace(dem3d.Params(e_n=1.0, mu=0.0, ledger=True), [0.01, 0.01, R - 1e-9],
              [0.2, 0, math.sqrt(2 * 9.81 * h)], [0, 0, 0], t_max=0.2)
    hop = 0.2 * 2 * math.sqrt(2 * h / 9.81)
    assert a["n_flights_long"] >= 4
    assert a["flight_length_mean"] * R == pytest.approx(hop, rel=0.05)     # in spacings: R here
    rolling = trace(dem3d.Params(ledger=True), [0.01, 0.01, R - 1e-9], [0.1, 0, 0], [0, 0.1 / R, 0], t_max=0.2)
    assert rolling["n_flights_long"] == 0


def test_grains_touched_per_length_on_a_row_of_grains():
    """A ball rolling slowly (3 cm/s, 3°) down a straight row of touching grains of radius r touches
    each grain once: 1/(2 r) grains per metre within 5%."""
    r = 0.25e-3
    bed = row_of_grains(r)
    params = dem3d.Params(e_n=0.3, t_c=1e-4, ledger=True)
    pos, vel, omega = dem3d.launch_state(bed, 2e-3, 0.03, 0.005, params, 3.0)    # in line with the row
    a = dem3d.trace(bed, 2e-3, 3.0, pos, vel, omega, params, t_max=0.15, sample_dt=1e-3).attrs
    assert a["grains_touched_per_length"] == pytest.approx(1 / (2 * r), rel=0.05)
