"""What a run records as it goes and when it ends: the sampled state, the contacts that begin, the
flights (and the flight statistics: flights of at least flight_min), the step counts (layout.Tally),
the numerical failures, the stop rules, and the ball's record at its end (layout.RESULT, less the
ledger's fields, which ledger.write_ledger writes).
"""
from numba import njit

from incline.dem3d.layout import (
    BASE,
    ERR_NAN,
    ERR_NONE,
    ERR_OVERLAP,
    ST_ERROR,
    ST_ESCAPED,
    ST_TIMEOUT,
    ST_TRAPPED,
    Flight,
    Rows,
    Tally,
)


@njit(cache=True, inline="always")
def new_records(px):
    """Nothing done, nothing written, no flight begun (the first takeoff is counted from px). numba has
    no namedtuple._replace, so each update below builds the whole tuple again."""
    return Tally(0, 0, 0, 0, 0, 0, 1, 0, 0), Rows(0, 0, 0, 0, 0), Flight(0.0, px, 0, 0.0)


@njit(cache=True, inline="always")
def count_jump(t, nj):
    """A flight of nj steps jumped whole."""
    return Tally(t.collisions, t.air_steps + nj, t.contact_steps, t.free_steps, t.jumps + 1, t.jumped_steps + nj,
                 t.list_builds, t.contacts, t.listed)


@njit(cache=True, inline="always")
def count_build(t):
    return Tally(t.collisions, t.air_steps, t.contact_steps, t.free_steps, t.jumps, t.jumped_steps,
                 t.list_builds + 1, t.contacts, t.listed)


@njit(cache=True, inline="always")
def count_listed(t, nn, nl):
    """The contacts and the listed grains of one evaluation (ledger on: see api)."""
    return Tally(t.collisions, t.air_steps, t.contact_steps, t.free_steps, t.jumps, t.jumped_steps,
                 t.list_builds, t.contacts + nn, t.listed + nl)


@njit(cache=True, inline="always")
def sampled(r, n_s, next_sample):
    return Rows(n_s, next_sample, r.events, r.flights, r.overflow)


@njit(cache=True, inline="always")
def record(samples, i, t, pos, vel):
    """Row i of the samples: t, the centre, v and ω."""
    px, py, pz = pos
    vx, vy, vz, wx, wy, wz = vel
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
def put_row(table, i, a, b, c):
    """Row i of an events or flights table."""
    table[i, 0] = a
    table[i, 1] = b
    table[i, 2] = c


@njit(cache=True, inline="always")
def contact_begins(t, r, capacity, pid):
    """A new contact: a collision unless it is with the sheet, and an event (t, x, partner) in the
    row returned while the events table has room (else -1, and overflow if it records at all).
    Returns (row or -1, tally, rows)."""
    if pid >= BASE:
        t = Tally(t.collisions + 1, t.air_steps, t.contact_steps, t.free_steps, t.jumps, t.jumped_steps,
                  t.list_builds, t.contacts, t.listed)
    if r.events < capacity:
        return r.events, t, Rows(r.samples, r.next_sample, r.events + 1, r.flights, r.overflow)
    if capacity > 0:
        r = Rows(r.samples, r.next_sample, r.events, r.flights, 1)
    return -1, t, r


@njit(cache=True, inline="always")
def count_step(t, nc):
    """A step in contact, or a free (airborne) one."""
    if nc > 0:
        return Tally(t.collisions, t.air_steps, t.contact_steps + 1, t.free_steps, t.jumps, t.jumped_steps,
                     t.list_builds, t.contacts, t.listed)
    return Tally(t.collisions, t.air_steps + 1, t.contact_steps, t.free_steps + 1, t.jumps, t.jumped_steps,
                 t.list_builds, t.contacts, t.listed)


@njit(cache=True, inline="always")
def flight_log(r, f, capacity, had, nc, t, px, flight_min):
    """Takeoff (the last contact ended) and landing (the first contact after a flight): the flight
    (takeoff time, landing time, x distance) goes in the row returned while the flights table has
    room (else -1), and the statistics count flights of at least flight_min.
    Returns (row or -1, rows, flight)."""
    row = -1
    if had > 0 and nc == 0:
        f = Flight(t, px, f.n_long, f.long_length)
    elif had == 0 and nc > 0:
        if px - f.takeoff_x >= flight_min:
            f = Flight(f.takeoff_t, f.takeoff_x, f.n_long + 1, f.long_length + (px - f.takeoff_x))
        if capacity > 0:
            if r.flights < capacity:
                row = r.flights
                r = Rows(r.samples, r.next_sample, r.events, r.flights + 1, r.overflow)
            else:
                r = Rows(r.samples, r.next_sample, r.events, r.flights, 1)
    return row, r, f


@njit(cache=True, inline="always")
def failure(pos, vel, worst, omax):
    """A non-finite state, or an overlap beyond omax: the error code (ERR_NONE if neither)."""
    px, py, pz = pos
    vx, vy, vz, wx, wy, wz = vel
    state = px + py + pz + vx + vy + vz + wx + wy + wz    # NaN if any part is (or two infinities)
    if state != state:
        return ERR_NAN
    if worst > omax:
        return ERR_OVERLAP
    return ERR_NONE


@njit(cache=True, inline="always")
def stop_rules(stop_rule, vx, vy, vz, vstop2, rest, held, mobilised, rest_need, hold_need, px, lplane, step, nmax):
    """After a step: trapped (slower than v_stop for rest_need steps, or held by unmobilised springs for
    hold_need), escaped (beyond the strip), or timeout; -1 to go on. Returns (status, rest, held)."""
    if stop_rule:
        if vx * vx + vy * vy + vz * vz < vstop2:
            rest += 1
            held = 0 if mobilised else held + 1
            if rest >= rest_need or (hold_need > 0 and held >= hold_need):
                return ST_TRAPPED, rest, held
        else:
            rest = 0
            held = 0
        if px > lplane:
            return ST_ESCAPED, rest, held
    if step >= nmax:
        return ST_TIMEOUT, rest, held
    return -1, rest, held


@njit(cache=True, inline="always")
def after_jump(stop_rule, px, pz, vx, lplane, step, nmax):
    """After a jump: (status, error): a non-finite state, escaped or timeout; -1 to go on."""
    if not (px == px and pz == pz and vx == vx):
        return ST_ERROR, ERR_NAN
    if stop_rule and px > lplane:
        return ST_ESCAPED, ERR_NONE
    if step >= nmax:
        return ST_TIMEOUT, ERR_NONE
    return -1, ERR_NONE


@njit(cache=True)
def write_result(results, b, status, step, rest, err, tally, rows, nc, pos, worst, worst_id, R, flight):
    """The ball's record at its end (RESULT), less the ledger's fields."""
    out = results[b]
    out.status = status
    out.steps = step
    out.rest_steps = rest if status == ST_TRAPPED else 0
    out.error = err
    out.n_collisions = tally.collisions
    out.air_steps = tally.air_steps
    out.contact_steps = tally.contact_steps
    out.free_steps = tally.free_steps
    out.jumps = tally.jumps
    out.jumped_steps = tally.jumped_steps
    out.list_builds = tally.list_builds
    out.n_samples = rows.samples
    out.n_events = rows.events
    out.n_flights = rows.flights
    out.overflow = rows.overflow
    out.contacts_at_end = nc
    out.contacts = tally.contacts
    out.listed = tally.listed
    out.x = pos[0]
    out.y = pos[1]
    out.z = pos[2]
    out.error_value = worst / R
    out.error_partner = worst_id
    out.takeoff_x = flight.takeoff_x
