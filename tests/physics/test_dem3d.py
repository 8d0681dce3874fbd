"""dem3d against analytic answers: impacts, rolling, friction, energy, detachment, pocket escape.

Geometries are exact, built with beds.make_bed; the plane's frame has x downhill and z normal.
"""
import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from incline import beds, dem3d, records

R = 1.0e-3          # ball radius (D = 2 mm)
G = 9.81


def single_grain(r=0.5e-3, x=0.01, y=0.01, size=0.02):
    return beds.make_bed([x], [y], [r], length=size, width=size)


def empty_bed(length=0.5, width=0.02):
    return beds.make_bed([], [], [], length=length, width=width)


def head_on(params, speed, r=0.5e-3):
    """Rebound/impact speed of a ball dropped straight onto a grain's top, no gravity."""
    bed = single_grain(r)
    zc = float(bed.z[0])
    pos = [0.01, 0.01, zc + r + R + 2e-5]
    ds = dem3d.trace(bed, 2 * R, 0.0, pos, [0, 0, -speed], [0, 0, 0], params, t_max=2e-3,
                     sample_dt=1e-4, stop_rule=False)
    assert ds.attrs["status"] == records.TIMEOUT
    assert list(ds.collision_grain.values) == [0]
    return float(ds.vz[-1]) / speed, float(np.hypot(ds.vx[-1], ds.vy[-1]))


# --- normal impact ---------------------------------------------------------------------------------

def test_restitution_unclipped_is_e_n():
    """Unclipped linear dashpot (the default): a head-on impact rebounds at exactly e_n."""
    params = dem3d.Params(g=0.0)
    assert params.clip_normal is False
    for speed in (0.05, 0.4):
        e, lateral = head_on(params, speed)
        assert e == pytest.approx(0.6, rel=0.01)
        assert lateral < 1e-9 * speed


def test_restitution_clipped_is_larger():
    """Clipping F_n at zero with the same η ends the contact early: e = 0.632 for e_n = 0.6."""
    params = dem3d.Params(g=0.0, clip_normal=True)
    expected = dem3d.effective_restitution(params)
    assert expected == pytest.approx(0.6323, abs=2e-4)
    e, _ = head_on(params, 0.2)
    assert e == pytest.approx(expected, rel=0.01)


def test_restitution_hertz_independent_of_speed():
    """Hertz law with its δ^1/4 dashpot: e = e_n at speeds a factor 10 apart."""
    params = dem3d.Params(g=0.0, contact_law="hertz", e_n=0.6)
    for speed in (0.03, 0.3):
        e, _ = head_on(params, speed)
        assert e == pytest.approx(0.6, rel=0.01)


def test_overlap_beyond_five_percent_is_an_error():
    """A 10 m/s impact overlaps by ~v t_c/π ≈ 16% of R: status error with a reason, not data."""
    ds = dem3d.trace(single_grain(), 2 * R, 0.0, [0.01, 0.01, 0.5e-3 + 0.5e-3 + R + 1e-5],
                     [0, 0, -10.0], [0, 0, 0], dem3d.Params(g=0.0), t_max=1e-3, sample_dt=1e-4)
    assert ds.attrs["status"] == records.ERROR
    assert "overlap" in ds.attrs["error_reason"]


# --- rolling and sliding on the flat base ---------------------------------------------------------

def test_rolling_acceleration_on_empty_bed():
    """At θ = 2° with μ = 0.13 (tan θ < 7μ/2) a ball rolls without slipping at (5/7) g sin θ."""
    theta = 2.0
    params = dem3d.Params(mu=0.13)
    ds = dem3d.trace(empty_bed(), 2 * R, theta, [0.01, 0.01, R - 1e-9], [0, 0, 0], [0, 0, 0], params,
                     t_max=0.3, sample_dt=1e-3, stop_rule=False)
    t = ds.time.values
    sel = t > 0.05
    acc = np.polyfit(t[sel], ds.vx.values[sel], 1)[0]
    assert acc == pytest.approx(5 / 7 * G * math.sin(math.radians(theta)), rel=0.01)
    slip = ds.vx.values[sel] - R * ds.wy.values[sel]
    assert np.max(np.abs(slip)) < 1e-3 * np.max(ds.vx.values)


