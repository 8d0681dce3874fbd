"""dem3d from the states a division can meet at exactly zero: touching at rest, zero speed, zero gap,
a grain exactly under the centre, grazing. Each must give a finite, sensible result, never a crash
(a division by zero raises ZeroDivisionError under numba's default error model, in the flight's and
the list's functions; run_ball's "numpy" model gives inf or NaN, which its failure check reports as
an error: either way a case here fails).

A deterministic grid of exact geometries plus a seeded random sample of exact contacts (hypothesis is
not among the pinned packages).
"""
import math

import numpy as np
import pytest

from incline import beds, dem3d, records

R = 1e-3
r = 0.25e-3
G = 9.81


def empty_bed():
    return beds.make_bed([], [], [], length=0.1, width=0.02)


def one_grain():
    return beds.make_bed([0.01], [0.01], [r], length=0.1, width=0.02)


def pocket():
    """Three touching grains at the corners of a triangle around (0.01, 0.01)."""
    s3 = math.sqrt(3)
    gx = 0.01 + np.array([r / s3, r / s3, -2 * r / s3]) * 2
    gy = 0.01 + np.array([r, -r, 0.0]) * 2
    return beds.make_bed(gx, gy, [r] * 3, length=0.1, width=0.02)


def finite(ds):
    state = np.concatenate([ds[v].values for v in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")])
    return bool(np.all(np.isfinite(state))) and ds.attrs["status"] != records.ERROR


def run(bed, pos, vel=(0, 0, 0), omega=(0, 0, 0), theta=0.0, t_max=0.3, **options):
    params = dem3d.Params(ledger=True, **options)
    return dem3d.trace(bed, 2 * R, theta, pos, vel, omega, params, t_max=t_max, sample_dt=1e-3)


def energy_rises(ds, params_theta=0.0):
    """Kinetic + potential energy per mass at the samples never rises by more than 1e-9 J/kg."""
    th = math.radians(params_theta)
    v2 = ds.vx**2 + ds.vy**2 + ds.vz**2
    w2 = ds.wx**2 + ds.wy**2 + ds.wz**2
    e = 0.5 * v2 + 0.2 * R**2 * w2 + G * (ds.z * math.cos(th) - ds.x * math.sin(th))
    return float(np.max(np.diff(e.values), initial=0.0)) > 1e-9


@pytest.mark.parametrize("law", ["linear", "hertz"])
@pytest.mark.parametrize("mu_roll", [0.0, 0.05])
def test_exactly_touching_the_base_at_rest(law, mu_roll):
    """Centre at exactly R above the base, no velocity (the state that divided 0/0): it settles where it
    is, trapped within 1e-9 m of its place."""
    ds = run(empty_bed(), [0.01, 0.01, R], contact_law=law, mu_roll=mu_roll)
    assert finite(ds)
    assert ds.attrs["status"] == records.TRAPPED
    assert abs(float(ds.x[-1]) - 0.01) < 1e-9 and abs(float(ds.y[-1]) - 0.01) < 1e-9


@pytest.mark.parametrize("theta", [0.0, 1.0])
def test_exactly_touching_a_grain_under_the_centre(theta):
    """The ball's centre exactly above a grain's, surfaces touching, at rest: at θ = 0 it is balanced
    (it stays, or rolls off if rounding tips it: either way finite, energy never rising); tilted, it
    rolls off and comes to rest on the base."""
    ds = run(one_grain(), [0.01, 0.01, 2 * r + R], theta=theta, t_max=1.0)
    assert finite(ds)
    assert not energy_rises(ds, theta)
    if theta > 0:
        assert float(ds.x[-1]) > 0.01


def test_exactly_touching_three_grains_of_a_pocket():
    """Dropped from exactly touching height into a pocket (a zero gap to each grain): finite, at rest in it."""
    bed = pocket()
    d = math.dist((bed.x.values[0], bed.y.values[0]), (0.01, 0.01))
    z = r + math.sqrt((R + r) ** 2 - d * d)
    ds = run(bed, [0.01, 0.01, z])
    assert finite(ds)
    assert ds.attrs["status"] == records.TRAPPED
    assert abs(float(ds.x[-1]) - 0.01) < 1e-6


@pytest.mark.parametrize("speed", [1e-9, 0.05, 0.3])
def test_grazing_a_grain_top(speed):
    """Moving level at the exact height where its surface grazes a grain's top, on a line through the
    grain's centre: finite, the energy never rising."""
    ds = run(one_grain(), [0.005, 0.01, 2 * r + R], vel=[speed, 0, 0], theta=0.0, g=0.0, t_max=0.2)
    assert finite(ds)
    assert not energy_rises(ds)


def test_zero_launch_speed_from_the_sheet_edge():
    """V_i = 0 at the sheet's edge: the ball sits on the edge, finite, and is trapped or rolls off."""
    bed = one_grain()
    params = dem3d.Params(t_max=2.0, ledger=True)
    ds = dem3d.run_batch(bed, 2 * R, 0.0, 0.0, 3, 1, params)
    assert np.all(np.isfinite(ds.stop_distance.values))
    assert np.all(ds.status.values == records.TRAPPED)
    for name in dem3d.api.LEDGER:
        assert np.all(np.isfinite(ds[name].values)), name


def test_exactly_at_the_sheet_edge_at_rest():
    """At rest with the centre exactly above the sheet's edge line (x = 0): finite at θ = 0 and 2°."""
    for theta in (0.0, 2.0):
        ds = run(empty_bed(), [0.0, 0.01, R], theta=theta, t_max=0.5)
        assert finite(ds)


def test_random_exact_contacts():
    """40 seeded placements exactly touching a random grain of a random bed (and overlapping no other),
    at random small speeds (some exactly 0) and slopes: all finite, no error."""
    rng = np.random.default_rng(17)
    bed = beds.generate(0.03, 0.01, 0.20e-3, 0.25e-3, 0.8, seed=5)
    grains = np.stack([bed[v].values for v in ("x", "y", "z")], axis=1)
    placed = 0
    while placed < 40:
        g = int(rng.integers(bed.sizes["grain"]))
        polar = rng.uniform(0, 0.5)
        azimuth = rng.uniform(0, 2 * math.pi)
        n = np.array([math.sin(polar) * math.cos(azimuth), math.sin(polar) * math.sin(azimuth), math.cos(polar)])
        pos = grains[g] + (R + float(bed.r.values[g])) * n
        offset = grains - pos
        width = bed.attrs["width"]
        offset[:, 1] = (offset[:, 1] + width / 2) % width - width / 2     # the strip is periodic in y
        clear = np.linalg.norm(offset, axis=1) >= R + bed.r.values
        clear[g] = True
        if not clear.all() or pos[2] < R:
            continue    # not a legal state: inside another grain
        placed += 1
        speed = float(rng.choice([0.0, 1e-12, rng.uniform(0, 0.2)]))
        vel = speed * np.array([1.0, 0.0, 0.0])
        theta = float(rng.choice([0.0, rng.uniform(0, 6)]))
        ds = dem3d.trace(bed, 2 * R, theta, pos, vel, [0, 0, 0], dem3d.Params(ledger=True), t_max=0.2,
                         sample_dt=1e-3)
        assert finite(ds), (g, polar, azimuth, speed, theta, ds.attrs["error_reason"])


@pytest.mark.parametrize("n_grains, overflows", [(14, False), (15, False), (16, True), (17, True)])
def test_more_contacts_than_the_kernel_holds_is_an_error(n_grains, overflows):
    """A ball resting on a ring of n small grains, all touching it at once: up to MAXC - 1 (15) contacts
    run; MAXC or more is the error that names the limit, never a write past the contact arrays."""
    rg, ring = 0.1e-3, 0.6e-3            # grains of radius 0.1 mm on a ring of radius 0.6 mm
    phi = 2 * np.pi * np.arange(n_grains) / n_grains
    bed = beds.make_bed(0.01 + ring * np.cos(phi), 0.01 + ring * np.sin(phi), [rg] * n_grains,
                        length=0.1, width=0.02)
    z = rg + math.sqrt((R + rg) ** 2 - ring**2) - 1e-6    # 1 µm into every grain, above the base
    ds = dem3d.trace(bed, 2 * R, 0.0, [0.01, 0.01, z], [0, 0, 0], [0, 0, 0], t_max=1e-3, sample_dt=1e-4)
    if overflows:
        assert ds.attrs["status"] == records.ERROR
        assert "16 or more simultaneous contacts" in ds.attrs["error_reason"]
    else:
        assert ds.attrs["status"] != records.ERROR, ds.attrs["error_reason"]
