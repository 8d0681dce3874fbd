"""dem3d's rolling resistance (EPSD, Ai et al. 2011) against analytic answers, and today's physics unchanged.

On a plane a ball rolling without slip against a rolling torque capped at μ_r · lever · F_n decelerates
at (5/7) g (μ_r (lever/R) cos θ − sin θ), and it is held at rest iff tan θ ≤ μ_r lever/R. A plane has an
infinite radius, so its reduced radius R r/(R + r) is R: both lever conventions give lever = R there.
"""
import math
from pathlib import Path

import numpy as np
import pytest

from incline import beds, dem3d, records

G = 9.81
MU_ROLL = 0.05
REFERENCE = Path(__file__).parents[1] / "data" / "dem3d" / "reference.npz"


def empty_bed():
    return beds.make_bed([], [], [], length=10.0, width=0.02)


def resting_height(params, D, theta):
    """Centre height of a ball at rest on the base: R less the static overlap under its weight."""
    R = D / 2
    m = params.density * 4 / 3 * math.pi * R**3
    k = dem3d.contact_constants(params, m)[0]
    return R - m * G * math.cos(math.radians(theta)) / k


def roll(params, D, theta, v0, t_max, sample_dt=1e-3):
    """A ball launched rolling without slip at v0 downhill on the bare base."""
    R = D / 2
    return dem3d.trace(empty_bed(), D, theta, [0.01, 0.01, resting_height(params, D, theta)], [v0, 0, 0],
                       [0, v0 / R, 0], params, t_max=t_max, sample_dt=sample_dt, stop_rule=False)


@pytest.mark.parametrize("spring", ["ai2011", "epsd2"])
@pytest.mark.parametrize("lever", ["ball", "reduced"])
@pytest.mark.parametrize("theta", [0.0, 1.5])
def test_rolling_deceleration_on_the_base(lever, theta, spring):
    """Rolling at full mobilisation: dv/dt = -(5/7) g (μ_r cos θ − sin θ) within 1%, whatever the
    rolling spring's stiffness (the cap, not k_r, sets the torque)."""
    params = dem3d.Params(mu_roll=MU_ROLL, roll_lever=lever, roll_spring=spring)
    ds = roll(params, 2e-3, theta, 0.2, t_max=0.3)
    t = ds.time.values
    sel = (t > 0.02) & (t < 0.25)
    acc = np.polyfit(t[sel], ds.vx.values[sel], 1)[0]
    th = math.radians(theta)
    expected = -5 / 7 * G * (MU_ROLL * math.cos(th) - math.sin(th))
    assert acc == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("spring", ["ai2011", "epsd2"])
@pytest.mark.parametrize("D", [2e-3, 10.3e-3])
def test_static_hold_below_and_release_above_the_rolling_angle(D, spring):
    """At rest on the base: held at atan(μ_r) − 0.2° (creep < 1 µm in 1 s), rolls away at + 0.2°."""
    critical = math.degrees(math.atan(MU_ROLL))
    params = dem3d.Params(mu_roll=MU_ROLL, roll_spring=spring)
    moved = {}
    for offset in (-0.2, 0.2):
        theta = critical + offset
        ds = dem3d.trace(empty_bed(), D, theta, [0.01, 0.01, resting_height(params, D, theta)], [0, 0, 0],
                         [0, 0, 0], params, t_max=1.0, sample_dt=1e-3, stop_rule=False)
        moved[offset] = float(ds.x[-1] - ds.x[0])
    assert abs(moved[-0.2]) < 1e-6
    # released, it rolls at (5/7) g (sin θ − μ_r cos θ): 12 mm in 1 s
    assert moved[0.2] > 5e-3


def test_no_chatter_at_rest():
    """Held on a slope, the ball's spin settles: |ω| < 1e-9 s⁻¹ and |v| < 1e-9 m/s after 0.5 s."""
    params = dem3d.Params(mu_roll=MU_ROLL)
    theta = 2.0
    ds = dem3d.trace(empty_bed(), 4e-3, theta, [0.01, 0.01, resting_height(params, 4e-3, theta)], [0, 0, 0],
                     [0, 0, 0], params, t_max=1.0, sample_dt=1e-3, stop_rule=False)
    late = ds.time.values > 0.5
    spin = np.sqrt(ds.wx**2 + ds.wy**2 + ds.wz**2).values[late]
    speed = np.sqrt(ds.vx**2 + ds.vy**2 + ds.vz**2).values[late]
    assert spin.max() < 1e-9
    assert speed.max() < 1e-9