def test_sliding_turns_to_rolling():
    """Launched sliding (ω = 0) on a flat plane, a ball rolls from t = 2v0/(7μg) at v = 5/7 v0."""
    v0, mu = 0.1, 0.13
    params = dem3d.Params(mu=mu)
    ds = dem3d.trace(empty_bed(), 2 * R, 0.0, [0.01, 0.01, R - 1e-9], [v0, 0, 0], [0, 0, 0], params,
                     t_max=0.05, sample_dt=2e-5, stop_rule=False)
    slip = ds.vx.values - R * ds.wy.values
    t_roll = float(ds.time.values[np.argmax(slip <= 0.01 * v0)])
    # the slip falls linearly at (7/2) μ g: the 1% threshold is crossed at 0.99 t*
    assert t_roll / 0.99 == pytest.approx(2 * v0 / (7 * mu * G), rel=0.02)
    assert float(ds.vx[-1]) == pytest.approx(5 / 7 * v0, rel=0.01)


# --- energy -----------------------------------------------------------------------------------------

def test_energy_conserved_elastic_frictionless():
    """e_n = 1, μ = 0: on a random bed the mechanical energy drifts by < 1e-4 over many collisions."""
    bed = beds.generate(0.2, 0.006, 0.20e-3, 0.25e-3, 0.8, seed=3, height_jitter=0.05e-3)
    params = dem3d.Params(e_n=1.0, mu=0.0)
    top = bed.attrs["top_height"]
    pos = np.array([0.1, 0.003, top + R + 2e-3])
    vel = np.array([0.0, 0.1, 0.0])    # across the slope: the periodic strip keeps the ball on the bed
    ds = dem3d.trace(bed, 2 * R, 0.0, pos, vel, [0, 0, 0], params, t_max=1.5, sample_dt=2e-4,
                     stop_rule=False)
    assert ds.attrs["status"] == records.TIMEOUT
    n_coll = ds.sizes["collision"]
    assert np.sum(ds.collision_grain.values >= 0) > 40
    assert np.all(ds.collision_grain.values != -2), "the ball reached the sheet"
    m = 7850 * 4 / 3 * math.pi * R**3
    k = dem3d.contact_constants(params, m)[0]
    # elastic energy from the overlaps, recomputed here from the geometry (periodic in y)
    from scipy.spatial import cKDTree
    gr = bed.r.values
    W = bed.attrs["width"]
    box = [100.0, W, 100.0]     # periodic in y only, in effect
    grains = np.column_stack([bed.x.values, bed.y.values, bed.z.values])
    centre = np.column_stack([ds.x.values, np.mod(ds.y.values, W), ds.z.values])
    near = cKDTree(grains, boxsize=box).query_ball_point(centre, R + gr.max())
    delta = np.zeros((centre.shape[0], 1 + max(len(n) for n in near)))
    for i, idx in enumerate(near):
        d = grains[idx] - centre[i]
        d[:, 1] -= W * np.round(d[:, 1] / W)
        delta[i, :len(idx)] = np.clip(R + gr[idx] - np.sqrt(np.sum(d**2, axis=1)), 0, None)
    elastic = 0.5 * k * np.sum(delta**2, axis=1) + 0.5 * k * np.clip(R - ds.z.values, 0, None) ** 2
    v2 = ds.vx**2 + ds.vy**2 + ds.vz**2
    energy = 0.5 * m * v2.values + m * G * (ds.z.values - top - R) + elastic
    # between contacts the energy must come back; inside one, velocity Verlet's energy wobbles by
    # ~(π dt/t_c)²/8 ≈ 5e-4 and returns, which is no drift
    free = (delta.max(axis=1) == 0) & (ds.z.values > R)
    assert free.sum() > 1000
    drift = np.max(np.abs(energy[free] - energy[0])) / energy[0]
    assert drift < 1e-4, f"drift {drift:.2e} over {n_coll} collisions"
    wobble = np.max(np.abs(energy - energy[0])) / energy[0]
    assert wobble < 2e-3


