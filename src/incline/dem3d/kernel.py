"""The dem3d time stepper: one ball, fixed grains, walls; private, numba, arrays and scalars only.

Integration is velocity Verlet. Positional forces see the new positions; the dashpots see the
predicted velocity v + a dt, and the tangential springs grow by the half-step slip velocity times dt
(the midpoint rule, the same displacement velocity Verlet gives the centre). With no contact the
acceleration is gravity and velocity Verlet is exact, so a flight is advanced in one jump of a
whole number of steps: the trajectory is the one stepping would give (up to rounding), and the time
stays on the grid t = n dt.

The kernel owns two structures: Setup, the run's constants (a namedtuple of scalars, built by
api.setup), and RESULT, the record each ball writes at its end (a numpy structured dtype).
"""
import collections
import math

import numpy as np
from numba import njit, prange

from incline.dem3d.contact import contact_force, rolling_torque
from incline.dem3d.grid import build_list, surface_gap

Setup = collections.namedtuple("Setup", [
    "dt", "R", "mass", "inertia", "gx", "gy", "gz",            # the ball and gravity
    "k", "eta", "kt", "etat", "mu", "law", "clip",             # the contact law (contact.py)
    "mu_roll", "kr0", "cr0", "lever",                          # rolling resistance
    "top", "sheet", "plane_length", "overlap_max",             # the walls and the strip
    "skin", "rmax", "zgmax", "width", "x0", "cx", "cy", "nx", "ny", "list_cap",   # the grid
    "v_stop", "t_rest", "t_hold", "n_max", "sample_every", "stop_rule", "jumps",  # the run
])

RESULT = np.dtype([
    ("status", np.int64), ("steps", np.int64), ("rest_steps", np.int64), ("error", np.int64),
    ("n_collisions", np.int64), ("air_steps", np.int64), ("contact_steps", np.int64),
    ("free_steps", np.int64), ("jumps", np.int64), ("jumped_steps", np.int64), ("list_builds", np.int64),
    ("n_samples", np.int64), ("n_events", np.int64), ("n_flights", np.int64), ("overflow", np.int64),
    ("contacts_at_end", np.int64),
    ("x", np.float64), ("y", np.float64), ("z", np.float64), ("error_value", np.float64),
    ("error_partner", np.float64), ("takeoff_x", np.float64), ("roll_work", np.float64),
])

MAXC = 16  # simultaneous contacts a ball can hold
LEVER_BALL, LEVER_REDUCED = 0, 1
ST_TRAPPED, ST_ESCAPED, ST_TIMEOUT, ST_ERROR = 0, 1, 2, 3
ERR_NONE, ERR_NAN, ERR_OVERLAP, ERR_LIST, ERR_CONTACTS = 0, 1, 2, 3, 4
BASE, SHEET = -1, -2
NEVER = 1 << 60


@njit(cache=True)
def _flight_steps(speed, gnorm, gap, dt):
    """Whole steps the ball can fly before its surface can have moved by gap."""
    if gnorm > 0.0:
        t = 2.0 * gap / (speed + math.sqrt(speed * speed + 2.0 * gnorm * gap))
    elif speed > 0.0:
        t = gap / speed
    else:
        return NEVER
    if t > 1e18 * dt:
        return NEVER
    return int(math.floor(t / dt))


@njit(cache=True)
def _steps_to_plane(pz, vz, gz, level, dt):
    """Whole steps before the centre's height falls to level (exact parabola), or 0 if it is there."""
    h = pz - level
    if h <= 0.0:
        return 0
    # solve h + vz t + gz t^2 / 2 = 0 for the first t > 0
    if gz < 0.0:
        disc = vz * vz - 2.0 * gz * h
        t = (vz + math.sqrt(disc)) / (-gz)
    elif vz < 0.0:
        if gz == 0.0:
            t = h / (-vz)
        else:
            disc = vz * vz - 2.0 * gz * h
            if disc < 0.0:
                return NEVER
            t = 2.0 * h / (-vz + math.sqrt(disc))
    else:
        return NEVER
    if t > 1e18 * dt:
        return NEVER
    return int(math.floor(t / dt))