@pytest.mark.parametrize("theta", [0.0, 1.5])
def test_rolling_work_is_the_energy_lost(theta):
    """A ball rolled to rest on the base: the ledger's rolling channels hold the energy lost within 1e-3."""
    D, v0 = 2e-3, 0.15
    R = D / 2
    params = dem3d.Params(mu_roll=MU_ROLL, ledger=True)
    ds = roll(params, D, theta, v0, t_max=1.0)
    m = params.density * 4 / 3 * math.pi * R**3
    inertia = 0.4 * m * R**2
    th = math.radians(theta)

    def energy(i):
        v2 = float(ds.vx[i] ** 2 + ds.vy[i] ** 2 + ds.vz[i] ** 2)
        w2 = float(ds.wx[i] ** 2 + ds.wy[i] ** 2 + ds.wz[i] ** 2)
        height = -float(ds.x[i]) * math.sin(th) + float(ds.z[i]) * math.cos(th)
        return 0.5 * m * v2 + 0.5 * inertia * w2 + m * G * height

    assert float(ds.vx[-1]) == pytest.approx(0.0, abs=1e-6), "the ball must have come to rest"
    lost = energy(0) - energy(-1)
    rolling = ds.attrs["loss_rolling_friction"] + ds.attrs["loss_rolling_dashpot"]
    assert rolling == pytest.approx(lost, rel=1e-3)


def test_reduced_lever_holds_less_than_the_ball_lever():
    """On grains the reduced lever R r/(R + r) is shorter than R: the same μ_r stops a ball later."""
    bed = beds.generate(0.3, 0.01, 0.20e-3, 0.25e-3, 0.8, seed=3)
    distance = {}
    for lever in ("ball", "reduced"):
        params = dem3d.Params(mu_roll=0.04, roll_lever=lever, t_max=3.0)
        ds = dem3d.run_batch(bed, 10.3e-3, 1.0, 0.15, 4, 5, params)
        assert np.all(ds.status.values != records.ERROR)
        distance[lever] = float(np.mean(ds.stop_distance.values))
    assert distance["ball"] < 0.5 * distance["reduced"]


def test_rolling_spring_conventions():
    """epsd2 (LIGGGHTS) sets k_r = k_t lever² = 2/7 k lever² with no dashpot: 1/(7.875 μ_r²) times Ai et al.'s
    2.25 μ_r² lever² k (79× at μ_r 0.04); roll_stiffness scales either."""
    m, R, k = 3.3e-5, 1e-3, 100.0
    ai = dem3d.rolling_constants(dem3d.Params(mu_roll=0.04), m, R, k)
    epsd2 = dem3d.rolling_constants(dem3d.Params(mu_roll=0.04, roll_spring="epsd2"), m, R, k)
    assert epsd2 == (pytest.approx(2 / 7 * k, rel=1e-15), 0.0)
    assert epsd2[0] / ai[0] == pytest.approx(1 / (7.875 * 0.04**2), rel=1e-12)
    scaled = dem3d.rolling_constants(dem3d.Params(mu_roll=0.04, roll_stiffness=4.0), m, R, k)
    assert scaled[0] == pytest.approx(4 * ai[0], rel=1e-15)
    assert scaled[1] == pytest.approx(2 * ai[1], rel=1e-15)    # c_r ∝ sqrt(k_r): the same damping ratio


def test_params_reject_bad_rolling_fields():
    with pytest.raises(ValueError, match="roll_lever"):
        dem3d.Params(roll_lever="contact")
    with pytest.raises(ValueError, match="mu_roll"):
        dem3d.Params(mu_roll=-0.01)
    with pytest.raises(ValueError, match="roll_spring"):
        dem3d.Params(roll_spring="epsd3")
    with pytest.raises(ValueError, match="roll_stiffness"):
        dem3d.Params(roll_stiffness=0.0)


def test_rolling_off_reproduces_the_reference_bit_for_bit():
    """mu_roll = 0 (the default) and today's kernel give exactly the trajectories of commit 6b10fd5."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_reference", REFERENCE.with_name("make_reference.py"))
    maker = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(maker)
    expected = np.load(REFERENCE)
    got = maker.run_cases()
    assert sorted(got) == sorted(expected.files)
    for key in expected.files:
        np.testing.assert_array_equal(got[key], expected[key], err_msg=key)


def test_static_hold_stops_early_at_the_same_place():
    """The static hold ends a trapped ball's run early but leaves where and whether it stopped unchanged:
    per ball the same fate, stop distances within 1 µm, and fewer steps."""
    bed = beds.generate(0.3, 0.01, 0.20e-3, 0.25e-3, 0.8, seed=3)
    runs = {}
    for t_hold in (0.0, 0.005):
        params = dem3d.Params(mu_roll=0.04, t_rest=0.1, t_hold=t_hold, t_max=5.0)
        runs[t_hold] = dem3d.run_batch(bed, 4e-3, 2.0, 0.12, 8, 7, params, diagnostics=True)
    full, quick = runs[0.0], runs[0.005]
    np.testing.assert_array_equal(quick.status.values, full.status.values)
    assert np.all(full.status.values == records.TRAPPED)
    np.testing.assert_allclose(quick.stop_distance.values, full.stop_distance.values, rtol=0, atol=1e-6)
    assert quick.n_steps.sum() < full.n_steps.sum()