# --- detachment from a sphere -----------------------------------------------------------------------

@pytest.mark.parametrize("mu, cos_expected", [(10.0, 10 / 17), (0.0, 2 / 3)])
def test_detachment_from_sphere_top(mu, cos_expected):
    """Rolling (μ = 10) off a fixed sphere detaches at arccos(10/17); sliding (μ = 0) at arccos(2/3)."""
    r = 1.0e-3
    bed = single_grain(r=r, size=0.03, x=0.015, y=0.015)
    params = dem3d.Params(mu=mu)
    pos = [0.015, 0.015, float(bed.z[0]) + r + R]
    ds = dem3d.trace(bed, 2 * R, 0.0, pos, [1e-3, 0, 0], [0, 1e-3 / R if mu else 0.0, 0], params,
                     t_max=0.2, sample_dt=2e-6, stop_rule=False)
    started = ds.flight_start.values > 0     # the ball was placed touching, not yet pressed in
    assert np.any(started)
    t_off = float(ds.flight_start.values[started][0])
    i = int(np.searchsorted(ds.time.values, t_off))
    dx = float(ds.x[i]) - 0.015
    dz = float(ds.z[i]) - float(bed.z[0])
    angle = math.degrees(math.atan2(dx, dz))
    assert angle == pytest.approx(math.degrees(math.acos(cos_expected)), abs=1.0)


# --- pocket escape ----------------------------------------------------------------------------------

def pocket(theta_deg, r=0.5e-3):
    """A ball resting on three touching grains, the downhill direction through one edge's midpoint."""
    cx, cy = 0.005, 0.005
    s3 = math.sqrt(3)
    gx = cx + np.array([r / s3, r / s3, -2 * r / s3])
    gy = cy + np.array([r, -r, 0.0])
    bed = beds.make_bed(gx, gy, [r, r, r], length=0.02, width=0.01)
    h = math.sqrt((R + r) ** 2 - 4 * r**2 / 3)
    ds = dem3d.trace(bed, 2 * R, theta_deg, [cx, cy, r + h], [0, 0, 0], [0, 0, 0], dem3d.Params(),
                     t_max=0.3, sample_dt=1e-3, stop_rule=False)
    return float(ds.x[-1]) - cx, math.degrees(math.atan((r / s3) / h))


def test_pocket_holds_below_and_releases_above_critical_angle():
    """tan θ_c = (r/√3)/sqrt((R+r)² − 4r²/3): at θ_c − 0.3° the ball stays, at θ_c + 0.3° it leaves."""
    _, theta_c = pocket(0.0)
    moved_below, _ = pocket(theta_c - 0.3)
    moved_above, _ = pocket(theta_c + 0.3)
    assert abs(moved_below) < 1e-6
    assert moved_above > R


# --- batches ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def small_bed():
    return beds.generate(0.03, 0.008, 0.20e-3, 0.25e-3, 0.8, seed=5, height_jitter=0.05e-3)


def test_run_batch_record(small_bed):
    """run_batch returns the per-ball record; balls launched at 5 cm/s on a 3 cm bed at 3° end somehow."""
    params = dem3d.Params(t_max=2.0)
    ds = dem3d.run_batch(small_bed, 2e-3, 3.0, 0.05, 4, 11, params)
    for name in ("stop_distance", "stop_time", "status", "n_collisions", "airborne_fraction",
                 "mean_speed", "error_reason"):
        assert name in ds
    assert ds.sizes["ball"] == 4
    assert set(np.unique(ds.status.values)) <= {records.TRAPPED, records.ESCAPED, records.TIMEOUT}
    assert np.all(ds.n_collisions.values > 0)
    assert np.all((ds.airborne_fraction >= 0) & (ds.airborne_fraction <= 1))
    esc = ds.status.values == records.ESCAPED
    assert np.all(ds.stop_distance.values[esc] >= small_bed.attrs["length"])


