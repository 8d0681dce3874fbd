"""dem3d speed: ns per step in contact and in flight, wall s per simulated ball-second, s per ball.

Run:  python benchmarks/dem3d_speed.py [--balls 8] [--repeat 3] [--quick]
Times are CPU seconds of this process (time.process_time), best of --repeat, one numba thread; on a
shared machine wall time is noisier. The first call of each kernel compiles (cached on disk), so
every case is run once before it is timed.

Cases
- contact: the reference contact (minimal, inputs precomputed) and the project's, in the same loop;
- steps: a 2 mm ball rolling on the flat base at 2° (one contact every step), and resting in a
  three-grain pocket (three contacts every step), each beside the reference step of the same motion (a
  minimal velocity-Verlet step with the reference contact: the floor of a step whose forces depend on
  the last step's, which the contact loop alone does not see);
- flight: a 2 mm elastic ball bouncing 5 mm high over the sand bed, stepped (jumps off: the cost of an
  airborne step) and jumped (the cost per simulated airborne step with exact ballistic jumps);
- reference points: D=2 mm, θ=3.5°, X_i=0.2 cm on sand; D=10.3 mm, θ=2°, X_i=10.5 cm on sand; D=5 mm,
  θ=1°, V_i=30 cm/s on the md bed (1 mm grains), with the default config's physics for each bed, at
  wave 1's numerics (t_c 5e-5 s, fixed rest window) and as configured (t_c 1e-4 s, static hold).
  Beds: beds.generate (sand r 0.20–0.25 mm, md r 0.5 mm, fraction 0.8, 0.3 m × 0.02 m).
"""
import argparse
import math
import platform
import time
from dataclasses import replace
from pathlib import Path

import numba
import numpy as np
import yaml
from numba import njit

from incline import beds, dem3d, engines, launch, provenance
from incline import config as grid
from incline.dem3d import contact


def best(f, repeat):
    out, t_best = None, math.inf
    for _ in range(repeat):
        t0 = time.process_time()
        out = f()
        t_best = min(t_best, time.process_time() - t0)
    return t_best, out


@njit
def _reference_contacts(n, normal_x, normal_z, overlap, dt, k, eta, kt, mu, R):
    """The floor: a plain linear spring-dashpot, a Cundall–Strack spring with a Coulomb cap, and the
    torque, written minimally and inlined, evaluated n times on a ball rolling over a fixed sphere."""
    fx = fy = fz = tx = ty = tz = 0.0
    sx = sy = sz = 0.0
    for i in range(n):
        j = i % normal_x.size
        nx_, ny_, nz_ = normal_x[j], 0.0, normal_z[j]
        delta = overlap[j]
        vx, vy, vz, wy = 0.1, 0.0, -1e-3 * nx_, 100.0
        cvx = vx - R * wy * nz_
        cvy = vy
        cvz = vz + R * wy * nx_
        vn = cvx * nx_ + cvy * ny_ + cvz * nz_
        fn = k * delta - eta * vn
        vtx, vty, vtz = cvx - vn * nx_, cvy - vn * ny_, cvz - vn * nz_
        sn = sx * nx_ + sy * ny_ + sz * nz_
        sx, sy, sz = sx - sn * nx_ + vtx * dt, sy - sn * ny_ + vty * dt, sz - sn * nz_ + vtz * dt
        ftx, fty, ftz = -kt * sx, -kt * sy, -kt * sz
        ft2 = ftx * ftx + fty * fty + ftz * ftz
        lim = mu * fn
        if ft2 > lim * lim:
            c = lim / math.sqrt(ft2)
            ftx, fty, ftz = ftx * c, fty * c, ftz * c
            sx, sy, sz = -ftx / kt, -fty / kt, -ftz / kt
        fx += fn * nx_ + ftx
        fy += fn * ny_ + fty
        fz += fn * nz_ + ftz
        tx += -R * (ny_ * ftz - nz_ * fty)
        ty += -R * (nz_ * ftx - nx_ * ftz)
        tz += -R * (nx_ * fty - ny_ * ftx)
    return fx + fy + fz + tx + ty + tz


@njit
def _project_contacts(n, normal_x, normal_z, overlap, dt, k, eta, kt, etat, mu, R):
    """The project's contact evaluation (dem3d.contact.contact_force) in the same loop and inputs."""
    fx = fy = fz = tx = ty = tz = 0.0
    sx = sy = sz = 0.0
    for i in range(n):
        j = i % normal_x.size
        nx_, ny_, nz_ = normal_x[j], 0.0, normal_z[j]
        delta = overlap[j]
        vx, vy, vz, wy = 0.1, 0.0, -1e-3 * nx_, 100.0
        cfx, cfy, cfz, ctx, cty, ctz, sx, sy, sz, _, _ = contact.contact_force(
            nx_, ny_, nz_, delta, False, vx, vy, vz, 0.0, wy, 0.0, vx, vy, vz, 0.0, wy, 0.0,
            sx, sy, sz, R, k, eta, kt, etat, mu, 0, 0, dt)
        fx += cfx
        fy += cfy
        fz += cfz
        tx += ctx
        ty += cty
        tz += ctz
    return fx + fy + fz + tx + ty + tz


