"""Edge states of the 2D model (incline.bds2d): exact contacts, rest, grazes, zero speeds, θ = 0.

Each state is placed on an exact geometry (a regular line of equal disks, or the pieces of a random
line's profile) and run through bds2d.trace. Every run must end finite, with the status its physics
gives, and the energy (kinetic plus g × height, per unit mass) must never rise. hypothesis is not in the
environment: the states are a deterministic grid of edge cases plus a seeded random sample.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from incline import bds2d, records
from incline.bds2d import contact, flight

G = 9.81
R = 1.0e-3                      # D = 2 mm
STUCK = "at rest on an unstable top"
TOL_E = 1e-12                   # J/kg: round-off of g × height at these sizes is ~1e-17
PACKED = bds2d.RegularLine(r=0.25e-3, gap=0.1e-3, length=0.02)    # valleys between touching caps
ISOLATED = bds2d.RegularLine(r=0.25e-3, gap=6e-3, length=0.05)    # grains standing alone on the base
SAND = bds2d.Line(r_min=0.20e-3, r_max=0.25e-3, fraction=0.8, length=0.03)


def _height(x, z, theta_deg):
    th = math.radians(theta_deg)
    return np.asarray(z) * math.cos(th) - np.asarray(x) * math.sin(th)


def _run(line, theta_deg, start=None, V_i=0.0, **kw):
    """trace from `start` (x, z, vx, vz) or launched at V_i, checked for what every edge state owes:
    finite records, no error, a timeout only at rest on an unstable top (or sliding away up the level
    sheet), energy never rising, and the work of gravity equal to ΔKE plus the dissipated energy."""
    ds = bds2d.trace(line, 2 * R, theta_deg, V_i, start=start, **kw)
    a = ds.attrs
    for name in ("x", "z", "vx", "vz", "time"):
        assert np.isfinite(ds[name].values).all(), name
    for name in ("stop_distance", "stop_time", "dissipated_energy", "gravitational_work", "kinetic_energy_1"):
        assert math.isfinite(a[name]), name
    assert a["status"] != records.ERROR, a["error_reason"]
    if a["status"] == records.TIMEOUT and a["error_reason"] != STUCK:
        # the one other endless motion: sliding back up a level sheet (θ = 0), frictionless, for ever
        assert (a["error_reason"], theta_deg) == ("t_max reached", 0.0)
        assert a["stop_distance"] <= 0.0 and ds.vx.values[-1] < 0.0
    if start is None:
        x0, z0, v0 = 0.0, line.r_min + line.r_max + R, V_i      # the sheet's edge
    else:
        x0, z0, v0 = start[0], start[1], math.hypot(start[2], start[3])
    E0 = 0.5 * v0 * v0 + G * _height(x0, z0, theta_deg)
    E = 0.5 * (ds.vx.values ** 2 + ds.vz.values ** 2) + G * _height(ds.x.values, ds.z.values, theta_deg)
    assert (E - E0 <= TOL_E).all(), float(np.max(E - E0))
    assert (np.diff(E) <= TOL_E).all(), float(np.max(np.diff(E)))
    assert a["dissipated_energy"] >= -TOL_E
    assert a["gravitational_work"] == pytest.approx(a["kinetic_energy_1"] - a["kinetic_energy_0"]
                                                    + a["dissipated_energy"], abs=TOL_E)
    assert a["stop_time"] >= 0.0
    return ds


def _valley(line, k):
    """The corner between grains k and k+1 of a regular line: the centre touching both."""
    x, r = line.realise(None)
    half = 0.5 * (x[k + 1] - x[k])
    return 0.5 * (x[k] + x[k + 1]), r[k] + math.sqrt((R + r[k]) ** 2 - half ** 2)


def _beta(line):
    """The static valley angle of a regular line, degrees."""
    return math.degrees(math.asin(0.5 * (2 * line.r + line.gap) / (R + line.r)))


def _on_arc(line, k, psi, v_t, theta_deg=0.0):
    """Touching grain k at angle psi (rad, from the normal to the line), moving along the tangent at v_t."""
    x, r = line.realise(None)
    rho = R + r[k]
    return (x[k] + rho * math.sin(psi), r[k] + rho * math.cos(psi), v_t * math.cos(psi), -v_t * math.sin(psi))


@pytest.mark.parametrize("gap", [0.0, 0.05e-3, 0.1e-3])
@pytest.mark.parametrize("share", [0.0, 0.5, 0.99])
def test_at_rest_in_a_valley_stays_there(gap, share):
    """At rest touching two grains (θ from 0 to just below β): trapped at that corner at once (1e-9 m),
    nothing dissipated. gap = 0: the grains touch each other too."""
    line = bds2d.RegularLine(r=0.25e-3, gap=gap, length=0.02)
    theta = share * _beta(line)
    xv, zv = _valley(line, 5)
    ds = _run(line, theta, (xv, zv, 0.0, 0.0))
    assert ds.attrs["status"] == records.TRAPPED
    assert ds.attrs["stop_distance"] == pytest.approx(xv, abs=1e-9)
    assert ds.attrs["stop_time"] == 0.0
    assert abs(ds.attrs["dissipated_energy"]) <= TOL_E


@pytest.mark.parametrize("theta", [0.0, 2.0])
def test_at_rest_on_the_base(theta):
    """At rest on the base between isolated grains: on a level base (θ = 0) it stays where it is (1e-9 m);
    tilted, it ends in the gap's downhill corner, where the base meets the next grain."""
    x, r = ISOLATED.realise(None)
    x_start = x[2] + 3e-3
    ds = _run(ISOLATED, theta, (x_start, R, 0.0, 0.0))
    assert ds.attrs["status"] == records.TRAPPED
    corner = x[3] - math.sqrt((R + r[3]) ** 2 - (R - r[3]) ** 2)
    assert ds.attrs["stop_distance"] == pytest.approx(x_start if theta == 0.0 else corner, abs=1e-9)


