"""The dem3d time stepper: one ball, fixed grains, walls; private, numba, arrays and scalars only.

run_ball is the loop; each step is a list of named pieces (docs/kernel.md lists them with their files):
  flight.fly      a flight with no contact possible is jumped whole along its parabola;
  step.*          half kick, drift, predicted velocity; the neighbour list; the accelerations; the
                  second half kick;
  phases.*        the force evaluation: the contacts at the new position (grains, base, sheet), then per
                  contact its springs carried over and its force and torques (normal, tangential spring
                  and Coulomb cap, rolling spring and cap), its ledger charges and its event;
  ledger.*        the energy ledger's charges (compiled in only when the ledger is on);
  events.*        flights, samples, step counts, failures, the stop rules, the record.
The structures it shares with api (Setup, RESULT, Tally, Rows, Flight, the codes) are in layout.py.
"""

import numpy as np
from numba import njit, prange

from incline.dem3d import events as ev
from incline.dem3d import ledger as lg
from incline.dem3d import phases as ph
from incline.dem3d import step as st
from incline.dem3d.flight import fly
from incline.dem3d.grid import build_list
from incline.dem3d.layout import ERR_CONTACTS, ERR_LIST, ERR_NONE, LEVER_REDUCED, ST_ERROR


@njit(cache=True, error_model="numpy")
def run_ball(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, samples, events, flights, results, b, touched):
    """Simulate one ball to rest, escape, timeout or error; write its end into results[b] (RESULT).

    samples (ns, 10): t, x, y, z, vx, vy, vz, wx, wy, wz every s.sample_every steps (0: none).
    events (ne, 3): t, x, partner of each contact that begins. flights (nf, 3): takeoff time,
    landing time, x distance flown. Arrays of length 0 record nothing; `overflow` flags a full one.
    touched: None (no energy ledger) or a zeroed bool array over the bed's grains, at least one long;
    numba compiles the two cases apart, without the ledger's pieces when it is off. The pieces are
    inlined; the "numpy" error model (a division by zero gives inf or NaN, which events.failure reports)
    lets LLVM prune their arrays' refcounts out of the loop (docs/kernel.md, benchmarks/dem3d_refcounts.py).
    """
    dt, hdt, R, inv_m, inv_i, gnorm, rolling, vstop2, rest_need, hold_need, omax, rebuild2 = st.run_constants(s)
    every, reduced = s.sample_every, s.lever == LEVER_REDUCED
    lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, clv, cid, tab_id, tab_xi = st.work_arrays(s.list_cap)

    pos, vel = (p0[0], p0[1], p0[2]), (v0[0], v0[1], v0[2], w0[0], w0[1], w0[2])
    h = u = vel                                      # the half-step and predicted velocities
    acc, at = (s.gx, s.gy, s.gz, 0.0, 0.0, 0.0), pos  # at: where the neighbour list was built
    nl = build_list(pos[0], pos[1], pos[2], s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    status, err = (ST_ERROR, ERR_LIST) if nl < 0 else (-1, ERR_NONE)
    nl = max(nl, 0)
    tally, rows, flight = ev.new_records(pos[0])
    cur = n_old = nc = held = 0
    step = rest = worst_id = np.int64(0)   # not 0: a literal compiles fly and write_result twice (docs/kernel.md)
    worst = 0.0
    first, on_sheet, last_half = True, False, False  # last_half: the run ended right after a second half kick
    book, stored_start = lg.new_book(), 0.0          # the energy ledger (ledger.py)
    sheet = (lg.kinetic(s.mass, s.inertia, vel[0], vel[1], vel[2], vel[3], vel[4], vel[5]), pos[0], pos[2])

    while status < 0:
        if not first:
            last_half, jumped = False, False
            if nc == 0 and s.jumps:    # a flight: jumped whole while no contact can happen
                jumped, pos, vel, step, tally, rows, rest, status, err = fly(
                    s, gnorm, every, step, pos, vel, at, nl, lx, ly, lz, lr, tally, rows, rest, samples)
            if not jumped:    # velocity Verlet: half kick, drift, predicted end velocity for the dashpots
                h = st.kick(vel, acc, hdt)
                pos, u, step = st.drift(pos, h, dt), st.kick(h, acc, hdt), step + 1
            if status < 0 and st.moved_beyond(pos, at, rebuild2):
                at, tally = pos, ev.count_build(tally)
                nl = build_list(pos[0], pos[1], pos[2], s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                status, err = (ST_ERROR, ERR_LIST) if nl < 0 else (status, err)
            if jumped or status >= 0:
                continue
        was_on_sheet = on_sheet
        nn, on_sheet, too_many = ph.find_contacts(s, pos, R, reduced, nl, lx, ly, lz, lr, lid,
                                                  cnx, cny, cnz, cdl, cid, clv)
        if too_many:
            status, err = ST_ERROR, ERR_CONTACTS
            break
        old, new = cur, 1 - cur      # the spring tables' slots: the last step's, this step's
        total, worst, worst_id, still, book, tally, rows = ph.contact_forces(
            s, rolling, hold_need, nn, nl, n_old, old, new, u, h, 0.0 if first else dt, step * dt, pos[0],
            cid, cdl, cnx, cny, cnz, clv, tab_id, tab_xi, events, touched, book, worst_id, tally, rows)
        had, cur, n_old, nc = nc, new, nn, nn
        acc = st.accelerations(total, inv_m, inv_i, s.gx, s.gy, s.gz)
        if first:    # the springs did not grow in this evaluation, which acts over its second half kick only
            first = False
            if touched is not None:
                stored_start, book = lg.stored_energy(book), lg.charge_half(book, hdt, hdt, vel, acc)
            if every > 0 and samples.shape[0] > 0:
                ev.record(samples, 0, 0.0, pos, vel)
                rows = ev.sampled(rows, 1, every)
            continue

        vel = st.kick(h, acc, hdt)
        if touched is not None:
            book, sheet = lg.charge_step(book, dt, was_on_sheet, on_sheet, sheet, s.mass, s.inertia, pos, vel)
            last_half = True
        tally = ev.count_step(tally, nc)
        row, rows, flight = ev.flight_log(rows, flight, flights.shape[0], had, nc, step * dt, pos[0], s.flight_min)
        if row >= 0:
            ev.put_row(flights, row, flight.takeoff_t, step * dt, pos[0] - flight.takeoff_x)
        err = ev.failure(pos, vel, worst, omax)
        if err != ERR_NONE:
            status = ST_ERROR
            break
        if every > 0 and step == rows.next_sample and rows.samples < samples.shape[0]:
            ev.record(samples, rows.samples, step * dt, pos, vel)
            rows = ev.sampled(rows, rows.samples + 1, rows.next_sample + every)
        status, rest, held = ev.stop_rules(s.stop_rule, vel[0], vel[1], vel[2], vstop2, rest, held, not still,
                                           rest_need, hold_need, pos[0], s.plane_length, step, s.n_max)

    if touched is not None and last_half:    # the last evaluation's second half kick only: take it back
        book = lg.charge_half(book, -hdt, hdt, vel, acc)
    ev.write_result(results, b, status, step, rest, err, tally, rows, nc, pos, worst, worst_id, R, flight)
    lg.write_ledger(results, b, s, p0, v0, w0, pos, vel, book, stored_start, sheet, flight)


@njit(cache=True, parallel=True)
def run_many(p0, v0, w0, s, gx, gy, gz, gr, gid, cell_start, results, n_grains, carries):
    """Independent balls in parallel; each writes only its own record, so thread count cannot matter.
    carries: None (no ball keeps the energy ledger) or a bool per ball: ball b keeps it (over the bed's
    n_grains grains), and the others run the kernel compiled without it; both give the same trajectory
    to the bit. numba compiles the None case apart, without the ledger's kernel (half the compile time)."""
    for i in prange(p0.shape[0]):
        b = np.int64(i)     # prange's index is typed int64 and uint64 by turns: one type, half the compiles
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