@njit
def _reference_steps(n, dt, R, m, inertia, gx, gz, k, eta, kt, mu, cx, cy, cz, cr, px, py, pz, vx):
    """The floor of a whole step: velocity Verlet of a ball touching fixed spheres (cx, cy, cz, cr) and
    the flat base z = 0, each contact the reference one above (its spring in a small array), written
    minimally. Unlike _reference_contacts, each step depends on the last (the loop-carried latency of
    a real integrator); no neighbour list, sheet, rolling resistance, event or stop bookkeeping.
    The contact is written out again rather than shared with _reference_contacts through a helper:
    a helper returning its nine numbers made both references 9-10% slower (measured 2026-12-16:
    11.6 → 12.7 ns, 24.1 → 26.5 and 68.5 → 75.4 ns per step), i.e. it would raise the floor."""
    nc = cx.size
    sx = np.zeros(nc + 1)
    sy = np.zeros(nc + 1)
    sz = np.zeros(nc + 1)
    vy = vz = wx = wy = wz = 0.0
    ax, ay, az = gx, 0.0, gz
    alx = aly = alz = 0.0
    h = 0.5 * dt
    contacts = 0
    for _ in range(n):
        hx, hy, hz = vx + h * ax, vy + h * ay, vz + h * az
        hwx, hwy, hwz = wx + h * alx, wy + h * aly, wz + h * alz
        px += dt * hx
        py += dt * hy
        pz += dt * hz
        ux, uy, uz = hx + h * ax, hy + h * ay, hz + h * az
        fx, fy, fz = gx * m, 0.0, gz * m
        tx = ty = tz = 0.0
        for c in range(nc + 1):
            if c < nc:
                ex, ey, ez = px - cx[c], py - cy[c], pz - cz[c]
                lim = R + cr[c]
                d2 = ex * ex + ey * ey + ez * ez
                if d2 >= lim * lim:
                    sx[c] = sy[c] = sz[c] = 0.0
                    continue
                d = math.sqrt(d2)
                inv = 1.0 / d
                nx_, ny_, nz_, delta = ex * inv, ey * inv, ez * inv, lim - d
            else:
                if pz >= R:
                    sx[c] = sy[c] = sz[c] = 0.0
                    continue
                nx_, ny_, nz_, delta = 0.0, 0.0, 1.0, R - pz
            contacts += 1
            cvx = ux - R * (hwy * nz_ - hwz * ny_)
            cvy = uy - R * (hwz * nx_ - hwx * nz_)
            cvz = uz - R * (hwx * ny_ - hwy * nx_)
            vn = cvx * nx_ + cvy * ny_ + cvz * nz_
            fn = k * delta - eta * vn
            vtx, vty, vtz = cvx - vn * nx_, cvy - vn * ny_, cvz - vn * nz_
            sn = sx[c] * nx_ + sy[c] * ny_ + sz[c] * nz_
            qx, qy, qz = sx[c] - sn * nx_ + vtx * dt, sy[c] - sn * ny_ + vty * dt, sz[c] - sn * nz_ + vtz * dt
            ftx, fty, ftz = -kt * qx, -kt * qy, -kt * qz
            ft2 = ftx * ftx + fty * fty + ftz * ftz
            flim = mu * fn
            if ft2 > flim * flim:
                f = flim / math.sqrt(ft2)
                ftx, fty, ftz = ftx * f, fty * f, ftz * f
                qx, qy, qz = -ftx / kt, -fty / kt, -ftz / kt
            sx[c], sy[c], sz[c] = qx, qy, qz
            fx += fn * nx_ + ftx
            fy += fn * ny_ + fty
            fz += fn * nz_ + ftz
            tx += -R * (ny_ * ftz - nz_ * fty)
            ty += -R * (nz_ * ftx - nx_ * ftz)
            tz += -R * (nx_ * fty - ny_ * ftx)
        ax, ay, az = fx / m, fy / m, fz / m
        alx, aly, alz = tx / inertia, ty / inertia, tz / inertia
        vx, vy, vz = hx + h * ax, hy + h * ay, hz + h * az
        wx, wy, wz = hwx + h * alx, hwy + h * aly, hwz + h * alz
    return contacts, px + py + pz + vx + wx + wy + wz