def test_a_batch_sorts_out_its_bed_once_not_once_per_ball(small_bed, monkeypatch):
    """bed_grid finds its cached grid by hashing the bed's grains, 18 MB on the 24 cm bed: a call per
    ball's launch was 0.6 s of a 100-ball job. A batch calls it a fixed number of times, whatever its
    size, and each ball starts where launch_state puts it."""
    from incline.dem3d import api
    calls = []
    real = api.bed_grid
    monkeypatch.setattr(api, "bed_grid", lambda bed: calls.append(bed) or real(bed))
    params = dem3d.Params(t_max=0.01)
    dem3d.run_batch(small_bed, 2e-3, 3.0, 0.05, 12, 11, params)
    assert len(calls) <= 2
    ys = np.linspace(0.0, small_bed.attrs["width"], 5, endpoint=False)
    batch = api._launch_arrays(small_bed, 2e-3, 3.0, 0.05, ys, params)
    for b, y in enumerate(ys):
        for launched, alone in zip(batch, dem3d.launch_state(small_bed, 2e-3, 0.05, y, params, 3.0), strict=True):
            np.testing.assert_array_equal(launched[b], alone)


def test_run_batch_deterministic_across_threads_and_chunks(small_bed):
    """The same seed gives bit-identical balls with 1 or 2 numba threads and any chunking."""
    import numba
    params = dem3d.Params(t_max=0.5)
    seed = np.random.SeedSequence(7, spawn_key=(1, 2))
    old = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        a = dem3d.run_batch(small_bed, 2e-3, 3.0, 0.05, 6, seed, params, chunk=1)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        calls = []
        b = dem3d.run_batch(small_bed, 2e-3, 3.0, 0.05, 6, seed, params,
                            progress=lambda done, total: calls.append((done, total)))
    finally:
        numba.set_num_threads(old)
    assert calls[-1] == (6, 6)
    for name in a.data_vars:
        np.testing.assert_array_equal(a[name].values, b[name].values)
    # and a trace of the first ball, from the same launch, ends where its batch record says
    pos, vel, omega = dem3d.launch_state(small_bed, 2e-3, 0.05, float(a.y_start[0]), params, 3.0)
    tr = dem3d.trace(small_bed, 2e-3, 3.0, pos, vel, omega, params, sample_dt=0.01)
    assert tr.attrs["stop_distance"] == float(a.stop_distance[0])
    assert tr.attrs["status"] == int(a.status[0])


@pytest.mark.slow
def test_run_batch_deterministic_in_fresh_processes(small_bed, tmp_path):
    """Two processes with NUMBA_NUM_THREADS 1 and 2 write identical bytes of stop distances."""
    small_bed.to_netcdf(tmp_path / "bed.nc")
    code = textwrap.dedent(f"""
        import sys, xarray as xr
        from incline import dem3d
        bed = xr.load_dataset(r"{tmp_path / 'bed.nc'}")
        ds = dem3d.run_batch(bed, 2e-3, 3.0, 0.05, 4, 99, dem3d.Params(t_max=0.3))
        sys.stdout.write(ds.stop_distance.values.tobytes().hex() + ds.stop_time.values.tobytes().hex())
    """)
    outs = []
    for threads in ("1", "2"):
        env = dict(__import__("os").environ, NUMBA_NUM_THREADS=threads)
        outs.append(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                                   check=True).stdout)
    assert outs[0] == outs[1] and outs[0]


# --- parameters -------------------------------------------------------------------------------------

