"""Physics of the 2D stochastic model (incline.bds2d): analytic answers, each with its tolerance."""
import math

import numba
import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from incline import bds2d, records
from incline.bds2d import contact, flight

G = 9.81
R = 1.0e-3          # D = 2 mm
SAND = bds2d.Line(r_min=0.20e-3, r_max=0.25e-3, fraction=0.8, length=0.05)


def _grain_top(line, k, R=R):
    x, r = line.realise(None)
    return x[k], r[k], r[k] + R + r[k]


def test_normal_impact_restitution():
    """A disk dropped from rest onto a grain's top (θ = 0) rebounds at e_n times its impact speed."""
    line = bds2d.RegularLine(r=0.25e-3, gap=0.1e-3, length=0.02)
    xk, rk, ztop = _grain_top(line, 3)
    h = 0.3e-3
    p = bds2d.Params(e_n=0.6, mu=0.13, v_contact=0.0)
    ds = bds2d.trace(line, 2 * R, 0.0, 0.0, p, start=(xk, ztop + h, 0.0, 0.0), max_records=3)
    v_in = math.sqrt(2 * G * h)
    assert int(ds.collision_grain[0]) == 3
    assert float(ds.collision_x[0]) == pytest.approx(xk, abs=1e-15)
    assert float(ds.vz[0]) / v_in == pytest.approx(0.6, rel=1e-9)
    assert abs(float(ds.vx[0])) < 1e-12


def test_oblique_impact_normal_and_friction():
    """Oblique impact: the normal speed scales by e_n; the tangential one loses μ(1+e_n)|v_n| (1e-9)."""
    line = bds2d.RegularLine(r=0.25e-3, gap=0.1e-3, length=0.02)
    xk, rk, ztop = _grain_top(line, 3)
    rho = R + rk
    psi = math.radians(8.0)                       # hit 8° past the top, so the contact is well inside the arc
    cx, cz = xk, rk
    n = np.array([math.sin(psi), math.cos(psi)])
    tng = np.array([math.cos(psi), -math.sin(psi)])
    v_hit = -0.05 * n + 0.2 * tng                 # impact velocity at the contact
    tau = 1e-3                                    # launch it tau earlier on the parabola (θ = 0)
    a = np.array([0.0, -G])
    p_hit = np.array([cx, cz]) + rho * n
    v0 = v_hit - a * tau
    p0 = p_hit - v0 * tau - 0.5 * a * tau**2
    for mu in (0.0, 0.13):
        p = bds2d.Params(e_n=0.6, mu=mu, v_contact=0.0)
        ds = bds2d.trace(line, 2 * R, 0.0, 0.0, p, start=(*p0, *v0), max_records=3)
        assert float(ds.collision_time[0]) == pytest.approx(tau, rel=1e-9)
        v_out = np.array([float(ds.vx[0]), float(ds.vz[0])])
        assert v_out @ n == pytest.approx(0.6 * 0.05, rel=1e-9)
        assert v_out @ tng == pytest.approx(0.2 - mu * 1.6 * 0.05, rel=1e-9)


@pytest.mark.parametrize("theta_deg", [0.0, 4.0])
def test_arc_detaches_at_arccos_two_thirds(theta_deg):
    """From (almost) rest at the top, the disk leaves its grain where cos φ = 2/3, φ from the vertical.

    The exact detachment of a push ψ̇0 at the top is cos φ = (ρψ̇0² + 2g)/(3g) (1e-12), ≈ 2/3 (1e-6);
    the elliptic-integral time to it matches an ODE integration of ψ̈ = g sin φ / ρ (1e-7).
    """
    line = bds2d.RegularLine(r=0.25e-3, gap=6e-3, length=0.05)   # isolated grains on the base
    xk, rk, _ = _grain_top(line, 2)
    rho = R + rk
    th = math.radians(theta_deg)
    v0 = 1e-4
    # the gravity top: ψ = -θ; start touching there, moving along the tangent
    p0 = (xk - rho * math.sin(th), rk + rho * math.cos(th), v0 * math.cos(th), v0 * math.sin(th))
    ds = bds2d.trace(line, 2 * R, theta_deg, 0.0, bds2d.Params(), start=p0, max_records=10)
    mode = ds["mode"].values
    i = int(np.nonzero(mode == 0)[0][0])          # first event after which it flies: the detachment
    assert mode[i - 1] == 1
    dx, dz = float(ds.x[i]) - xk, float(ds.z[i]) - rk
    cos_phi = (dz * math.cos(th) - dx * math.sin(th)) / rho
    assert cos_phi == pytest.approx((v0**2 / rho + 2 * G) / (3 * G), abs=1e-12)
    assert cos_phi == pytest.approx(2.0 / 3.0, abs=1e-6)
    phi_d = math.acos(cos_phi)
    sol = solve_ivp(lambda t, y: [y[1], G * math.sin(y[0]) / rho], (0, 1.0), [0.0, v0 / rho],
                    events=lambda t, y: y[0] - phi_d, rtol=1e-12, atol=1e-15, method="DOP853")
    assert float(ds.time[i]) == pytest.approx(sol.t_events[0][0], rel=1e-7)