def step_floor(params, R, theta_deg, grains, start, repeat, n=2_000_000):
    """ns per step of _reference_steps and its contacts per step: a ball at start (rolling at 0.1 m/s
    on the base when grains is empty, or left at rest among them)."""
    m = params.density * 4 / 3 * math.pi * R**3
    k, eta, kt, _ = dem3d.contact_constants(params, m)
    th = math.radians(theta_deg)
    gx, gz = params.g * math.sin(th), -params.g * math.cos(th)
    cx, cy, cz, cr = (np.asarray(a, dtype=np.float64) for a in grains)
    args = (params.time_step, R, m, 0.4 * m * R * R, gx, gz, k, eta, kt, params.mu, cx, cy, cz, cr, *start)
    _reference_steps(10, *args)
    t, (contacts, _) = best(lambda: _reference_steps(n, *args), repeat)
    return t / n * 1e9, contacts / n


def contact_floor(params, R, repeat, n=5_000_000):
    """ns per evaluation of the reference contact and of the project's, in the same run."""
    m = params.density * 4 / 3 * math.pi * R**3
    k, eta, kt, etat = dem3d.contact_constants(params, m)
    dt = params.time_step
    phi = 1e-6 * np.arange(1000)     # a ball rolling over the top of a grain: inputs precomputed
    inputs = (np.sin(phi), np.cos(phi), 1e-7 * (1.0 + 0.5 * np.sin(7 * phi)))
    _reference_contacts(10, *inputs, dt, k, eta, kt, params.mu, R)
    _project_contacts(10, *inputs, dt, k, eta, kt, etat, params.mu, R)
    t_ref, _ = best(lambda: _reference_contacts(n, *inputs, dt, k, eta, kt, params.mu, R), repeat)
    t_proj, _ = best(lambda: _project_contacts(n, *inputs, dt, k, eta, kt, etat, params.mu, R), repeat)
    return t_ref / n * 1e9, t_proj / n * 1e9


def pocket_bed(r=0.5e-3):
    s3 = math.sqrt(3)
    gx = 0.005 + np.array([r / s3, r / s3, -2 * r / s3])
    gy = 0.005 + np.array([r, -r, 0.0])
    return beds.make_bed(gx, gy, [r, r, r], length=0.02, width=0.01)


