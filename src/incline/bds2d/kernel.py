"""One disk's event loop down its line, and the parallel loop over a batch's disks (numba, private).

Public: Model, BALL, TRACE, _simulate, _run_many.
The loop alternates flights (incline.bds2d.flight), motion in contact and collisions
(incline.bds2d.contact), growing the line lazily ahead of the disk, until the stop test traps it, it
reaches the line's end or a limit ends the run. Each disk's record is one element of a BALL array;
a trace records its state after every event in a TRACE array.
"""
import math
from collections import namedtuple

import numpy as np
from numba import njit, prange

from incline.records import ERROR, ESCAPED, TIMEOUT, TRAPPED

from .contact import _arc_step, _collide, _slide_step
from .envelope import _build_profile
from .flight import ESCAPE, MISSED, NEED_MORE, TLIMIT, _next_contact
from .line import _grow_line
from .state import ARC, ERR_MAX_EVENTS, ERR_MISSED, ERR_NAN, ERR_NONE, ERR_T_MAX, FLIGHT, SLIDE, Ball

INF = np.inf

# The run's constants: the line (r_min, r_max, fraction, length; m), the disk's radius R and the sheet's
# height hs (m), the slope theta (rad), the launch speed V_i (m/s) and the engine's Params.
Model = namedtuple("Model", "r_min r_max fraction length R hs theta V_i e_n mu g v_contact t_max max_events")

# One disk's record. x, z: final centre (m); t: stop time, t_air: time in flight (s); dissipated, work:
# energy dissipated and work of gravity, ke0, ke1: kinetic energy at the start and the end (J/kg);
# status (incline.records), error (state.ERR_*), n_collisions, n_events, n_arcs, n_records (trace).
BALL = np.dtype([("x", np.float64), ("z", np.float64), ("t", np.float64), ("t_air", np.float64),
                 ("dissipated", np.float64), ("work", np.float64), ("ke0", np.float64), ("ke1", np.float64),
                 ("status", np.int64), ("error", np.int64), ("n_collisions", np.int64),
                 ("n_events", np.int64), ("n_arcs", np.int64), ("n_records", np.int64)])
# One traced event: the state after it, the motion that follows (mode; -1 at the end) and, for a
# collision, the grain hit (-1 base, -2 sheet; -3 for other events).
TRACE = np.dtype([("t", np.float64), ("x", np.float64), ("z", np.float64), ("vx", np.float64),
                  ("vz", np.float64), ("mode", np.int64), ("grain", np.int64), ("collision", np.bool_)])
NO_GRAIN = -3
ZENO_EVENTS = 200   # zero-time events in a row that mean the disk is caught in a V


@njit(cache=True)
def _extend(gx, gr, n_all, state, x_end, x_need, x_total, offset, model):
    """Grow the line to x_need (absolute), and rebuild the ball's profile (line coordinates)."""
    gx, gr, n_all, state, x_end = _grow_line(gx, gr, n_all, state, x_end, model.r_min, model.r_max,
                                             model.fraction, min(x_total, x_need))
    complete = x_end >= x_total
    lx = np.empty(n_all)
    lr = np.empty(n_all)
    nl = 0
    for k in range(n_all):
        if gx[k] - gr[k] >= offset:
            lx[nl] = gx[k] - offset
            lr[nl] = gr[k]
            nl += 1
    # np.int64 (and np.bool_ in _simulate) around values numba may type as literals: a literal argument
    # compiles a specialization of its own (three of _build_profile; benchmarks/kernel_compile.py)
    prof = _build_profile(lx, lr, np.int64(nl), model.R, model.hs, model.length, model.theta, complete,
                          model.r_min, model.r_max)
    return gx, gr, n_all, state, x_end, complete, prof


