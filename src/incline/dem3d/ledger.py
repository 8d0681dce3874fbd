"""The energy ledger's charges: where each ball's energy goes, booked per dissipative channel.

Velocity Verlet changes the kinetic energy over the two half kicks around a force evaluation by
exactly dt F·v + dt T·ω at that evaluation's synchronised v, ω (the a dt/4 terms of the two halves
cancel; the run's first and last evaluations get one half each). So each dissipative part of the
force, summed per channel at an evaluation (`chan`: force and torque of each channel), is charged dt
times its power there (`lost`: J per channel). Below its cap a spring stores ½ k x²; at the cap
(Coulomb sliding, rolling friction) the whole force is the channel's, and the stored energy a spring
loses to its cap, or when its contact ends, is charged to that channel too. What is left of the
balance is the integrator's error in the conservative springs (tests/physics/test_dem3d_ledger.py),
and for the Hertz law what the tangential and rolling springs gain or lose as their stiffness follows
√δ. kernel.run_ball calls these pieces only when the ledger is on (numba compiles that case apart).
"""
import math

import numpy as np
from numba import njit

from incline.dem3d.layout import NORMAL_DASHPOT, ROLLING_DASHPOT, ROLLING_FRICTION, SLIDING, TANGENTIAL_DASHPOT

# The ledger's state, `book`, is a tuple (a tuple lives in registers; an array would cost a store and
# a load per add): (chan, lost, found, stored, n_touched).
# chan: each channel's force and torque at the current evaluation, the components a channel can have:
#   the normal dashpot's force (0-2), the tangential dashpot's force and torque (3-8), the sliding
#   force and torque (9-14), the rolling friction's torque (15-17), the rolling dashpot's (18-20).
# lost: the energy each channel has taken (J), a 5-tuple in the order of layout's channel numbers.
# found: bit q set if the last step's contact q is found again at this evaluation.
# stored: the springs' stored energy at this evaluation. n_touched: the grains touched so far.