@pytest.mark.parametrize("c", [0.5, 0.01, -0.05, -0.2])
def test_arc_time_closed_form(c):
    """The arc's closed-form time (Carlson R_F) equals the quadrature of dφ / sqrt(C + 2B sin²(φ/2)) (1e-10),
    over the top (C > 0) and from a turning point (C < 0)."""
    B = 2 * G / 1.2e-3
    C = c * 2 * B

    def w2(f):
        return C + 2 * B * math.sin(f / 2) ** 2

    if C < 0:
        phi0 = 2 * math.asin(math.sqrt(-c))
        phi1 = phi0 + 0.3
        # φ = φ0 + s² removes the turning point's 1/sqrt singularity
        exact, _ = quad(lambda s: 2 * s / math.sqrt(w2(phi0 + s * s)) if s > 0 else
                        2 / math.sqrt(B * math.sin(phi0) / 1.0), 0, math.sqrt(0.3), epsabs=0, epsrel=1e-13,
                        limit=200)
    else:
        phi0, phi1 = -0.4, 0.5
        exact, _ = quad(lambda f: 1 / math.sqrt(w2(f)), phi0, phi1, epsabs=0, epsrel=1e-13, limit=200)
    assert contact._arc_time(phi0, phi1, C, B) == pytest.approx(exact, rel=1e-10)
    assert contact._arc_time(phi1, phi0, C, B) == pytest.approx(exact, rel=1e-10)


def test_first_root_never_misses_a_graze():
    """Random quartics with shallow dips: the root finder returns the first crossing a fine scan sees.

    Tolerance: the scan's step (5e-6 of the interval); 1e-9 against the exact root (near-double roots are
    ill-conditioned: a relative error ε in p moves them by ~sqrt(ε)).
    """
    rng = np.random.default_rng(3)
    n_checked = 0
    for _ in range(150):
        roots = np.sort(rng.uniform(0.05, 1.0, 2))
        dip = rng.uniform(1e-6, 1e-2)
        # p = (t - r1)(t - r2)((t - c)^2 + dip): positive at 0, a shallow double crossing
        c = rng.uniform(0, 1)
        P = np.polynomial.polynomial.polyfromroots(roots)
        P = np.polynomial.polynomial.polymul(P, [c * c + dip, -2 * c, 1.0])
        t = np.linspace(0, 1, 200_001)
        v = np.polynomial.polynomial.polyval(t, P)
        first = t[np.argmax(v <= 0)] if (v <= 0).any() else -1.0
        got = flight._first_root(*P, 0.0, 1.0)
        if first < 0:
            assert got == -1.0
        else:
            n_checked += 1
            assert got == pytest.approx(roots[0], abs=1e-9)
            assert abs(got - first) <= 5.1e-6
    assert n_checked > 100


def _energy_residual(ds):
    w = ds.attrs["gravitational_work"]
    dke = ds.attrs["kinetic_energy_1"] - ds.attrs["kinetic_energy_0"]
    scale = max(abs(w), ds.attrs["kinetic_energy_0"], ds.attrs["dissipated_energy"])
    return abs(w - dke - ds.attrs["dissipated_energy"]) / scale


