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
    "flight_min",                                              # the shortest flight the statistics count
])

RESULT = np.dtype([
    ("status", np.int64), ("steps", np.int64), ("rest_steps", np.int64), ("error", np.int64),
    ("n_collisions", np.int64), ("air_steps", np.int64), ("contact_steps", np.int64),
    ("free_steps", np.int64), ("jumps", np.int64), ("jumped_steps", np.int64), ("list_builds", np.int64),
    ("n_samples", np.int64), ("n_events", np.int64), ("n_flights", np.int64), ("overflow", np.int64),
    ("contacts_at_end", np.int64),
    ("x", np.float64), ("y", np.float64), ("z", np.float64), ("error_value", np.float64),
    ("error_partner", np.float64), ("takeoff_x", np.float64),
    # the energy ledger (J) and flight statistics; run_ball's docstring says how they close
    ("kinetic_start", np.float64), ("kinetic_end", np.float64), ("gravity_work", np.float64),
    ("elastic_start", np.float64), ("elastic_end", np.float64),
    ("loss_normal_dashpot", np.float64), ("loss_tangential_dashpot", np.float64), ("loss_sliding", np.float64),
    ("loss_rolling_friction", np.float64), ("loss_rolling_dashpot", np.float64),
    ("kinetic_off_sheet", np.float64), ("x_off_sheet", np.float64), ("z_off_sheet", np.float64),
    ("n_flights_long", np.int64), ("flight_long_length", np.float64), ("n_grains_touched", np.int64),
])

MAXC = 16  # simultaneous contacts a ball can hold
# the energy ledger's dissipative channels (kernel.run_ball)
NORMAL_DASHPOT, TANGENTIAL_DASHPOT, SLIDING, ROLLING_FRICTION, ROLLING_DASHPOT = range(5)
N_CHANNELS = 5
LEVER_BALL, LEVER_REDUCED = 0, 1
ST_TRAPPED, ST_ESCAPED, ST_TIMEOUT, ST_ERROR = 0, 1, 2, 3
ERR_NONE, ERR_NAN, ERR_OVERLAP, ERR_LIST, ERR_CONTACTS = 0, 1, 2, 3, 4
BASE, SHEET = -1, -2
NEVER = 1 << 60


@njit(cache=True)
def _flight_steps(speed, gnorm, gap, dt):
    """Whole steps the ball can fly before its surface can have moved by gap."""
    if gap <= 0.0:
        return 0    # touching: no step is free of contact (and 0/0 at rest)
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


@njit(cache=True, inline="always")
def _sheet_contact(px, pz, top, R):
    """The launch sheet: a half-plane at height top for x < 0, its edge a line along y at (0, top).
    Returns (touching, n_x, n_z, overlap)."""
    hgt = pz - top
    if px <= 0.0:
        return hgt < R, 0.0, 1.0, R - hgt
    d = math.sqrt(px * px + hgt * hgt)
    if d < R and d > 0.0:
        return True, px / d, hgt / d, R - d
    return False, 0.0, 1.0, 0.0


@njit(cache=True, inline="always")
def _add(chan, c, fx, fy, fz, tx, ty, tz):
    chan[c, 0] += fx
    chan[c, 1] += fy
    chan[c, 2] += fz
    chan[c, 3] += tx
    chan[c, 4] += ty
    chan[c, 5] += tz


@njit(cache=True, inline="always")
def _charge(lost, chan, scale, vx, vy, vz, wx, wy, wz):
    """Charge each channel scale times its power F·v + T·ω (its energy lost is minus its work)."""
    for c in range(N_CHANNELS):
        lost[c] -= scale * (chan[c, 0] * vx + chan[c, 1] * vy + chan[c, 2] * vz
                            + chan[c, 3] * wx + chan[c, 4] * wy + chan[c, 5] * wz)


@njit(cache=True, inline="always")
def _normal_energy(k, delta, law):
    """Elastic energy of the normal spring at overlap delta."""
    if law == 0:
        return 0.5 * k * delta * delta
    return 0.4 * k * delta * delta * math.sqrt(delta)


