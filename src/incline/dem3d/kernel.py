"""The dem3d time stepper: one ball, fixed grains, walls; private, numba, arrays and scalars only.

run_ball is the loop; each step is a list of named pieces (docs/kernel.md lists them with their files):
  flight.*   a flight with no contact possible is jumped whole along its parabola;
  step.*     half kick, drift, predicted velocity; the neighbour list; the contacts at the new position
             (grains, base, sheet); per contact its springs carried over and its force and torques
             (normal, tangential spring and Coulomb cap, rolling spring and cap); the accelerations;
             the second half kick;
  ledger.*   the energy ledger's charges (compiled in only when the ledger is on);
  events.*   contact events, flights, samples, step counts, failures, the stop rules, the record.
The structures it shares with api (Setup, RESULT, the codes) are in layout.py.
"""
import math

import numpy as np
from numba import njit, prange

from incline.dem3d import events as ev
from incline.dem3d import ledger as lg
from incline.dem3d import step as st
from incline.dem3d.flight import jump_length, parabola, sample_flight
from incline.dem3d.grid import build_list
from incline.dem3d.layout import (
    BASE,
    ERR_CONTACTS,
    ERR_LIST,
    ERR_NONE,
    LEVER_REDUCED,
    MAXC,
    SHEET,
    ST_ERROR,
)