@pytest.mark.parametrize("theta_deg,V_i", [(3.0, 0.05), (8.0, 0.2), (14.0, 0.3)])
def test_energy_bookkeeping(theta_deg, V_i):
    """Work of gravity = ΔKE + dissipated energy over whole runs (relative 1e-9)."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.1)
    for ball in range(4):
        ds = bds2d.trace(line, 2 * R, theta_deg, V_i, seed=11, ball=ball)
        assert ds.attrs["status"] in (records.TRAPPED, records.ESCAPED)
        assert ds.attrs["n_collisions"] > 3
        assert _energy_residual(ds) < 1e-9


def test_energy_bookkeeping_batch():
    """Over batches, trapped disks end at rest: work of gravity = dissipated - KE_0 (relative 1e-9)."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.2)
    V_i = 0.05
    for theta in (4.0, 10.0):
        ds = bds2d.run_batch(line, 2 * R, theta, V_i, 40, 2)
        tr = ds.status.values == records.TRAPPED
        assert tr.sum() > 20
        w = ds.gravitational_work.values[tr]
        resid = np.abs(w - (ds.dissipated_energy.values[tr] - 0.5 * V_i**2))
        assert (resid < 1e-9 * np.maximum(np.abs(w), 0.5 * V_i**2)).all()


def test_elastic_frictionless_conserves_energy():
    """With e_n = 1, μ = 0 and no contact cut-off nothing is dissipated: work = ΔKE (1e-9)."""
    p = bds2d.Params(e_n=1.0, mu=0.0, v_contact=0.0)
    ds = bds2d.trace(bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.03), 2 * R, 5.0, 0.05, p, seed=4)
    assert ds.attrs["status"] == records.ESCAPED
    assert ds.attrs["dissipated_energy"] < 1e-12 * ds.attrs["gravitational_work"]
    assert _energy_residual(ds) < 1e-9


def _valley_angle(line):
    pitch = 2 * line.r + line.gap
    return math.degrees(math.asin(0.5 * pitch / (R + line.r)))


@pytest.mark.parametrize("gap", [0.05e-3, 0.15e-3])
def test_regular_line_valley_test(gap):
    """Equal disks, equal gaps: a disk at rest in a valley stays iff θ < β = asin(pitch / 2(R + r)).

    Checked 0.05° either side of β; the trapped disk rests at the valley's centre (1e-12 m).
    """
    line = bds2d.RegularLine(r=0.25e-3, gap=gap, length=0.02)
    beta = _valley_angle(line)
    x, r = line.realise(None)
    k = 5
    xv = 0.5 * (x[k] + x[k + 1])
    zv = r[k] + math.sqrt((R + r[k]) ** 2 - (0.5 * (x[k + 1] - x[k])) ** 2)
    below = bds2d.trace(line, 2 * R, beta - 0.05, 0.0, start=(xv, zv, 0.0, 0.0))
    above = bds2d.trace(line, 2 * R, beta + 0.05, 0.0, start=(xv, zv, 0.0, 0.0))
    assert below.attrs["status"] == records.TRAPPED
    assert below.attrs["stop_distance"] == pytest.approx(xv, abs=1e-12)
    assert above.attrs["status"] == records.ESCAPED


def test_regular_line_launched_balls():
    """Launched from the sheet on a regular line: above β no valley holds, every disk escapes; at low θ
    (1°, 2°) it stops at the centre of a valley (1e-12 m). Between, a launched disk may keep running
    below β (frictionless sliding loses energy only at the kinks), so only the static test is exact."""
    line = bds2d.RegularLine(r=0.25e-3, gap=0.1e-3, length=0.03)
    beta = _valley_angle(line)
    pitch = 2 * line.r + line.gap
    for theta in (1.0, 2.0):
        ds = bds2d.run_batch(line, 2 * R, theta, 0.02, 2, 0)
        assert (ds.status.values == records.TRAPPED).all()
        k = (ds.stop_distance.values - line.gap - line.r) / pitch - 0.5
        np.testing.assert_allclose(k, np.round(k), atol=1e-12 / pitch)
    for V_i in (0.0, 0.02, 0.2):
        ds = bds2d.run_batch(line, 2 * R, beta + 0.3, V_i, 1, 0)
        assert (ds.status.values == records.ESCAPED).all()