@njit(cache=True)
def _jump_length(px, py, pz, vx, vy, vz, bx, by, bz, s, gnorm, nl, lx, ly, lz, lr, steps_left):
    """Steps of the exact parabola that can be jumped with no contact possible (< 2: step instead)."""
    gap = surface_gap(px, py, pz, bx, by, bz, s, nl, lx, ly, lz, lr)
    nj = _flight_steps(math.sqrt(vx * vx + vy * vy + vz * vz), gnorm, gap, s.dt)
    # above the highest grain top nothing can be touched until the centre falls to top + R
    to_top = _steps_to_plane(pz, vz, s.gz, s.top + s.R, s.dt)
    if to_top > nj:
        nj = to_top
    return min(nj - 1, steps_left)


@njit(cache=True)
def _sample_flight(samples, n_s, next_sample, every, step, nj, s, px, py, pz, vx, vy, vz, wx, wy, wz):
    """Samples inside a jump, read off the parabola; returns (n_s, next_sample). The jump itself does
    not depend on them, so a trace follows the same trajectory as a batch."""
    while every > 0 and n_s < samples.shape[0] and next_sample <= step + nj:
        tau = (next_sample - step) * s.dt
        _record(samples, n_s, next_sample * s.dt,
                px + vx * tau + 0.5 * s.gx * tau * tau, py + vy * tau + 0.5 * s.gy * tau * tau,
                pz + vz * tau + 0.5 * s.gz * tau * tau, vx + s.gx * tau, vy + s.gy * tau, vz + s.gz * tau,
                wx, wy, wz)
        n_s += 1
        next_sample += every
    return n_s, next_sample


@njit(cache=True)
def _record(samples, i, t, px, py, pz, vx, vy, vz, wx, wy, wz):
    samples[i, 0] = t
    samples[i, 1] = px
    samples[i, 2] = py
    samples[i, 3] = pz
    samples[i, 4] = vx
    samples[i, 5] = vy
    samples[i, 6] = vz
    samples[i, 7] = wx
    samples[i, 8] = wy
    samples[i, 9] = wz