@njit(cache=True)
def run_ball(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, samples, events, flights, results, b, touched):
    """Simulate one ball to rest, escape, timeout or error; write its end into results[b] (RESULT).

    samples (ns, 10): t, x, y, z, vx, vy, vz, wx, wy, wz every s.sample_every steps (0: none).
    events (ne, 3): t, x, partner of each contact that begins. flights (nf, 3): takeoff time,
    landing time, x distance flown. Arrays of length 0 record nothing; `overflow` flags a full one.
    touched: None (no energy ledger) or a zeroed bool array over the bed's grains, at least one long
    (the ledger, and the grains it has touched); numba compiles the two cases apart, pruning the
    ledger's pieces from the hot path when it is off (`touched is not None` on an argument is decided
    at compile time).
    The state lives in scalars and the pieces are inlined (numba's inline="always"). A piece that takes
    an array touches it on every path, with any branch around the call: else numba's refcounts of its
    arguments stay in the loop, two atomic operations per array per call (measured: the one-contact
    step at 140 instead of 45 ns; docs/kernel.md, benchmarks/dem3d_refcounts.py). The neighbour list
    and a jump's helpers are not inlined: they run once per many steps.
    """
    dt = s.dt
    hdt = 0.5 * dt
    R = s.R
    inv_m = 1.0 / s.mass
    inv_i = 1.0 / s.inertia
    gxx, gyy, gzz = s.gx, s.gy, s.gz
    gnorm = math.sqrt(gxx * gxx + gyy * gyy + gzz * gzz)
    rolling = s.mu_roll > 0.0
    vstop2 = s.v_stop * s.v_stop
    rest_need = int(math.ceil(s.t_rest / dt - 1e-9))
    # the static hold (api.setup says why it cannot catch a rolling ball); it needs the rolling cap
    hold_need = int(math.ceil(s.t_hold / dt - 1e-9)) if (rolling and s.t_hold > 0.0) else 0
    omax = s.overlap_max * R
    nmax = s.n_max
    every = s.sample_every
    reduced = s.lever == LEVER_REDUCED
    rebuild2 = (0.5 * s.skin) ** 2

    cap = s.list_cap
    lx, ly, lz, lr = np.empty(cap), np.empty(cap), np.empty(cap), np.empty(cap)
    lid = np.empty(cap, dtype=np.int64)
    tab_id = np.zeros((2, MAXC), dtype=np.int64)
    tab_xi = np.zeros((2, MAXC, 8))   # per contact: tangential spring, rolling spring, their energies
    cnx, cny, cnz, cdl, clv = np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC)
    cid = np.empty(MAXC, dtype=np.int64)
    lost = lg.nothing_lost()     # the ledger: energy charged to each channel so far (ledger.py)
    chan = lg.no_forces()        # the ledger: each channel's force and torque at this evaluation
    found = 0                    # the ledger: bit q set if the last step's contact q is found again

    px, py, pz = p0[0], p0[1], p0[2]
    vx, vy, vz = v0[0], v0[1], v0[2]
    wx, wy, wz = w0[0], w0[1], w0[2]
    hx, hy, hz, hwx, hwy, hwz = vx, vy, vz, wx, wy, wz           # half-step velocities
    ux, uy, uz, uwx, uwy, uwz = vx, vy, vz, wx, wy, wz           # predicted end velocities
    ax, ay, az, alx, aly, alz = gxx, gyy, gzz, 0.0, 0.0, 0.0
    bx, by, bz = px, py, pz                                      # where the list was built
    nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    status, err = (ST_ERROR, ERR_LIST) if nl < 0 else (-1, ERR_NONE)
    nl = max(nl, 0)
    n_rebuild = 1
    cur = n_old = nc = n_coll = step = rest = held = 0
    air_steps = contact_steps = free_steps = jumps = jumped = n_contacts = n_listed = 0
    n_s = n_e = n_f = overflow = next_sample = worst_id = n_long = n_touched = 0
    takeoff_t, takeoff_x, worst, long_length = 0.0, px, 0.0, 0.0
    dts = 0.0    # the springs do not grow in the evaluation at t = 0
    first = True
    stored = stored_start = 0.0
    ke_off, x_off, z_off = lg.kinetic(s.mass, s.inertia, vx, vy, vz, wx, wy, wz), px, pz
    on_sheet = last_half = False      # last_half: the run ended right after an evaluation's second half kick

    while status < 0:
        if not first:
            last_half = False
            if nc == 0 and s.jumps:
                # a flight: jump whole steps of the exact parabola while no contact is possible
                if st.moved_beyond(px, py, pz, bx, by, bz, rebuild2):
                    bx, by, bz = px, py, pz
                    nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                    n_rebuild += 1
                    if nl < 0:
                        status, err = ST_ERROR, ERR_LIST
                        break
                nj = jump_length(px, py, pz, vx, vy, vz, bx, by, bz, s, gnorm, nl, lx, ly, lz, lr, nmax - step)
                if nj >= 2:
                    n_s, next_sample = sample_flight(samples, n_s, next_sample, every, step, nj, s,
                                                     px, py, pz, vx, vy, vz, wx, wy, wz)
                    px, py, pz, vx, vy, vz = parabola(px, py, pz, vx, vy, vz, gxx, gyy, gzz, nj * dt)
                    step += nj
                    jumps += 1
                    jumped += nj
                    air_steps += nj
                    rest = 0
                    status, err = ev.after_jump(s.stop_rule, px, pz, vx, s.plane_length, step, nmax)
                    continue
            # velocity Verlet: half kick, drift, predicted end velocity for the dashpots
            hx, hy, hz, hwx, hwy, hwz = st.kick(vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz, hdt)
            px, py, pz = st.drift(px, py, pz, hx, hy, hz, dt)
            ux, uy, uz, uwx, uwy, uwz = st.kick(hx, hy, hz, hwx, hwy, hwz, ax, ay, az, alx, aly, alz, hdt)
            step += 1
            dts = dt
            if st.moved_beyond(px, py, pz, bx, by, bz, rebuild2):
                bx, by, bz = px, py, pz
                nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                n_rebuild += 1
                if nl < 0:
                    status, err = ST_ERROR, ERR_LIST
                    break

        was_on_sheet = on_sheet
        # the contacts at the new position: the listed grains, the base, the sheet (its lever 0: no
        # rolling resistance); pieces that take arrays write them straight, a branch around them
        nn = st.grain_contacts(px, py, pz, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv)
        too_many = nn > MAXC
        nn = min(nn, MAXC)
        on_base, on_sheet, snx, snz, sdl = st.wall_contacts(px, pz, R, s.top, s.sheet, nn)
        if on_base:
            st.put_contact(cnx, cny, cnz, cdl, cid, clv, nn, 0.0, 0.0, 1.0, R - pz, BASE, R)
            nn += 1
        if on_sheet:
            st.put_contact(cnx, cny, cnz, cdl, cid, clv, nn, snx, 0.0, snz, sdl, SHEET, 0.0)
            nn += 1
        if too_many or nn >= MAXC:
            status, err = ST_ERROR, ERR_CONTACTS
            break
        # the forces of every contact; springs carried over from the contacts of the last step
        had = nc
        old = cur
        new = 1 - cur
        fx = fy = fz = tx = ty = tz = rtx = rty = rtz = 0.0
        if touched is not None:
            chan, found, stored = lg.no_forces(), 0, 0.0
            n_contacts, n_listed = n_contacts + nn, n_listed + nl   # counted with the ledger only: see api
        worst = 0.0
        still = nn == n_old    # a contact made or lost is no static hold
        for c in range(nn):
            pid = cid[c]
            q = st.carried_slot(tab_id, old, n_old, pid)
            xx = xy = xz = mx = my = mz = e_t = e_r = 0.0
            if q >= 0:    # its springs (tangential, rolling) and their energies (the ledger's)
                xx, xy, xz = tab_xi[old, q, 0], tab_xi[old, q, 1], tab_xi[old, q, 2]
                mx, my, mz = tab_xi[old, q, 3], tab_xi[old, q, 4], tab_xi[old, q, 5]
                e_t, e_r = tab_xi[old, q, 6], tab_xi[old, q, 7]
            delta = cdl[c]
            if delta > worst:
                worst = delta
                worst_id = pid
            ncx, ncy, ncz, lever = cnx[c], cny[c], cnz[c], clv[c]
            forces = st.one_contact(s, rolling, ncx, ncy, ncz, delta, lever, q < 0, ux, uy, uz, uwx, uwy, uwz,
                                    hx, hy, hz, hwx, hwy, hwz, xx, xy, xz, mx, my, mz, dts)
            cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, _, _, rmx, rmy, rmz, mx, my, mz, _, _ = forces
            fx, fy, fz, tx, ty, tz = fx + cfx, fy + cfy, fz + cfz, tx + ctx, ty + cty, tz + ctz
            rtx, rty, rtz = rtx + rmx, rty + rmy, rtz + rmz
            if touched is not None:
                chan, lost, stored_c, e_t, e_r = lg.charge_contact(chan, lost, s, rolling, delta, ncx, ncy, ncz,
                                                                   forces, e_t, e_r)
                stored = stored + stored_c + e_r
                tab_xi[new, c, 6], tab_xi[new, c, 7] = e_t, e_r
                n_touched = lg.first_touch(touched, n_touched, pid, q >= 0)
                found |= (1 << q) if q >= 0 else 0
            if hold_need > 0 and still:
                still = not st.mobilised(s, ncx, ncy, ncz, lever, q < 0, cfx, cfy, cfz, mx, my, mz)
            tab_id[new, c] = pid
            tab_xi[new, c, 0], tab_xi[new, c, 1], tab_xi[new, c, 2] = xx, xy, xz
            if rolling:
                tab_xi[new, c, 3], tab_xi[new, c, 4], tab_xi[new, c, 5] = mx, my, mz
            if q < 0:
                row, n_e, overflow, n_coll = ev.contact_begins(n_e, overflow, n_coll, events.shape[0], pid)
                if row >= 0:
                    ev.put_row(events, row, step * dt, px, pid)
        if touched is not None and found != (1 << n_old) - 1:
            lost = lg.charge_ended(lost, tab_xi, old, n_old, found)
        cur = new
        n_old = nc = nn
        ax, ay, az, alx, aly, alz = st.accelerations(fx, fy, fz, tx, ty, tz, rtx, rty, rtz, inv_m, inv_i,
                                                     gxx, gyy, gzz)
        if first:
            first = False
            if touched is not None:
                # this evaluation acts over the first half kick only
                stored_start = stored
                lost = lg.charge_half(lost, chan, hdt, hdt, vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz)
            if every > 0 and samples.shape[0] > 0:
                ev.record(samples, 0, 0.0, px, py, pz, vx, vy, vz, wx, wy, wz)
                n_s = 1
                next_sample = every
            continue

        vx, vy, vz, wx, wy, wz = st.kick(hx, hy, hz, hwx, hwy, hwz, ax, ay, az, alx, aly, alz, hdt)
        if touched is not None:
            lost = lg.charge(lost, chan, dt, vx, vy, vz, wx, wy, wz)
            last_half = True
            ke_off, x_off, z_off = lg.off_sheet(was_on_sheet, on_sheet, ke_off, x_off, z_off, s.mass,
                                                s.inertia, px, pz, vx, vy, vz, wx, wy, wz)
        contact_steps, free_steps, air_steps = ev.count_step(nc, contact_steps, free_steps, air_steps)
        row, n_f, overflow, takeoff_t, takeoff_x, n_long, long_length = ev.flight_log(
            n_f, overflow, flights.shape[0], had, nc, step * dt, px, takeoff_t, takeoff_x, n_long, long_length,
            s.flight_min)
        if row >= 0:
            ev.put_row(flights, row, takeoff_t, step * dt, px - takeoff_x)
        err = ev.failure(px, py, pz, vx, vy, vz, wx, wy, wz, worst, omax)
        if err != ERR_NONE:
            status = ST_ERROR
            break
        if every > 0 and step == next_sample and n_s < samples.shape[0]:
            ev.record(samples, n_s, step * dt, px, py, pz, vx, vy, vz, wx, wy, wz)
            n_s, next_sample = n_s + 1, next_sample + every
        status, rest, held = ev.stop_rules(s.stop_rule, vx, vy, vz, vstop2, rest, held, not still, rest_need,
                                           hold_need, px, s.plane_length, step, nmax)

    if touched is not None and last_half:
        # the last evaluation's second half kick only: take it back
        lost = lg.charge_half(lost, chan, -hdt, hdt, vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz)
    ev.write_result(results, b, status, step, rest, err, n_coll, air_steps, contact_steps, free_steps, jumps,
                    jumped, n_rebuild, n_s, n_e, n_f, overflow, nc, n_contacts, n_listed, px, py, pz, worst, worst_id,
                    R, takeoff_x)
    lg.write_ledger(results, b, s, p0, v0, w0, px, py, pz, vx, vy, vz, wx, wy, wz, lost, stored_start, stored,
                    ke_off, x_off, z_off, n_long, long_length, n_touched)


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
                     results, b, np.zeros(max(1, n_grains), dtype=np.bool_))