@njit(cache=True, inline="always")
def _grain_contacts(px, py, pz, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv):
    """The listed grains the ball overlaps, written into the contact arrays: their count (MAXC + 1 if
    there are more than MAXC)."""
    nn = 0
    for q in range(nl):
        ex = px - lx[q]
        ey = py - ly[q]
        ez = pz - lz[q]
        lim = R + lr[q]
        d2 = ex * ex + ey * ey + ez * ez
        if d2 < lim * lim:
            if nn >= MAXC:
                return MAXC + 1
            d = math.sqrt(d2)
            if d > 0.0:
                inv = 1.0 / d
                cnx[nn] = ex * inv
                cny[nn] = ey * inv
                cnz[nn] = ez * inv
            else:     # centres coincide: no normal, and an overlap the check below reports
                cnx[nn] = 0.0
                cny[nn] = 0.0
                cnz[nn] = 1.0
            cdl[nn] = lim - d
            cid[nn] = lid[q]
            clv[nn] = R * lr[q] / lim if reduced else R
            nn += 1
    return nn


@njit(cache=True)
def run_ball(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, samples, events, flights, results, b, touched):
    """Simulate one ball to rest, escape, timeout or error; write its end into results[b] (RESULT).

    samples (ns, 10): t, x, y, z, vx, vy, vz, wx, wy, wz every s.sample_every steps (0: none).
    events (ne, 3): t, x, partner of each contact that begins. flights (nf, 3): takeoff time,
    landing time, x distance flown. Arrays of length 0 record nothing; `overflow` flags a full one.
    touched: None (no energy ledger) or a zeroed bool array over the bed's grains (the ledger, and the
    grains it has touched); numba compiles the two cases apart, pruning the ledger's branches from the
    hot path when it is off (`touched is not None` on an argument is decided at compile time).
    The state lives in scalars and the step calls only functions of scalars: a call that passes
    arrays, even one on a branch taken once in a thousand steps, costs reference counting on every
    step (measured: 39 → 69 ns for one contact), so the sampling and the contact search are written
    out in the loop and only the flight's helpers, called once per jump, take arrays.

    The energy ledger (touched given): velocity Verlet changes the kinetic energy over the two half kicks
    around a force evaluation by exactly dt F·v + dt T·ω at that evaluation's synchronised v, ω (the
    a dt/4 terms of the two halves cancel; the run's first and last evaluations get one half each).
    So each dissipative part of the force, summed per channel at an evaluation, is charged dt times
    its power there. Below its cap a spring stores ½ k x²; at the cap (Coulomb sliding, rolling
    friction) the whole force is the channel's, and the stored energy a spring loses to its cap, or
    when its contact ends, is charged to that channel too. What is left of the balance is the
    integrator's error in the conservative springs (tests/physics/test_dem3d_ledger.py), and for the
    Hertz law what the tangential and rolling springs gain or lose as their stiffness follows √δ.
    """
    dt = s.dt
    hdt = 0.5 * dt
    R = s.R
    mass = s.mass
    inertia = s.inertia
    inv_m = 1.0 / mass
    inv_i = 1.0 / inertia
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
    flight_min = s.flight_min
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
    tab_xi = np.zeros((2, MAXC, 8))   # per contact: tangential spring, rolling spring, their energies
    matched = np.zeros(MAXC, dtype=np.bool_)    # the last step's contacts found again in this one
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
    dts = 0.0    # the springs do not grow in the evaluation at t = 0
    first = True
    # the ledger: energies charged to each channel (J), the springs' stored energy, flights
    lost = np.zeros(N_CHANNELS)          # energy charged to each channel so far
    chan = np.zeros((N_CHANNELS, 6))     # each channel's force and torque at the last evaluation
    stored = 0.0
    stored_start = 0.0
    ke_off = 0.5 * mass * (vx * vx + vy * vy + vz * vz) + 0.5 * inertia * (wx * wx + wy * wy + wz * wz)
    x_off = px
    z_off = pz
    on_sheet = False
    n_long = 0
    long_length = 0.0
    n_touched = 0
    last_half = False     # the run ended right after an evaluation's second half kick

    while status < 0:
        if not first:
            last_half = False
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
        nn = _grain_contacts(px, py, pz, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv)
        too_many = nn > MAXC
        if too_many:
            nn = MAXC
        if pz < R and nn < MAXC:  # the flat base
            cnx[nn] = 0.0
            cny[nn] = 0.0
            cnz[nn] = 1.0
            cdl[nn] = R - pz
            cid[nn] = BASE
            clv[nn] = R     # a plane: the reduced radius is R too
            nn += 1
        was_on_sheet = on_sheet
        on_sheet = False
        if sheet and px < R and pz > top and nn < MAXC:
            # the smooth launch sheet has no rolling resistance (lever 0)
            on_sheet, snx, snz, sdl = _sheet_contact(px, pz, top, R)
            if on_sheet:
                cnx[nn] = snx
                cny[nn] = 0.0
                cnz[nn] = snz
                cdl[nn] = sdl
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
        if touched is not None:
            chan[:, :] = 0.0
            stored = 0.0
            for q in range(n_old):
                matched[q] = False
        worst = 0.0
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
            e_t_old = 0.0
            e_r_old = 0.0
            for q in range(n_old):
                if tab_id[old, q] == pid:
                    is_new = False
                    xx = tab_xi[old, q, 0]
                    xy = tab_xi[old, q, 1]
                    xz = tab_xi[old, q, 2]
                    mx = tab_xi[old, q, 3]
                    my = tab_xi[old, q, 4]
                    mz = tab_xi[old, q, 5]
                    if touched is not None:
                        e_t_old = tab_xi[old, q, 6]
                        e_r_old = tab_xi[old, q, 7]
                        matched[q] = True
                    break
            delta = cdl[c]
            if delta > worst:
                worst = delta
                worst_id = pid
            ncx = cnx[c]
            ncy = cny[c]
            ncz = cnz[c]
            cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, fnd, slid = contact_force(
                ncx, ncy, ncz, delta, is_new, ux, uy, uz, uwx, uwy, uwz, hx, hy, hz,
                hwx, hwy, hwz, xx, xy, xz, R, k, eta, kt, etat, mu, law, clip, dts)
            fx += cfx
            fy += cfy
            fz += cfz
            tx += ctx
            ty += cty
            tz += ctz
            if touched is not None:
                fn = cfx * ncx + cfy * ncy + cfz * ncz
                _add(chan, NORMAL_DASHPOT, fnd * ncx, fnd * ncy, fnd * ncz, 0.0, 0.0, 0.0)
                ktc = kt if law == 0 else kt * math.sqrt(delta)    # the law's k_t (∝ √δ for hertz)
                e_t = 0.5 * ktc * (xx * xx + xy * xy + xz * xz)
                if slid:
                    _add(chan, SLIDING, cfx - fn * ncx, cfy - fn * ncy, cfz - fn * ncz, ctx, cty, ctz)
                    lost[SLIDING] += e_t_old - e_t
                else:
                    # the dashpot's part of F_t = -k_t ξ - η_t v_t
                    dfx = cfx - fn * ncx + ktc * xx
                    dfy = cfy - fn * ncy + ktc * xy
                    dfz = cfz - fn * ncz + ktc * xz
                    _add(chan, TANGENTIAL_DASHPOT, dfx, dfy, dfz, -R * (ncy * dfz - ncz * dfy),
                         -R * (ncz * dfx - ncx * dfz), -R * (ncx * dfy - ncy * dfx))
                tab_xi[new, c, 6] = e_t
                stored += _normal_energy(k, delta, law) + e_t
                if is_new and pid >= 0 and not touched[pid]:
                    touched[pid] = True
                    n_touched += 1
            if rolling:
                lever = clv[c]
                fn = cfx * ncx + cfy * ncy + cfz * ncz
                kf = 1.0 if law == 0 else 1.5 * math.sqrt(delta)   # tangent stiffness / k
                krc = kr0 * kf * lever * lever
                rmx, rmy, rmz, mx, my, mz, at_cap = rolling_torque(
                    ncx, ncy, ncz, fn, uwx, uwy, uwz, hwx, hwy, hwz, mx, my, mz, lever,
                    krc, cr0 * math.sqrt(kf) * lever, mu_r, dts)
                rtx += rmx
                rty += rmy
                rtz += rmz
                if touched is not None:
                    e_r = 0.5 * (mx * mx + my * my + mz * mz) / krc if krc > 0.0 else 0.0
                    if at_cap:
                        _add(chan, ROLLING_FRICTION, 0.0, 0.0, 0.0, rmx, rmy, rmz)
                        lost[ROLLING_FRICTION] += e_r_old - e_r
                    else:
                        _add(chan, ROLLING_DASHPOT, 0.0, 0.0, 0.0, rmx - mx, rmy - my, rmz - mz)
                    tab_xi[new, c, 7] = e_r
                    stored += e_r
                if hold_need > 0 and not mobilised:
                    mmax = mu_r * lever * fn
                    ftx = cfx - fn * ncx
                    fty = cfy - fn * ncy
                    ftz = cfz - fn * ncz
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
                    events[n_e, 0] = step * dt
                    events[n_e, 1] = px
                    events[n_e, 2] = pid
                    n_e += 1
                elif ne_cap > 0:
                    overflow = 1
        if touched is not None:
            # a contact that ended takes its springs' stored energy with it
            for q in range(n_old):
                if not matched[q]:
                    lost[SLIDING] += tab_xi[old, q, 6]
                    lost[ROLLING_FRICTION] += tab_xi[old, q, 7]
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
            if touched is not None:
                # this evaluation acts over the first half kick only: dt/2 F·(v + dt/4 a)
                stored_start = stored
                _charge(lost, chan, hdt, vx + 0.5 * hdt * ax, vy + 0.5 * hdt * ay, vz + 0.5 * hdt * az,
                        wx + 0.5 * hdt * alx, wy + 0.5 * hdt * aly, wz + 0.5 * hdt * alz)
            if every > 0 and samples.shape[0] > 0:
                _record(samples, 0, 0.0, px, py, pz, vx, vy, vz, wx, wy, wz)
                n_s = 1
                next_sample = every
            continue

        vx = hx + hdt * ax
        vy = hy + hdt * ay
        vz = hz + hdt * az
        wx = hwx + hdt * alx
        wy = hwy + hdt * aly
        wz = hwz + hdt * alz
        if touched is not None:
            _charge(lost, chan, dt, vx, vy, vz, wx, wy, wz)
            last_half = True
            if was_on_sheet and not on_sheet:
                ke_off = 0.5 * mass * (vx * vx + vy * vy + vz * vz) + 0.5 * inertia * (wx * wx + wy * wy + wz * wz)
                x_off = px
                z_off = pz
        if nc > 0:
            contact_steps += 1
        else:
            free_steps += 1
            air_steps += 1
        if had > 0 and nc == 0:
            takeoff_t = step * dt
            takeoff_x = px
        elif had == 0 and nc > 0:
            if px - takeoff_x >= flight_min:
                n_long += 1
                long_length += px - takeoff_x
            if nf_cap > 0:
                if n_f < nf_cap:
                    flights[n_f, 0] = takeoff_t
                    flights[n_f, 1] = step * dt
                    flights[n_f, 2] = px - takeoff_x
                    n_f += 1
                else:
                    overflow = 1
        state = px + py + pz + vx + vy + vz + wx + wy + wz    # NaN if any part is (or two infinities)
        if state != state:
            status = ST_ERROR
            err = ERR_NAN
            break
        if worst > omax:
            status = ST_ERROR
            err = ERR_OVERLAP
            break
        if every > 0 and step == next_sample and n_s < samples.shape[0]:
            samples[n_s, 0] = step * dt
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

    if touched is not None and last_half:
        # the last evaluation's second half kick only: take back dt/2 F·(v + dt/4 a)
        _charge(lost, chan, -hdt, vx + 0.5 * hdt * ax, vy + 0.5 * hdt * ay, vz + 0.5 * hdt * az,
                wx + 0.5 * hdt * alx, wy + 0.5 * hdt * aly, wz + 0.5 * hdt * alz)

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
    out.kinetic_start = 0.5 * mass * (v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]) \
        + 0.5 * inertia * (w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2])
    out.kinetic_end = 0.5 * mass * (vx * vx + vy * vy + vz * vz) + 0.5 * inertia * (wx * wx + wy * wy + wz * wz)
    out.gravity_work = mass * (gxx * (px - p0[0]) + gyy * (py - p0[1]) + gzz * (pz - p0[2]))
    out.elastic_start = stored_start
    out.elastic_end = stored
    out.loss_normal_dashpot = lost[NORMAL_DASHPOT]
    out.loss_tangential_dashpot = lost[TANGENTIAL_DASHPOT]
    out.loss_sliding = lost[SLIDING]
    out.loss_rolling_friction = lost[ROLLING_FRICTION]
    out.loss_rolling_dashpot = lost[ROLLING_DASHPOT]
    out.kinetic_off_sheet = ke_off
    out.x_off_sheet = x_off
    out.z_off_sheet = z_off
    out.n_flights_long = n_long
    out.flight_long_length = long_length
    out.n_grains_touched = n_touched


@njit(cache=True, parallel=True)
def run_many(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, results, n_grains):
    """Independent balls in parallel; each writes only its own record, so thread count cannot matter.
    n_grains: None (no energy ledger) or the bed's grain count (the ledger on)."""
    for b in prange(p0.shape[0]):
        samples = np.empty((0, 10))
        events = np.empty((0, 3))
        flights = np.empty((0, 3))
        if n_grains is None:
            run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                     results, b, None)
        else:
            run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                     results, b, np.zeros(n_grains, dtype=np.bool_))
