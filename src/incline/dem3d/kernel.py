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
    ledger's pieces when it is off (`touched is not None` is decided at compile time).
    The state lives in scalars and the pieces are inlined (numba's inline="always"). A piece that takes
    an array touches it on every path, with any branch around the call: else numba's refcounts of its
    arguments stay in the step loop, two atomic operations per array per call (measured: the one-contact
    step at 140 instead of 45 ns; docs/kernel.md says which bigger pieces failed this, and
    benchmarks/dem3d_refcounts.py checks it).
    The neighbour list and a jump's helpers are not inlined: they run once per many steps.
    """
    dt, hdt, R, inv_m, inv_i, gnorm, rolling, vstop2, rest_need, hold_need, omax, rebuild2 = st.run_constants(s)
    every, reduced = s.sample_every, s.lever == LEVER_REDUCED
    lx, ly, lz, lr = np.empty(s.list_cap), np.empty(s.list_cap), np.empty(s.list_cap), np.empty(s.list_cap)
    lid = np.empty(s.list_cap, dtype=np.int64)
    tab_id = np.zeros((2, MAXC), dtype=np.int64)     # per contact, this step's and the last: its partner,
    tab_xi = np.zeros((2, MAXC, 8))                  # its tangential and rolling springs and their energies
    cnx, cny, cnz, cdl, clv = np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC)
    cid = np.empty(MAXC, dtype=np.int64)

    px, py, pz, vx, vy, vz, wx, wy, wz = p0[0], p0[1], p0[2], v0[0], v0[1], v0[2], w0[0], w0[1], w0[2]
    h = u = (vx, vy, vz, wx, wy, wz)                  # half-step and predicted end velocities
    ax, ay, az, alx, aly, alz = s.gx, s.gy, s.gz, 0.0, 0.0, 0.0
    bx, by, bz = px, py, pz                           # where the neighbour list was built
    nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    status, err = (ST_ERROR, ERR_LIST) if nl < 0 else (-1, ERR_NONE)
    nl = max(nl, 0)
    n_rebuild = 1
    cur = n_old = nc = n_coll = step = rest = held = 0
    air_steps = contact_steps = free_steps = jumps = jumped = n_contacts = n_listed = 0
    n_s = n_e = n_f = overflow = next_sample = worst_id = n_long = 0
    takeoff_t, takeoff_x, worst, long_length = 0.0, px, 0.0, 0.0
    dts = 0.0    # the springs do not grow in the evaluation at t = 0
    first = True
    book, stored_start = lg.new_book(), 0.0          # the energy ledger (ledger.py)
    ke_off, x_off, z_off = lg.kinetic(s.mass, s.inertia, vx, vy, vz, wx, wy, wz), px, pz
    on_sheet = last_half = False      # last_half: the run ended right after an evaluation's second half kick

    while status < 0:
        if not first:
            last_half = False
            nj = 0
            if nc == 0 and s.jumps:    # a flight: jump whole steps of the exact parabola if no contact can happen
                nj = jump_length(px, py, pz, vx, vy, vz, bx, by, bz, s, gnorm, nl, lx, ly, lz, lr, s.n_max - step)
            if nj >= 2:
                n_s, next_sample = sample_flight(samples, n_s, next_sample, every, step, nj, s,
                                                 px, py, pz, vx, vy, vz, wx, wy, wz)
                px, py, pz, vx, vy, vz = parabola(px, py, pz, vx, vy, vz, s.gx, s.gy, s.gz, nj * dt)
                step, jumps, jumped, air_steps, rest = step + nj, jumps + 1, jumped + nj, air_steps + nj, 0
                status, err = ev.after_jump(s.stop_rule, px, pz, vx, s.plane_length, step, s.n_max)
            else:    # velocity Verlet: half kick, drift, predicted end velocity for the dashpots
                h = st.kick(vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz, hdt)
                px, py, pz = st.drift(px, py, pz, h[0], h[1], h[2], dt)
                u = st.kick(h[0], h[1], h[2], h[3], h[4], h[5], ax, ay, az, alx, aly, alz, hdt)
                step, dts = step + 1, dt
            if status < 0 and st.moved_beyond(px, py, pz, bx, by, bz, rebuild2):
                bx, by, bz, n_rebuild = px, py, pz, n_rebuild + 1
                nl = build_list(bx, by, bz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                if nl < 0:
                    status, err = ST_ERROR, ERR_LIST
            if nj >= 2 or status >= 0:
                continue

        was_on_sheet = on_sheet
        # the contacts at the new position: the listed grains, the base, the sheet (its lever 0: no rolling
        # resistance); the walls' branches stay here, around their writes (docs/kernel.md)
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
        old, new = cur, 1 - cur
        total, worst = st.no_forces(), 0.0
        still = nn == n_old    # a contact made or lost is no static hold
        if touched is not None:
            book, n_contacts, n_listed = lg.fresh_book(book), n_contacts + nn, n_listed + nl   # counts: see api
        for c in range(nn):
            pid, delta, ncx, ncy, ncz, lever = cid[c], cdl[c], cnx[c], cny[c], cnz[c], clv[c]
            q = st.carried_slot(tab_id, old, n_old, pid)
            if delta > worst:
                worst, worst_id = delta, pid
            forces = st.one_contact(s, rolling, ncx, ncy, ncz, delta, lever, q < 0, u, h,
                                    st.carried_springs(tab_xi, old, q), dts)
            total = st.add_forces(total, forces)
            if touched is not None:
                book = lg.charge_one(book, touched, tab_xi, old, new, q, c, pid, s, rolling, delta, ncx, ncy, ncz,
                                     forces)
            if hold_need > 0 and still:
                still = not st.mobilised(s, ncx, ncy, ncz, lever, q < 0, forces)
            st.keep_springs(tab_id, tab_xi, new, c, pid, forces)
            if q < 0:
                row, n_e, overflow, n_coll = ev.contact_begins(n_e, overflow, n_coll, events.shape[0], pid)
                if row >= 0:
                    ev.put_row(events, row, step * dt, px, pid)
        if touched is not None and lg.some_ended(book, n_old):
            book = lg.charge_ended(book, tab_xi, old, n_old)
        had, cur, n_old, nc = nc, new, nn, nn
        ax, ay, az, alx, aly, alz = st.accelerations(total, inv_m, inv_i, s.gx, s.gy, s.gz)
        if first:    # this evaluation acts over its second half kick only
            first = False
            if touched is not None:
                stored_start = lg.stored_energy(book)
                book = lg.charge_half(book, hdt, hdt, vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz)
            if every > 0 and samples.shape[0] > 0:
                ev.record(samples, 0, 0.0, px, py, pz, vx, vy, vz, wx, wy, wz)
                n_s, next_sample = 1, every
            continue

        vx, vy, vz, wx, wy, wz = st.kick(h[0], h[1], h[2], h[3], h[4], h[5], ax, ay, az, alx, aly, alz, hdt)
        if touched is not None:
            book, last_half = lg.charge(book, dt, vx, vy, vz, wx, wy, wz), True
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
                                           hold_need, px, s.plane_length, step, s.n_max)

    if touched is not None and last_half:    # the last evaluation's second half kick only: take it back
        book = lg.charge_half(book, -hdt, hdt, vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz)
    ev.write_result(results, b, status, step, rest, err, n_coll, air_steps, contact_steps, free_steps, jumps,
                    jumped, n_rebuild, n_s, n_e, n_f, overflow, nc, n_contacts, n_listed, px, py, pz, worst, worst_id,
                    R, takeoff_x)
    lg.write_ledger(results, b, s, p0, v0, w0, px, py, pz, vx, vy, vz, wx, wy, wz, book, stored_start,
                    ke_off, x_off, z_off, n_long, long_length)


@njit(cache=True, parallel=True)
def run_many(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, results, n_grains, carries):
    """Independent balls in parallel; each writes only its own record, so thread count cannot matter.
    carries: None (no ball keeps the energy ledger) or a bool per ball: ball b keeps it (over the bed's
    n_grains grains), and the others run the kernel compiled without it; both give the same trajectory
    to the bit. numba compiles the None case apart, without the ledger's kernel (half the compile time)."""
    for b in prange(p0.shape[0]):
        samples = np.empty((0, 10))
        events = np.empty((0, 3))
        flights = np.empty((0, 3))
        if carries is None:
            run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                     results, b, None)
        elif carries[b]:
            run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                     results, b, np.zeros(max(1, n_grains), dtype=np.bool_))
        else:
            run_ball(p0[b], v0[b], w0[b], s, gx, gy, gz, gr, gid, cell_start, samples, events, flights,
                     results, b, None)