def reference_points(length):
    """The sand and md beds, and the reference points on them: (bed name, bed, D, θ, V_i, label, {numerics:
    Params}) with the default config's physics for the bed, at wave 1's numerics and as configured."""
    sand = beds.generate(length, 0.02, 0.20e-3, 0.25e-3, 0.8, 1)
    md = beds.generate(length, 0.02, 0.5e-3, 0.5e-3, 0.8, 2)
    config = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    physics = {}
    for name in ("sand", "md"):
        configured = engines.params("dem3d", grid.engine_settings(config, "dem3d", name))
        # the same physics at the numerics of wave 1: t_c 5e-5 s and the fixed rest window only
        physics[name] = {"wave-1 numerics": replace(configured, t_c=5e-5, dt=None, t_hold=0.0, t_max=20.0),
                         "configured": replace(configured, t_max=20.0)}
    points = [("sand", sand, 2.0e-3, 3.5, launch.speed_from_runup(0.002, 3.5), "X_i=0.2 cm", physics["sand"]),
              ("sand", sand, 10.3e-3, 2.0, launch.speed_from_runup(0.105, 2.0), "X_i=10.5 cm", physics["sand"]),
              ("md", md, 5.0e-3, 1.0, 0.30, "V_i=30 cm/s", physics["md"])]
    return sand, md, points


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--length", type=float, default=0.3)
    args = ap.parse_args()
    numba.set_num_threads(1)
    R = 1e-3
    P = dem3d.Params()
    print(f"# dem3d speed on {provenance.cpu_model()} ({platform.machine()}), numba {numba.__version__},"
          f" numpy {np.__version__}; one thread, CPU time best of {args.repeat}; dt = {P.time_step:g} s")

    ref, proj = contact_floor(P, R, args.repeat)
    print(f"contact evaluation, reference (minimal, inlined): {ref:7.1f} ns")
    print(f"contact evaluation, project (_contact_force):     {proj:7.1f} ns   ({proj / ref:.2f} x reference)")

    empty = beds.make_bed([], [], [], length=10.0, width=0.02)
    roll = lambda: dem3d.trace(empty, 2 * R, 2.0, [0.01, 0.01, R - 1e-9], [0, 0, 0], [0, 0, 0], P,
                               t_max=1.0, sample_dt=1.0, stop_rule=False)
    roll()
    t, ds = best(roll, args.repeat)
    one = t / ds.attrs['n_contact_steps'] * 1e9
    print(f"contact, rolling on the base (1 contact):      {one:7.1f} ns/step   ({one / ref:.2f} x reference)")
    floor1, per = step_floor(P, R, 2.0, ([], [], [], []), (0.01, 0.01, R - 1e-9, 0.0), args.repeat)
    print(f"  reference step, same motion ({per:.2f} contacts): {floor1:7.1f} ns/step   "
          f"(project {one / floor1:.2f} x reference step)")
    pb = pocket_bed()
    h = math.sqrt((R + 0.5e-3) ** 2 - 4 * 0.5e-3**2 / 3)
    rest = lambda: dem3d.trace(pb, 2 * R, 1.0, [0.005, 0.005, 0.5e-3 + h], [0, 0, 0], [0, 0, 0], P,
                               t_max=1.0, sample_dt=1.0, stop_rule=False)
    rest()
    t, ds = best(rest, args.repeat)
    three = t / ds.attrs['n_contact_steps'] * 1e9
    print(f"contact, resting in a pocket (3 contacts):     {three:7.1f} ns/step   ({three / (3 * ref):.2f} x 3 references)")
    grains = (pb.x.values, pb.y.values, pb.z.values, pb.r.values)
    floor3, per = step_floor(P, R, 1.0, grains, (0.005, 0.005, 0.5e-3 + h, 0.0), args.repeat)
    print(f"  reference step, same pocket ({per:.2f} contacts): {floor3:7.1f} ns/step   "
          f"(project {three / floor3:.2f} x reference step)")
    # the energy ledger (Params.ledger) is compiled apart: its cost, on the same two motions
    ledger = replace(P, ledger=True)
    for label, bed, pos, steps_off in (("rolling on the base (1 contact) ", empty, [0.01, 0.01, R - 1e-9], one),
                                       ("resting in a pocket (3 contacts)", pb, [0.005, 0.005, 0.5e-3 + h], three)):
        run = lambda: dem3d.trace(bed, 2 * R, 2.0 if bed is empty else 1.0, pos, [0, 0, 0], [0, 0, 0], ledger,
                                  t_max=1.0, sample_dt=1.0, stop_rule=False)
        run()
        t, ds = best(run, args.repeat)
        on = t / ds.attrs['n_contact_steps'] * 1e9
        print(f"  with the energy ledger, {label}: {on:7.1f} ns/step   (+{on / steps_off - 1:.0%})")

    t0 = time.process_time()
    sand, md, points = reference_points(args.length)
    print(f"# beds: sand {sand.sizes['grain']} grains, md {md.sizes['grain']} grains "
          f"({time.process_time() - t0:.1f} s to generate)")

    top = sand.attrs["top_height"]
    elastic = dem3d.Params(e_n=1.0, mu=0.0)
    for jumps in (False, True):
        hop = lambda: dem3d.trace(sand, 2 * R, 0.0, [0.15, 0.01, top + R + 5e-3], [0, 0.05, 0], [0, 0, 0],
                                  elastic, t_max=0.5, sample_dt=1.0, stop_rule=False, jumps=jumps)
        hop()
        t, ds = best(hop, args.repeat)
        a = ds.attrs
        air = a["n_free_steps"] + a["n_jumped_steps"]
        # the contact steps of these bounces are charged at the pocket's rate measured above
        label = "jumped " if jumps else "stepped"
        print(f"flight, {label} (bouncing 5 mm high, e=1):    {t / air * 1e9:7.2f} ns per airborne step "
              f"({a['n_contact_steps']} contact steps, {a['n_jumps']} jumps, {air} airborne steps)")

    print("# reference points, the default config's dem3d physics for each bed (sand: rolling resistance):")
    print("# s per ball (CPU), s per simulated ball-second, ns per step, fates")
    for name, bed, D, theta, V, label, physics in points:
        for numerics, P in physics.items():
            dem3d.run_batch(bed, D, theta, V, 1, 0, P)
            t, ds = best(lambda: dem3d.run_batch(bed, D, theta, V, args.balls, 1, P, diagnostics=True), 1)
            n = args.balls
            sim = float(ds.stop_time.sum())
            steps = int(ds.n_steps.sum())
            contact = int(ds.n_contact_steps.sum())
            fates = np.bincount(ds.status.values, minlength=4)
            print(f"{name:4s} D={D * 1e3:5.1f} mm θ={theta:3.1f}° {label:12s} {numerics:16s} (t_c {P.t_c:g} s): "
                  f"{t / n:7.3f} s/ball, {t / sim:7.4f} s per ball-second, {t / steps * 1e9:6.1f} ns/step "
                  f"(contact {contact / steps:.0%} of steps), mean L {float(ds.stop_distance.mean()) * 100:5.1f} cm, "
                  f"trapped/escaped/timeout/error {fates.tolist()}")

if __name__ == "__main__":
    main()