@njit(cache=True, inline="always")
def _stop_test(ball, piece, basins, g, ct, st):
    """Is the disk, on piece `piece`, trapped? (trapped, its basin j, its energy E per unit mass).

    Energy only leaves at collisions, so a disk whose energy (kinetic plus g × height) is below both
    rims of its basin can never leave it, and the basin's valley is the only rest point inside.
    """
    x = ball.x
    j = piece.basin
    if not math.isnan(piece.top_x) and x >= piece.top_x:
        j += 1
    E = 0.5 * (ball.vx * ball.vx + ball.vz * ball.vz) + g * (ball.z * ct - x * st)
    rim = min(basins[j].rim_left, basins[j].rim_right)
    return E < g * rim, j, E


@njit(cache=True, inline="always")
def _record(rec, n, t, ball, mode, grain, collision):
    """Write the state into rec[n] while there is room; the count of records."""
    if n < rec.size:
        r = rec[n]
        r.t = t
        r.x = ball.x
        r.z = ball.z
        r.vx = ball.vx
        r.vz = ball.vz
        r.mode = mode
        r.grain = grain
        r.collision = collision
        return n + 1
    return n


@njit(cache=True)
def _simulate(seed, offset, fixed_x, fixed_r, model, start, out, rec):
    """One ball down its line into the record out (a BALL element); rec (TRACE) receives its events."""
    theta, g, R, r_max, length, t_max = model.theta, model.g, model.R, model.r_max, model.length, model.t_max
    st = math.sin(theta)
    ct = math.cos(theta)
    ax = g * st
    az = -g * ct
    gc = g * ct
    margin = 2.0 * (R + r_max) + 1.0e-3
    x_total = offset + length + margin + 2.0 * (R + r_max)
    # the line grows lazily (doubling) ahead of the ball; grains left of the offset lie under the
    # sheet and are dropped
    if fixed_x.size > 0:
        # an explicit line (e.g. a regular one), complete from the start
        gx = fixed_x.copy()
        gr = fixed_r.copy()
        n_all = gx.size
        x_end = INF
        state = np.uint64(seed)
        complete = True
        prof = _build_profile(gx, gr, n_all, R, model.hs, length, theta, np.bool_(True), model.r_min, r_max)
    else:
        gx = np.empty(256)
        gr = np.empty(256)
        gx, gr, n_all, state, x_end, complete, prof = _extend(
            gx, gr, np.int64(0), np.uint64(seed), 0.0, offset + 0.005 + margin, x_total, offset, model)
    pieces, basins, valid_x = prof

    # launch: sliding on the sheet at V_i, arriving at its edge (or at a grain poking above it)
    ball = Ball(SLIDE, 0, min(0.0, pieces[0].xb), model.hs + R, model.V_i, 0.0, 0.0, 0.0)
    if start.size == 4:
        # a given free state (tests): x, z, vx, vz
        m = 0
        while m + 1 < pieces.size and start[0] >= pieces[m].xb:
            m += 1
        ball = Ball(FLIGHT, m, start[0], start[1], start[2], start[3], 0.0, 0.0)
    H0 = ball.z * ct - ball.x * st
    ke0 = 0.5 * (ball.vx * ball.vx + ball.vz * ball.vz)
    t = 0.0
    t_air = 0.0
    diss = 0.0
    n_coll = 0
    n_arc = 0
    nev = 0
    n_zero = 0
    status = -1
    err = ERR_NONE
    nrec = 0
    x_req = -INF
    while True:
        nev += 1
        if nev > model.max_events:
            status = TIMEOUT
            err = ERR_MAX_EVENTS
            break
        if (max(ball.x, x_req) + margin > valid_x) and not complete:
            x_need = offset + max(2.0 * (x_end - offset), max(ball.x, x_req) + 4.0 * margin)
            gx, gr, n_all, state, x_end, complete, prof = _extend(gx, gr, n_all, state, x_end, x_need, x_total,
                                                                  offset, model)
            pieces, basins, valid_x = prof
            nev -= 1
            continue
        if ball.mode == FLIGHT:
            outcome, dt, mh = _next_contact(ball.x, ball.z, ball.vx, ball.vz, ball.m, t_max - t, ax, az, g, gc,
                                            R, pieces, valid_x)
            if outcome == NEED_MORE:
                x_req = pieces[mh].xb + margin
                nev -= 1
                continue
            x = ball.x + dt * (ball.vx + 0.5 * ax * dt)
            z = ball.z + dt * (ball.vz + 0.5 * az * dt)
            ball = Ball(ball.mode, mh, x, z, ball.vx + ax * dt, ball.vz + az * dt, ball.psi, ball.om)
            t += dt
            t_air += dt
            collided = mh
            if outcome == ESCAPE:
                status = ESCAPED
                ball = Ball(ball.mode, mh, length, z, ball.vx, ball.vz, ball.psi, ball.om)
            elif outcome == TLIMIT:
                status = TIMEOUT
                err = ERR_T_MAX
            elif outcome == MISSED:
                status = ERROR
                err = ERR_MISSED
        elif ball.mode == ARC:
            ball, t, dt, collided, status, err = _arc_step(ball, t, t_max, theta, g, length, pieces)
        else:
            ball, t, dt, collided, status, err = _slide_step(ball, t, t_max, theta, g, ax, length, pieces)
        if status >= 0:
            break
        n_zero = n_zero + 1 if dt == 0.0 else 0
        if n_zero > ZENO_EVENTS:
            # caught in a V: the ball stops in the corner
            diss += 0.5 * (ball.vx * ball.vx + ball.vz * ball.vz)
            ball = Ball(ball.mode, ball.m, ball.x, ball.z, 0.0, 0.0, ball.psi, ball.om)
            n_zero = 0
        if collided >= 0:
            n_coll += 1
            ball, lost, arcs = _collide(ball, pieces[collided], model.e_n, model.mu, model.v_contact, g, theta,
                                        ax, az)
            diss += lost
            n_arc += arcs
            nrec = _record(rec, nrec, t, ball, ball.mode, pieces[collided].grain, True)
            trapped, j, E = _stop_test(ball, pieces[ball.m], basins, g, ct, st)
            if ball.mode == SLIDE and ball.vx == 0.0 and ax == 0.0:
                # at rest on a level flat (θ = 0), where every point is a rest point: _slide_step stops it here
                trapped = False
            if trapped and basins[j].right_top_x + margin > valid_x and not complete:
                x_req = basins[j].right_top_x   # a grain still to come could lower the basin's right rim
            elif trapped and not math.isnan(basins[j].valley_x):
                Hv = basins[j].valley_z * ct - basins[j].valley_x * st
                diss += E - g * Hv
                ball = Ball(ball.mode, ball.m, basins[j].valley_x, basins[j].valley_z, 0.0, 0.0, ball.psi, ball.om)
                status = TRAPPED
                break
        else:
            nrec = _record(rec, nrec, t, ball, ball.mode, NO_GRAIN, False)
        if not (math.isfinite(ball.x) and math.isfinite(ball.vx) and math.isfinite(ball.vz)):
            status = ERROR
            err = ERR_NAN
            break
    nrec = _record(rec, nrec, t, ball, -1, NO_GRAIN, False)
    out.x = ball.x
    out.z = ball.z
    out.t = t
    out.t_air = t_air
    out.dissipated = diss
    out.work = g * (H0 - (ball.z * ct - ball.x * st))
    out.ke0 = ke0
    out.ke1 = 0.5 * (ball.vx * ball.vx + ball.vz * ball.vz)
    out.status = status
    out.error = err
    out.n_collisions = n_coll
    out.n_events = nev
    out.n_arcs = n_arc
    out.n_records = nrec


@njit(cache=True, parallel=True)
def _run_many(seeds, offsets, fixed_x, fixed_r, model, out):
    no_start = np.empty(0)
    no_trace = np.empty(0, dtype=TRACE)
    for b in prange(seeds.size):
        _simulate(seeds[b], offsets[b], fixed_x, fixed_r, model, no_start, out[b], no_trace)