@pytest.mark.parametrize("line", [PACKED, ISOLATED], ids=["packed", "isolated"])
def test_at_rest_on_a_top_at_theta_0(line):
    """At rest with a grain exactly under the centre (θ = 0): the unstable equilibrium, where it stays
    (a timeout, 'at rest on an unstable top') at that place (1e-9 m), with its energy."""
    x, r = line.realise(None)
    ds = _run(line, 0.0, (x[3], r[3] + R + r[3], 0.0, 0.0))
    assert ds.attrs["status"] == records.TIMEOUT
    assert ds.attrs["error_reason"] == STUCK
    assert ds.attrs["stop_distance"] == pytest.approx(x[3], abs=1e-9)
    assert ds.attrs["dissipated_energy"] == 0.0


@pytest.mark.parametrize("theta", [1.0, 4.0])
def test_at_rest_on_a_tilted_top(theta):
    """At rest on the top of a grain's cap for gravity (ψ = -θ) on a slope: stays or falls, finite."""
    th = math.radians(theta)
    ds = _run(PACKED, theta, _on_arc(PACKED, 3, -th, 0.0))
    assert ds.attrs["status"] in (records.TRAPPED, records.ESCAPED, records.TIMEOUT)


@pytest.mark.parametrize("theta", [0.0, 3.0])
@pytest.mark.parametrize("v", [1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6])
def test_a_tiny_push_on_a_top_falls_in_the_exact_time(theta, v):
    """From the top of an isolated grain (ψ = -θ) pushed along the tangent at v, the disk slides off and
    detaches where cos φ = (ρψ̇0² + 2g)/(3g) (1e-9), at the time t = 2/√(2B) ∫ ds / sqrt(1 - C/(2B) sinh² s)
    from 0 to asinh(u1 √(2B/C)), C = ψ̇0², u1 = sin(φ/2) (the arc integral with u = √(C/2B) sinh s).
    1e-6: the start's angle is exact to ~1e-16 rad, which moves a 1e-12 m/s push's time by ~1e-7."""
    x, r = ISOLATED.realise(None)
    k = 2
    rho = R + r[k]
    th = math.radians(theta)
    ds = _run(ISOLATED, theta, _on_arc(ISOLATED, k, -th, v))
    mode = ds["mode"].values
    i = int(np.nonzero(mode == 0)[0][0])
    assert mode[i - 1] == 1
    w0 = v / rho
    cos_d = (rho * w0 * w0 + 2 * G) / (3 * G)
    dx, dz = float(ds.x[i]) - x[k], float(ds.z[i]) - r[k]
    assert (dz * math.cos(th) - dx * math.sin(th)) / rho == pytest.approx(cos_d, abs=1e-9)
    b2 = 4 * G / rho
    c = w0 * w0 / b2
    s1 = math.asinh(math.sin(0.5 * math.acos(cos_d)) / math.sqrt(c))
    integral, _ = quad(lambda s: 1 / math.sqrt(1 - c * math.sinh(s) ** 2), 0, s1, epsabs=0, epsrel=1e-13, limit=200)
    assert float(ds.time[i]) == pytest.approx(2 / math.sqrt(b2) * integral, rel=1e-6)