@pytest.mark.parametrize("field, value", [("e_n", 0.0), ("e_n", 1.2), ("mu", -0.1), ("t_c", 0.0),
                                          ("dt", 3e-6), ("g", -1.0), ("contact_law", "spring"),
                                          ("plane_length", -1.0), ("clip_normal", "yes")])
def test_params_reject_bad_values_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        dem3d.Params(**{field: value})


def test_params_accept_dt_from_config_rounding():
    """dt = t_c × 0.02 rounds above t_c/50 in floating point; it is still the allowed step."""
    assert dem3d.Params(t_c=5e-5, dt=5e-5 * 0.02).time_step == 5e-5 * 0.02
    assert dem3d.Params(t_c=4e-5).time_step == pytest.approx(8e-7)


# --- flights, the sheet, traces -------------------------------------------------------------------

def test_ballistic_jumps_match_stepping(small_bed):
    """Jumping a flight's exact parabola gives the trajectory stepping gives, to rounding."""
    params = dem3d.Params()
    pos, vel, omega = dem3d.launch_state(small_bed, 2e-3, 0.15, 0.004, params, 3.0)
    runs = [dem3d.trace(small_bed, 2e-3, 3.0, pos, vel, omega, params, t_max=0.05, sample_dt=1e-4,
                        jumps=j) for j in (True, False)]
    jumped, stepped = runs
    assert jumped.attrs["n_jumps"] > 0 and stepped.attrs["n_jumps"] == 0
    n = min(5, jumped.sizes["collision"])
    assert n >= 3
    np.testing.assert_array_equal(jumped.collision_grain.values[:n], stepped.collision_grain.values[:n])
    np.testing.assert_allclose(jumped.collision_time.values[:n], stepped.collision_time.values[:n],
                               atol=1.5e-6)
    upto = jumped.time.values <= jumped.collision_time.values[n - 1]
    np.testing.assert_allclose(jumped.x.values[upto], stepped.x.values[upto], atol=1e-9)
    np.testing.assert_allclose(jumped.z.values[upto], stepped.z.values[upto], atol=1e-9)


def test_run_up_on_the_sheet_gives_launch_speed():
    """Rolling from rest down X_i of the smooth sheet reaches V_i = sqrt((10/7) g X_i sin θ) at its edge."""
    from incline import launch
    theta, Xi = 3.0, 0.01
    bed = beds.make_bed([0.01], [0.005], [0.25e-3], length=0.02, width=0.01)
    top = bed.attrs["top_height"]
    ds = dem3d.trace(bed, 2 * R, theta, [-Xi, 0.005, top + R - 1e-9], [0, 0, 0], [0, 0, 0],
                     dem3d.Params(), t_max=0.4, sample_dt=1e-4, stop_rule=False)
    i = int(np.argmax(ds.x.values >= 0.0))
    assert i > 0
    assert float(ds.vx[i]) == pytest.approx(launch.speed_from_runup(Xi, theta), rel=0.01)


def test_trace_record_and_small_bounces(small_bed):
    """A launched trace has its variables, collisions with grains, and a small-bounce time inside the run."""
    params = dem3d.Params(t_max=3.0)
    pos, vel, omega = dem3d.launch_state(small_bed, 2e-3, 0.2, 0.004, params, 2.0)
    ds = dem3d.trace(small_bed, 2e-3, 2.0, pos, vel, omega, params, sample_dt=1e-3)
    for name in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "collision_time", "collision_x",
                 "collision_grain"):
        assert name in ds and ds[name].attrs["units"]
    assert ds.sizes["collision"] > 5
    assert np.all(np.diff(ds.collision_time.values) >= 0)
    sbt = ds.attrs["small_bounce_time"]
    assert math.isnan(sbt) or 0.0 <= sbt <= float(ds.time[-1])
    big = ds.flight_length.values >= R
    if big.any() and not math.isnan(sbt):
        assert np.all(ds.flight_length.values[ds.flight_start.values >= sbt] < R)