@njit(cache=True, inline="always")
def no_forces():
    return (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@njit(cache=True, inline="always")
def new_book():
    """The ledger at the start of a run: nothing charged, nothing stored, nothing touched."""
    return no_forces(), (0.0, 0.0, 0.0, 0.0, 0.0), np.int64(0), 0.0, np.int64(0)   # typed, as in kernel.run_ball


@njit(cache=True, inline="always")
def fresh_book(book):
    """The ledger at the start of an evaluation: no channel forces yet, nothing found or stored."""
    return no_forces(), book[1], 0, 0.0, book[4]


@njit(cache=True, inline="always")
def charge(book, scale, vel):
    """Charge each channel scale times its power F·v + T·ω (its energy lost is minus its work)."""
    chan, lost, found, stored, n_touched = book
    vx, vy, vz, wx, wy, wz = vel
    (n0, n1, n2, d0, d1, d2, d3, d4, d5, s0, s1, s2, s3, s4, s5, f3, f4, f5, r3, r4, r5) = chan
    lost = (lost[0] - scale * (n0 * vx + n1 * vy + n2 * vz),
            lost[1] - scale * (d0 * vx + d1 * vy + d2 * vz + d3 * wx + d4 * wy + d5 * wz),
            lost[2] - scale * (s0 * vx + s1 * vy + s2 * vz + s3 * wx + s4 * wy + s5 * wz),
            lost[3] - scale * (f3 * wx + f4 * wy + f5 * wz),
            lost[4] - scale * (r3 * wx + r4 * wy + r5 * wz))
    return chan, lost, found, stored, n_touched


@njit(cache=True, inline="always")
def charge_half(book, scale, hdt, v, a):
    """The run's first evaluation acts over its second half kick only, the last one over its first:
    charge scale (±dt/2) times the power at v + a dt/4, the mean velocity of that half kick."""
    return charge(book, scale, (v[0] + 0.5 * hdt * a[0], v[1] + 0.5 * hdt * a[1], v[2] + 0.5 * hdt * a[2],
                                v[3] + 0.5 * hdt * a[3], v[4] + 0.5 * hdt * a[4], v[5] + 0.5 * hdt * a[5]))


@njit(cache=True, inline="always")
def normal_energy(k, delta, law):
    """Elastic energy of the normal spring at overlap delta."""
    if law == 0:
        return 0.5 * k * delta * delta
    return 0.4 * k * delta * delta * math.sqrt(delta)


@njit(cache=True, inline="always")
def kinetic(mass, inertia, vx, vy, vz, wx, wy, wz):
    return 0.5 * mass * (vx * vx + vy * vy + vz * vz) + 0.5 * inertia * (wx * wx + wy * wy + wz * wz)


@njit(cache=True, inline="always")
def charge_contact(chan, lost, s, rolling, delta, ncx, ncy, ncz, forces, e_t_old, e_r_old):
    """One contact's channels: its normal dashpot; its tangential force (the dashpot's part below the
    cap, the whole at it: sliding, which takes the stored energy the cap took too); its rolling torque
    (likewise: the rolling dashpot, or rolling friction at the cap). forces: what step.one_contact
    returned; e_t_old, e_r_old: the springs' energies at the last step (0 for a new contact).
    Returns (chan, lost, the springs' stored energy: normal, tangential and rolling; e_t, e_r)."""
    cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, fnd, slid, rmx, rmy, rmz, mx, my, mz, at_cap, krc = forces
    (n0, n1, n2, d0, d1, d2, d3, d4, d5, s0, s1, s2, s3, s4, s5, f3, f4, f5, r3, r4, r5) = chan
    l0, l1, l2, l3, l4 = lost
    fn = cfx * ncx + cfy * ncy + cfz * ncz
    n0, n1, n2 = n0 + fnd * ncx, n1 + fnd * ncy, n2 + fnd * ncz
    ktc = s.kt if s.law == 0 else s.kt * math.sqrt(delta)    # the law's k_t (∝ √δ for hertz)
    e_t = 0.5 * ktc * (xx * xx + xy * xy + xz * xz)
    if slid:     # at the cap the whole tangential force slides, and the energy the cap took is lost
        s0, s1, s2 = s0 + (cfx - fn * ncx), s1 + (cfy - fn * ncy), s2 + (cfz - fn * ncz)
        s3, s4, s5 = s3 + ctx, s4 + cty, s5 + ctz
        l2 += e_t_old - e_t
    else:        # below it, the dashpot's part of F_t = -k_t ξ - η_t v_t
        dfx = cfx - fn * ncx + ktc * xx
        dfy = cfy - fn * ncy + ktc * xy
        dfz = cfz - fn * ncz + ktc * xz
        R = s.R
        d0, d1, d2 = d0 + dfx, d1 + dfy, d2 + dfz
        d3 += -R * (ncy * dfz - ncz * dfy)
        d4 += -R * (ncz * dfx - ncx * dfz)
        d5 += -R * (ncx * dfy - ncy * dfx)
    stored = normal_energy(s.k, delta, s.law) + e_t
    e_r = 0.0
    if rolling:
        e_r = 0.5 * (mx * mx + my * my + mz * mz) / krc if krc > 0.0 else 0.0
        if at_cap:
            f3, f4, f5 = f3 + rmx, f4 + rmy, f5 + rmz
            l3 += e_r_old - e_r
        else:
            r3, r4, r5 = r3 + (rmx - mx), r4 + (rmy - my), r5 + (rmz - mz)
    return ((n0, n1, n2, d0, d1, d2, d3, d4, d5, s0, s1, s2, s3, s4, s5, f3, f4, f5, r3, r4, r5),
            (l0, l1, l2, l3, l4), stored, e_t, e_r)


@njit(cache=True, inline="always")
def charge_one(book, touched, tab_xi, old, new, q, c, pid, s, rolling, delta, ncx, ncy, ncz, forces):
    """Contact c's charges (charge_contact), from its springs' energies at the last step (slots 6, 7 of
    row q, -1 for a new contact) to this step's (row c); its grain counted the first time it is touched;
    slot q marked found again."""
    chan, lost, found, stored, n_touched = book
    e_t = e_r = 0.0
    if q >= 0:
        e_t, e_r = tab_xi[old, q, 6], tab_xi[old, q, 7]
    chan, lost, stored_c, e_t, e_r = charge_contact(chan, lost, s, rolling, delta, ncx, ncy, ncz, forces, e_t, e_r)
    tab_xi[new, c, 6], tab_xi[new, c, 7] = e_t, e_r
    n_touched = first_touch(touched, n_touched, pid, q >= 0)
    found |= (1 << q) if q >= 0 else 0
    return chan, lost, found, stored + stored_c + e_r, n_touched


@njit(cache=True, inline="always")
def stored_energy(book):
    """The springs' stored energy at the evaluation just charged."""
    return book[3]


@njit(cache=True, inline="always")
def charge_ended(book, tab_xi, old, n_old):
    """A contact of the last step not found again (bit q of found clear) takes its springs' stored
    energy (slots 6, 7 of its row) with it: to sliding and to rolling friction."""
    chan, lost, found, stored, n_touched = book
    l0, l1, l2, l3, l4 = lost
    for q in range(n_old):
        e_t = tab_xi[old, q, 6]    # read on every path: see kernel.run_ball on arrays in pieces
        e_r = tab_xi[old, q, 7]
        if not (found >> q) & 1:
            l2 += e_t
            l3 += e_r
    return chan, (l0, l1, l2, l3, l4), found, stored, n_touched


@njit(cache=True, inline="always")
def first_touch(touched, n_touched, pid, carried):
    """Count a grain the first time the ball touches it (touched has a slot for grain 0 even on a bed
    without grains; the base and the sheet are not grains)."""
    g = max(pid, 0)
    seen = touched[g]
    fresh = not (carried or pid < 0 or seen)
    touched[g] = seen or fresh
    return n_touched + 1 if fresh else n_touched


@njit(cache=True, inline="always")
def off_sheet(was_on_sheet, on_sheet, sheet, mass, inertia, pos, vel):
    """The ball's kinetic energy and place (x, z) when it last left the launch sheet."""
    if was_on_sheet and not on_sheet:
        vx, vy, vz, wx, wy, wz = vel
        return kinetic(mass, inertia, vx, vy, vz, wx, wy, wz), pos[0], pos[2]
    return sheet


@njit(cache=True, inline="always")
def charge_step(book, dt, was_on_sheet, on_sheet, sheet, mass, inertia, pos, vel):
    """A whole step's charge, dt times each channel's power at the synchronised velocity; and the
    ball's kinetic energy and place if it has just left the launch sheet."""
    return charge(book, dt, vel), off_sheet(was_on_sheet, on_sheet, sheet, mass, inertia, pos, vel)


@njit(cache=True)
def write_ledger(results, b, s, p0, v0, w0, pos, vel, book, stored_start, sheet, flight):
    """The ledger's fields of the ball's record (zeros in the channels when the ledger is off); pos, vel:
    the ball's end; sheet: off_sheet's (kinetic energy, x, z); flight: layout.Flight."""
    _, lost, _, stored, n_touched = book
    px, py, pz = pos
    vx, vy, vz, wx, wy, wz = vel
    out = results[b]
    out.kinetic_start = kinetic(s.mass, s.inertia, v0[0], v0[1], v0[2], w0[0], w0[1], w0[2])
    out.kinetic_end = kinetic(s.mass, s.inertia, vx, vy, vz, wx, wy, wz)
    out.gravity_work = s.mass * (s.gx * (px - p0[0]) + s.gy * (py - p0[1]) + s.gz * (pz - p0[2]))
    out.elastic_start = stored_start
    out.elastic_end = stored
    out.loss_normal_dashpot = lost[NORMAL_DASHPOT]
    out.loss_tangential_dashpot = lost[TANGENTIAL_DASHPOT]
    out.loss_sliding = lost[SLIDING]
    out.loss_rolling_friction = lost[ROLLING_FRICTION]
    out.loss_rolling_dashpot = lost[ROLLING_DASHPOT]
    out.kinetic_off_sheet, out.x_off_sheet, out.z_off_sheet = sheet[0], sheet[1], sheet[2]
    out.n_flights_long = flight.n_long
    out.flight_long_length = flight.long_length
    out.n_grains_touched = n_touched