@pytest.mark.parametrize("c", [1e-30, 1e-20, 1e-14, 1e-10, -1e-30, -1e-14])
def test_arc_time_from_the_top(c):
    """_arc_time with one end exactly at the top (u = 0) and C = c 2B, c from ±1e-30 up: finite, and from the
    top (C > 0) equal to the sinh quadrature (1e-10); C = 0 there is the equilibrium: an infinite time."""
    B = 2 * G / 1.2e-3
    b2 = 2 * B
    phi1 = 0.8
    t = contact._arc_time(0.0, phi1, c * b2, B)
    assert math.isfinite(t) and t > 0.0
    assert contact._arc_time(phi1, 0.0, c * b2, B) == t
    if c > 0:
        s1 = math.asinh(math.sin(0.5 * phi1) / math.sqrt(c))
        integral, _ = quad(lambda s: 1 / math.sqrt(1 - c * math.sinh(s) ** 2), 0, s1, epsabs=0, epsrel=1e-13,
                           limit=200)
        assert t == pytest.approx(2 / math.sqrt(b2) * integral, rel=1e-10)
    assert contact._arc_time(0.0, phi1, 0.0, B) == math.inf


def test_time_to_with_underflowing_acceleration():
    """_time_to from rest with an acceleration so small that ax × distance underflows: never (inf),
    not a division by zero; an ordinary case still gives sqrt(2 d / a)."""
    assert flight._time_to(0.0, 0.0, 5e-324, 1e-3, 1) == math.inf
    assert flight._time_to(-math.inf, 0.0, 1e-3, 0.0, 1) == math.inf
    assert flight._time_to(0.0, 0.0, 2.0, 1.0, 1) == pytest.approx(1.0, rel=1e-15)


@pytest.mark.parametrize("theta", [0.0, 1e-300, 2.0, 20.0])
@pytest.mark.parametrize("V_i", [0.0, 1e-12, 1e-9])
def test_zero_and_tiny_launch_speeds(theta, V_i):
    """Launched from the sheet at 0 or a vanishing speed: at θ = 0 and V_i = 0 the disk stays on the sheet
    (trapped at its edge, x = 0); any push or slope takes it over the edge, to a valley or the end."""
    ds = _run(PACKED, theta, V_i=V_i)
    if theta == 0.0 and V_i == 0.0:
        assert ds.attrs["status"] == records.TRAPPED
        assert ds.attrs["stop_distance"] == 0.0
    else:
        assert ds.attrs["status"] in (records.TRAPPED, records.ESCAPED)
        assert ds.attrs["stop_distance"] > 0.0


