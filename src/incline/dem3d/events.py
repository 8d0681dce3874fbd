"""What a run records as it goes and when it ends: the sampled state, the contacts that begin, the
flights (and the flight statistics: flights of at least flight_min), the step counts, the numerical
failures, the stop rules, and the ball's record at its end (layout.RESULT, less the ledger's fields,
which ledger.write_ledger writes).
"""
from numba import njit

from incline.dem3d.layout import BASE, ERR_NAN, ERR_NONE, ERR_OVERLAP, ST_ERROR, ST_ESCAPED, ST_TIMEOUT, ST_TRAPPED


@njit(cache=True, inline="always")
def record(samples, i, t, px, py, pz, vx, vy, vz, wx, wy, wz):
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
def contact_begins(n_e, overflow, n_coll, capacity, pid):
    """A new contact: a collision unless it is with the sheet, and an event (t, x, partner) in the
    row returned while the events table has room (else -1, and overflow if it records at all).
    Returns (row or -1, n_e, overflow, n_coll)."""
    if pid >= BASE:
        n_coll += 1
    if n_e < capacity:
        return n_e, n_e + 1, overflow, n_coll
    if capacity > 0:
        overflow = 1
    return -1, n_e, overflow, n_coll


@njit(cache=True, inline="always")
def count_step(nc, contact_steps, free_steps, air_steps):
    if nc > 0:
        return contact_steps + 1, free_steps, air_steps
    return contact_steps, free_steps + 1, air_steps + 1


@njit(cache=True, inline="always")
def flight_log(n_f, overflow, capacity, had, nc, t, px, takeoff_t, takeoff_x, n_long, long_length, flight_min):
    """Takeoff (the last contact ended) and landing (the first contact after a flight): the flight
    (takeoff time, landing time, x distance) goes in the row returned while the flights table has
    room (else -1), and the statistics count flights of at least flight_min.
    Returns (row or -1, n_f, overflow, takeoff_t, takeoff_x, n_long, long_length)."""
    row = -1
    if had > 0 and nc == 0:
        takeoff_t = t
        takeoff_x = px
    elif had == 0 and nc > 0:
        if px - takeoff_x >= flight_min:
            n_long += 1
            long_length += px - takeoff_x
        if capacity > 0:
            if n_f < capacity:
                row = n_f
                n_f += 1
            else:
                overflow = 1
    return row, n_f, overflow, takeoff_t, takeoff_x, n_long, long_length


@njit(cache=True, inline="always")
def failure(px, py, pz, vx, vy, vz, wx, wy, wz, worst, omax):
    """A non-finite state, or an overlap beyond omax: the error code (ERR_NONE if neither)."""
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
def write_result(results, b, status, step, rest, err, n_coll, air_steps, contact_steps, free_steps, jumps,
                 jumped, n_rebuild, n_s, n_e, n_f, overflow, nc, n_contacts, n_listed, px, py, pz, worst, worst_id,
                 R, takeoff_x):
    """The ball's record at its end (RESULT), less the ledger's fields."""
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
    out.contacts = n_contacts
    out.listed = n_listed
    out.x = px
    out.y = py
    out.z = pz
    out.error_value = worst / R
    out.error_partner = worst_id
    out.takeoff_x = takeoff_x