@njit(cache=True)
def run_ball(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, samples, events, flights, results, b):
    """Simulate one ball to rest, escape, timeout or error; write its end into results[b] (RESULT).

    samples (ns, 10): t, x, y, z, vx, vy, vz, wx, wy, wz every s.sample_every steps (0: none).
    events (ne, 3): t, x, partner of each contact that begins. flights (nf, 3): takeoff time,
    landing time, x distance flown. Arrays of length 0 record nothing; `overflow` flags a full one.
    The state lives in scalars and the step calls only functions of scalars: a call that passes
    arrays, even one on a branch taken once in a thousand steps, costs reference counting on every
    step (measured: 39 → 69 ns for one contact), so the sampling and the contact search are written
    out in the loop and only the flight's helpers, called once per jump, take arrays.
    """
    dt = s.dt
    R = s.R
    inv_m = 1.0 / s.mass
    inv_i = 1.0 / s.inertia
    gxx = s.gx
    gyy = s.gy
    gzz = s.gz
    gnorm = math.sqrt(gxx * gxx + gyy * gyy + gzz * gzz)
    k = s.k
    eta = s.eta
    kt = s.kt
    etat = s.etat
    mu = s.mu
    mu_r = s.mu_roll
    rolling = mu_r > 0.0
    kr0 = s.kr0
    cr0 = s.cr0
    law = s.law
    clip = s.clip
    vstop2 = s.v_stop * s.v_stop
    rest_need = int(math.ceil(s.t_rest / dt - 1e-9))
    # the static hold (api.setup says why it cannot catch a rolling ball); it needs the rolling cap
    hold_need = int(math.ceil(s.t_hold / dt - 1e-9)) if (rolling and s.t_hold > 0.0) else 0
    near = 1.0 - 1e-9    # a spring this close to its cap counts as at the cap
    lplane = s.plane_length
    omax = s.overlap_max * R
    nmax = s.n_max
    every = s.sample_every
    stop_rule = s.stop_rule
    use_jumps = s.jumps
    top = s.top
    sheet = s.sheet
    reduced = s.lever == LEVER_REDUCED
    rebuild2 = (0.5 * s.skin) ** 2

    cap = s.list_cap
    lx = np.empty(cap)
    ly = np.empty(cap)
    lz = np.empty(cap)
    lr = np.empty(cap)
    lid = np.empty(cap, dtype=np.int64)
    tab_id = np.zeros((2, MAXC), dtype=np.int64)
    tab_xi = np.zeros((2, MAXC, 6))   # per contact: tangential spring, rolling torque spring
    cnx = np.empty(MAXC)
    cny = np.empty(MAXC)
    cnz = np.empty(MAXC)
    cdl = np.empty(MAXC)
    cid = np.empty(MAXC, dtype=np.int64)
    clv = np.empty(MAXC)    # rolling lever arm of each contact

    px, py, pz = p0[0], p0[1], p0[2]
    vx, vy, vz = v0[0], v0[1], v0[2]
    wx, wy, wz = w0[0], w0[1], w0[2]
    hx, hy, hz = vx, vy, vz
    hwx, hwy, hwz = wx, wy, wz
    ux, uy, uz = vx, vy, vz
    uwx, uwy, uwz = wx, wy, wz
    ax, ay, az = gxx, gyy, gzz
    alx, aly, alz = 0.0, 0.0, 0.0

    ne_cap = events.shape[0]
    nf_cap = flights.shape[0]
    n_s = 0
    n_e = 0
    n_f = 0
    overflow = 0

    bx, by, bz = px, py, pz
    nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    n_rebuild = 1
    status = -1
    err = ERR_NONE
    if nl < 0:
        status = ST_ERROR
        err = ERR_LIST
        nl = 0
    cur = 0
    n_old = 0
    nc = 0
    n_coll = 0
    step = 0
    rest = 0
    held = 0
    air_steps = 0
    contact_steps = 0
    free_steps = 0
    jumps = 0
    jumped = 0
    takeoff_t = 0.0
    takeoff_x = px
    next_sample = 0
    worst = 0.0
    worst_id = 0
    roll_work = 0.0
    dts = 0.0    # the springs do not grow in the evaluation at t = 0
    first = True

    while status < 0:
        if not first:
            ddx = px - bx
            ddy = py - by
            ddz = pz - bz
            if nc == 0 and use_jumps:
                # flight: jump whole steps of the exact parabola while no contact is possible
                if ddx * ddx + ddy * ddy + ddz * ddz > rebuild2:
                    bx, by, bz = px, py, pz
                    nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                    n_rebuild += 1
                    if nl < 0:
                        status = ST_ERROR
                        err = ERR_LIST
                        break
                nj = _jump_length(px, py, pz, vx, vy, vz, bx, by, bz, s, gnorm, nl, lx, ly, lz, lr,
                                  nmax - step)
                if nj >= 2:
                    n_s, next_sample = _sample_flight(samples, n_s, next_sample, every, step, nj, s,
                                                      px, py, pz, vx, vy, vz, wx, wy, wz)
                    tj = nj * dt
                    px += vx * tj + 0.5 * gxx * tj * tj
                    py += vy * tj + 0.5 * gyy * tj * tj
                    pz += vz * tj + 0.5 * gzz * tj * tj
                    vx += gxx * tj
                    vy += gyy * tj
                    vz += gzz * tj
                    step += nj
                    jumps += 1
                    jumped += nj
                    air_steps += nj
                    rest = 0
                    if not (px == px and pz == pz and vx == vx):
                        status = ST_ERROR
                        err = ERR_NAN
                        break
                    if stop_rule and px > lplane:
                        status = ST_ESCAPED
                        break
                    if step >= nmax:
                        status = ST_TIMEOUT
                        break
                    continue
            # velocity Verlet: half kick, drift, predicted end velocity for the dashpots
            hdt = 0.5 * dt
            hx = vx + hdt * ax
            hy = vy + hdt * ay
            hz = vz + hdt * az
            hwx = wx + hdt * alx
            hwy = wy + hdt * aly
            hwz = wz + hdt * alz
            px += dt * hx
            py += dt * hy
            pz += dt * hz
            ux = hx + hdt * ax
            uy = hy + hdt * ay
            uz = hz + hdt * az
            uwx = hwx + hdt * alx
            uwy = hwy + hdt * aly
            uwz = hwz + hdt * alz
            step += 1
            dts = dt
            ddx = px - bx
            ddy = py - by
            ddz = pz - bz
            if ddx * ddx + ddy * ddy + ddz * ddz > rebuild2:
                bx, by, bz = px, py, pz
                nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                n_rebuild += 1
                if nl < 0:
                    status = ST_ERROR
                    err = ERR_LIST
                    break

        # --- contacts at the new position, written out: a helper taking arrays, inlined by numba or
        # not, makes the step two to three times slower (measured with benchmarks/dem3d_speed.py)
        nn = 0
        too_many = False
        for q in range(nl):
            ex = px - lx[q]
            ey = py - ly[q]
            ez = pz - lz[q]
            lim = R + lr[q]
            d2 = ex * ex + ey * ey + ez * ez
            if d2 < lim * lim:
                if nn >= MAXC:
                    too_many = True
                    break
                d = math.sqrt(d2)
                inv = 1.0 / d
                cnx[nn] = ex * inv
                cny[nn] = ey * inv
                cnz[nn] = ez * inv
                cdl[nn] = lim - d
                cid[nn] = lid[q]
                clv[nn] = R * lr[q] / lim if reduced else R
                nn += 1
        if pz < R and nn < MAXC:  # the flat base
            cnx[nn] = 0.0
            cny[nn] = 0.0
            cnz[nn] = 1.0
            cdl[nn] = R - pz
            cid[nn] = BASE
            clv[nn] = R     # a plane: the reduced radius is R too
            nn += 1
        if sheet and px < R and pz > top and nn < MAXC:
            # the sheet: a half-plane at top for x < 0, its edge a line along y at (0, top); it is
            # the smooth launch sheet, with no rolling resistance (lever 0)
            hgt = pz - top
            if px <= 0.0:
                if hgt < R:
                    cnx[nn] = 0.0
                    cny[nn] = 0.0
                    cnz[nn] = 1.0
                    cdl[nn] = R - hgt
                    cid[nn] = SHEET
                    clv[nn] = 0.0
                    nn += 1
            else:
                d = math.sqrt(px * px + hgt * hgt)
                if d < R:
                    cnx[nn] = px / d
                    cny[nn] = 0.0
                    cnz[nn] = hgt / d
                    cdl[nn] = R - d
                    cid[nn] = SHEET
                    clv[nn] = 0.0
                    nn += 1
        if too_many or nn >= MAXC:
            status = ST_ERROR
            err = ERR_CONTACTS
            break
        # --- forces of every contact; springs carried over from the contacts of the last step
        had = nc
        old = cur
        new = 1 - cur
        fx = 0.0
        fy = 0.0
        fz = 0.0
        tx = 0.0
        ty = 0.0
        tz = 0.0
        rtx = 0.0
        rty = 0.0
        rtz = 0.0
        worst = 0.0
        t_now = step * dt
        mobilised = nn != n_old    # a contact made or lost is no static hold
        for c in range(nn):
            pid = cid[c]
            is_new = True
            xx = 0.0
            xy = 0.0
            xz = 0.0
            mx = 0.0
            my = 0.0
            mz = 0.0
            for q in range(n_old):
                if tab_id[old, q] == pid:
                    is_new = False
                    xx = tab_xi[old, q, 0]
                    xy = tab_xi[old, q, 1]
                    xz = tab_xi[old, q, 2]
                    mx = tab_xi[old, q, 3]
                    my = tab_xi[old, q, 4]
                    mz = tab_xi[old, q, 5]
                    break
            delta = cdl[c]
            if delta > worst:
                worst = delta
                worst_id = pid
            cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz = contact_force(
                cnx[c], cny[c], cnz[c], delta, is_new, ux, uy, uz, uwx, uwy, uwz, hx, hy, hz,
                hwx, hwy, hwz, xx, xy, xz, R, k, eta, kt, etat, mu, law, clip, dts)
            fx += cfx
            fy += cfy
            fz += cfz
            tx += ctx
            ty += cty
            tz += ctz
            if rolling:
                lever = clv[c]
                fn = cfx * cnx[c] + cfy * cny[c] + cfz * cnz[c]
                kf = 1.0 if law == 0 else 1.5 * math.sqrt(delta)   # tangent stiffness / k
                rmx, rmy, rmz, mx, my, mz = rolling_torque(
                    cnx[c], cny[c], cnz[c], fn, uwx, uwy, uwz, hwx, hwy, hwz, mx, my, mz, lever,
                    kr0 * kf * lever * lever, cr0 * math.sqrt(kf) * lever, mu_r, dts)
                rtx += rmx
                rty += rmy
                rtz += rmz
                if hold_need > 0 and not mobilised:
                    mmax = mu_r * lever * fn
                    ftx = cfx - fn * cnx[c]
                    fty = cfy - fn * cny[c]
                    ftz = cfz - fn * cnz[c]
                    flim = mu * fn
                    mobilised = (fn <= 0.0 or is_new
                                 or mx * mx + my * my + mz * mz >= near * mmax * mmax
                                 or ftx * ftx + fty * fty + ftz * ftz >= near * flim * flim)
                tab_xi[new, c, 3] = mx
                tab_xi[new, c, 4] = my
                tab_xi[new, c, 5] = mz
            tab_id[new, c] = pid
            tab_xi[new, c, 0] = xx
            tab_xi[new, c, 1] = xy
            tab_xi[new, c, 2] = xz
            if is_new:
                if pid >= BASE:
                    n_coll += 1
                if n_e < ne_cap:
                    events[n_e, 0] = t_now
                    events[n_e, 1] = px
                    events[n_e, 2] = pid
                    n_e += 1
                elif ne_cap > 0:
                    overflow = 1
        cur = new
        n_old = nn
        nc = nn
        ax = fx * inv_m + gxx
        ay = fy * inv_m + gyy
        az = fz * inv_m + gzz
        alx = (tx + rtx) * inv_i
        aly = (ty + rty) * inv_i
        alz = (tz + rtz) * inv_i

        if first:
            first = False
            if rolling:
                # this torque acts over the first half kick only
                roll_work += 0.5 * dt * (rtx * wx + rty * wy + rtz * wz)
            if every > 0 and samples.shape[0] > 0:
                _record(samples, 0, 0.0, px, py, pz, vx, vy, vz, wx, wy, wz)
                n_s = 1
                next_sample = every
            continue

        hdt = 0.5 * dt
        vx = hx + hdt * ax
        vy = hy + hdt * ay
        vz = hz + hdt * az
        wx = hwx + hdt * alx
        wy = hwy + hdt * aly
        wz = hwz + hdt * alz
        if rolling:
            roll_work += dt * (rtx * wx + rty * wy + rtz * wz)
        if nc > 0:
            contact_steps += 1
        else:
            free_steps += 1
            air_steps += 1
        if had > 0 and nc == 0:
            takeoff_t = t_now
            takeoff_x = px
        elif had == 0 and nc > 0 and nf_cap > 0:
            if n_f < nf_cap:
                flights[n_f, 0] = takeoff_t
                flights[n_f, 1] = t_now
                flights[n_f, 2] = px - takeoff_x
                n_f += 1
            else:
                overflow = 1
        if not (px == px and py == py and pz == pz and vx == vx and vy == vy and vz == vz
                and wx == wx and wy == wy and wz == wz):
            status = ST_ERROR
            err = ERR_NAN
            break
        if worst > omax:
            status = ST_ERROR
            err = ERR_OVERLAP
            break
        if every > 0 and step == next_sample and n_s < samples.shape[0]:
            samples[n_s, 0] = t_now
            samples[n_s, 1] = px
            samples[n_s, 2] = py
            samples[n_s, 3] = pz
            samples[n_s, 4] = vx
            samples[n_s, 5] = vy
            samples[n_s, 6] = vz
            samples[n_s, 7] = wx
            samples[n_s, 8] = wy
            samples[n_s, 9] = wz
            n_s += 1
            next_sample += every
        if stop_rule:
            if vx * vx + vy * vy + vz * vz < vstop2:
                rest += 1
                held = 0 if mobilised else held + 1
                if rest >= rest_need or (hold_need > 0 and held >= hold_need):
                    status = ST_TRAPPED
                    break
            else:
                rest = 0
                held = 0
            if px > lplane:
                status = ST_ESCAPED
                break
        if step >= nmax:
            status = ST_TIMEOUT
            break

    out = results[b]
    out.status = status
    out.steps = step
    out.rest_steps = rest if status == ST_TRAPPED else 0
    out.error = err
    out.n_collisions = n_coll
    out.air_steps = air_steps
    out.contact_steps = contact_steps
    out.free_steps = free_steps
    out.jumps = jumps
    out.jumped_steps = jumped
    out.list_builds = n_rebuild
    out.n_samples = n_s
    out.n_events = n_e
    out.n_flights = n_f
    out.overflow = overflow
    out.contacts_at_end = nc
    out.x = px
    out.y = py
    out.z = pz
    out.error_value = worst / R
    out.error_partner = worst_id
    out.takeoff_x = takeoff_x
    out.roll_work = roll_work


@njit(cache=True, parallel=True)
def run_many(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, results):
    """Independent balls in parallel; each writes only its own record, so thread count cannot matter."""
    for b in prange(p0.shape[0]):
        samples = np.empty((0, 10))
        events = np.empty((0, 3))
        flights = np.empty((0, 3))
        run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                 results, b)