@pytest.mark.parametrize("theta", [0.0, 4.0])
@pytest.mark.parametrize("psi_deg", [-10.0, 0.0, 5.0, "corner"])
@pytest.mark.parametrize("speed", [0.0, 1e-9, 0.5, 1.0, 2.0])
def test_grazing_on_an_arc(theta, psi_deg, speed):
    """Touching a grain's cap with a tangent velocity (speed in units of √(g_n ρ), where the normal force
    vanishes: exactly 1 is the graze that neither presses nor leaves), both ways, at the corner with the
    next grain too: finite, energy never rising."""
    line = PACKED
    x, r = line.realise(None)
    rho = R + r[4]
    psi = math.asin(0.5 * (x[5] - x[4]) / rho) if psi_deg == "corner" else math.radians(psi_deg)
    gn = G * math.cos(psi + math.radians(theta))
    for sign in (1.0, -1.0):
        _run(line, theta, _on_arc(line, 4, psi, sign * speed * math.sqrt(gn * rho)))


@pytest.mark.parametrize("theta", [0.0, 4.0])
@pytest.mark.parametrize("speed", [1.01, 1.5, 3.0])
def test_grazing_arrival_from_a_flight(theta, speed):
    """A flight whose parabola meets a grain's cap tangentially (v · n = 0 at the contact, 10° past the
    top), launched 1 ms earlier: finite, energy never rising, whether it touches or flies past. Speed in
    units of √(g_n ρ): at 1 or below the parabola curves more than the cap, so the earlier path would lie
    inside the grain (not a legal state; the start is checked to be outside)."""
    line = ISOLATED
    x, r = line.realise(None)
    rho = R + r[2]
    th = math.radians(theta)
    psi = math.radians(10.0)
    n = np.array([math.sin(psi), math.cos(psi)])
    tng = np.array([math.cos(psi), -math.sin(psi)])
    a = G * np.array([math.sin(th), -math.cos(th)])
    v_hit = speed * math.sqrt(G * math.cos(psi + th) * rho) * tng
    tau = 1e-3
    p_hit = np.array([x[2], r[2]]) + rho * n
    v0 = v_hit - a * tau
    p0 = p_hit - v0 * tau - 0.5 * a * tau ** 2
    assert math.dist(p0, (x[2], r[2])) > rho
    _run(line, theta, (*p0, *v0))


def test_exact_contacts_on_random_lines():
    """A seeded random sample: on random lines, disks placed exactly on a grain's cap (inside it, at its ends
    where two caps meet, or on its gravity top), at rest, pushed by a vanishing speed, or moving along the
    tangent, into or away from the grain, at θ = 0 or a random slope: every run finite, energy never rising."""
    rng = np.random.default_rng(20240517)
    n_run = 0
    for case in range(40):
        theta = 0.0 if case % 4 == 0 else float(rng.uniform(0.0, 25.0))
        seed = int(rng.integers(0, 2**31))
        prof = bds2d.profile(SAND, 2 * R, theta, seed=seed)
        arcs = np.nonzero((prof.kind.values == 0) & (prof.grain.values >= 0) & (prof.xb.values < 0.02))[0]
        m = int(rng.choice(arcs))
        psia, psib = float(prof.psia[m]), float(prof.psib[m])
        where = case % 3
        if where == 0:
            psi = float(rng.uniform(psia, psib))
        elif where == 1:
            psi = psia if rng.random() < 0.5 else psib
        else:
            psi = min(max(-math.radians(theta), psia), psib)
        cx, cz, rho = float(prof.cx[m]), float(prof.cz[m]), float(prof.rho[m])
        n = np.array([math.sin(psi), math.cos(psi)])
        tng = np.array([math.cos(psi), -math.sin(psi)])
        speed = float(rng.choice([0.0, 1e-9, rng.uniform(0.0, 0.3)]))
        v = speed * (tng * rng.choice([-1.0, 1.0]) + n * rng.choice([-0.5, 0.0, 0.5]))
        p = np.array([cx, cz]) + rho * n
        _run(SAND, theta, (*p, *v), seed=seed)
        n_run += 1
    assert n_run == 40