@pytest.mark.slow
def test_trapped_fraction_falls_with_theta():
    """On the sand line (D = 2 mm) the trapped fraction within 10 cm falls from ~1 to well below (±0.1)."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.10)
    thetas = [6.0, 9.0, 11.0, 13.0]
    frac = [float((bds2d.run_batch(line, 2 * R, th, 0.05, 120, 7).status == records.TRAPPED).mean())
            for th in thetas]
    assert frac[0] > 0.95
    assert frac[-1] < frac[0] - 0.3
    assert all(b <= a + 0.1 for a, b in zip(frac, frac[1:], strict=False)), frac


def test_same_seed_same_output_across_chunks_and_threads():
    """Bit-identical records for the same seed, whatever the chunking or thread count; trace agrees."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.05)
    a = bds2d.run_batch(line, 2 * R, 6.0, 0.05, 24, np.random.SeedSequence(5, spawn_key=(1, 2)))
    b = bds2d.run_batch(line, 2 * R, 6.0, 0.05, 24, np.random.SeedSequence(5, spawn_key=(1, 2)), chunk=5)
    n0 = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        c = bds2d.run_batch(line, 2 * R, 6.0, 0.05, 24, np.random.SeedSequence(5, spawn_key=(1, 2)))
    finally:
        numba.set_num_threads(n0)
    for other in (b, c):
        for v in ("stop_distance", "stop_time", "status", "n_collisions", "airborne_fraction", "n_events"):
            np.testing.assert_array_equal(a[v].values, other[v].values)
    d = bds2d.run_batch(line, 2 * R, 6.0, 0.05, 24, np.random.SeedSequence(6, spawn_key=(1, 2)))
    assert not np.array_equal(a.stop_distance.values, d.stop_distance.values)
    tr = bds2d.trace(line, 2 * R, 6.0, 0.05, seed=np.random.SeedSequence(5, spawn_key=(1, 2)), ball=7)
    assert tr.attrs["stop_distance"] == float(a.stop_distance[7])
    assert tr.attrs["n_collisions"] == int(a.n_collisions[7])


def test_shared_line_mode():
    """One line per batch: balls start at different offsets of the same line, reproducibly."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.03)
    p = bds2d.Params(line_per_ball=False)
    a = bds2d.run_batch(line, 2 * R, 5.0, 0.05, 8, 3, p)
    b = bds2d.run_batch(line, 2 * R, 5.0, 0.05, 8, 3, p, chunk=3)
    np.testing.assert_array_equal(a.stop_distance.values, b.stop_distance.values)
    off = a.line_offset.values
    assert np.unique(off).size == 8 and (off >= 0).all() and (off < line.length).all()
    assert (a.status.values != records.ERROR).all()


def test_line_coverage_and_radii():
    """Realised lines: radii within [r_min, r_max], no overlaps, coverage = fraction per 32-grain block (1e-12)."""
    line = bds2d.Line(0.20e-3, 0.25e-3, 0.8, 0.1)
    x, r = line.realise(9)
    assert r.min() >= 0.20e-3 and r.max() <= 0.25e-3
    assert (np.diff(x) >= r[1:] + r[:-1] - 1e-15).all()
    end = x[31] + r[31]
    assert (2 * r[:32]).sum() / end == pytest.approx(0.8, rel=1e-12)
    assert x[-1] + r[-1] >= 0.1


def test_schema_and_validation():
    """run_batch returns the shared per-ball record; bad parameters fail naming the field."""
    ds = bds2d.run_batch(SAND, 2 * R, 4.0, 0.05, 3, 1)
    for v in ("stop_distance", "stop_time", "status", "n_collisions", "airborne_fraction", "mean_speed",
              "error_reason"):
        assert v in ds and ds[v].dims == ("ball",)
    assert ds.status.attrs["flag_meanings"] == "trapped escaped timeout error"
    with pytest.raises(ValueError, match="e_n"):
        bds2d.Params(e_n=1.5)
    with pytest.raises(ValueError, match="v_contact"):
        bds2d.Params(v_contact=-1.0)
    with pytest.raises(ValueError, match="fraction"):
        bds2d.Line(fraction=1.2)
    with pytest.raises(ValueError, match="D"):
        bds2d.run_batch(SAND, 0.5e-3, 4.0, 0.05, 3, 1)
