"""One time step's mechanics, as numba pieces of scalars (and the contact arrays they fill): the half
kicks and the drift of velocity Verlet, the contacts at the new position (the listed grains, the flat
base, the launch sheet), the springs each contact carries over from the last step, the force and
torques of one contact (contact.py's law with its rolling stiffness), the accelerations, and whether
the static hold's springs have moved. kernel.run_ball calls them in order; docs/kernel.md lists them.

Integration is velocity Verlet. Positional forces see the new positions; the dashpots see the
predicted velocity v + a dt, and the tangential springs grow by the half-step slip velocity times dt
(the midpoint rule, the same displacement velocity Verlet gives the centre).
"""
import math

import numpy as np
from numba import njit

from incline.dem3d.contact import contact_force, rolling_torque
from incline.dem3d.layout import MAXC


@njit(cache=True, inline="always")
def run_constants(s):
    """What a run derives from its Setup once: dt, dt/2, R, 1/m, 1/I, |g|, rolling resistance on, v_stop²,
    the steps a trapped ball must rest (and be held: 0 for no static hold, which needs the rolling cap;
    api.setup says why it cannot catch a rolling ball), the largest overlap allowed, and the squared move
    that rebuilds the neighbour list (half its skin)."""
    dt = s.dt
    rolling = s.mu_roll > 0.0
    rest_need = int(math.ceil(s.t_rest / dt - 1e-9))
    hold_need = int(math.ceil(s.t_hold / dt - 1e-9)) if (rolling and s.t_hold > 0.0) else 0
    gnorm = math.sqrt(s.gx * s.gx + s.gy * s.gy + s.gz * s.gz)
    return (dt, 0.5 * dt, s.R, 1.0 / s.mass, 1.0 / s.inertia, gnorm, rolling, s.v_stop * s.v_stop, rest_need,
            hold_need, s.overlap_max * s.R, (0.5 * s.skin) ** 2)


@njit(cache=True, inline="always")
def work_arrays(list_cap):
    """The arrays a run fills: the neighbour list (x, y, z, r, grain index; list_cap long), the contacts
    of a step (normal, overlap, lever arm, partner; MAXC long), and the spring tables, rows 0 and 1 the
    last step's and this step's: per contact its partner (tab_id) and its tangential and rolling springs
    and their energies (tab_xi)."""
    lx, ly, lz, lr = np.empty(list_cap), np.empty(list_cap), np.empty(list_cap), np.empty(list_cap)
    lid = np.empty(list_cap, dtype=np.int64)
    cnx, cny, cnz, cdl, clv = np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC), np.empty(MAXC)
    cid = np.empty(MAXC, dtype=np.int64)
    return (lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, clv, cid, np.zeros((2, MAXC), dtype=np.int64),
            np.zeros((2, MAXC, 8)))


@njit(cache=True, inline="always")
def kick(v, a, hdt):
    """Half a step of the accelerations: v + a dt/2, ω + α dt/2 (v = (v, ω), a = (a, α))."""
    return (v[0] + hdt * a[0], v[1] + hdt * a[1], v[2] + hdt * a[2],
            v[3] + hdt * a[3], v[4] + hdt * a[4], v[5] + hdt * a[5])


@njit(cache=True, inline="always")
def drift(p, h, dt):
    """A whole step at the half-step velocity."""
    return p[0] + dt * h[0], p[1] + dt * h[1], p[2] + dt * h[2]


@njit(cache=True, inline="always")
def accelerations(total, inv_m, inv_i, gx, gy, gz):
    """The ball's acceleration (contact forces and gravity) and angular acceleration (the contacts'
    tangential torques plus their rolling torques); total: add_forces' sums."""
    fx, fy, fz, tx, ty, tz, rtx, rty, rtz = total
    return (fx * inv_m + gx, fy * inv_m + gy, fz * inv_m + gz,
            (tx + rtx) * inv_i, (ty + rty) * inv_i, (tz + rtz) * inv_i)


@njit(cache=True, inline="always")
def moved_beyond(p, at, rebuild2):
    """Whether the centre has moved from where the neighbour list was built (at) by more than half its skin."""
    ddx = p[0] - at[0]
    ddy = p[1] - at[1]
    ddz = p[2] - at[2]
    return ddx * ddx + ddy * ddy + ddz * ddz > rebuild2


@njit(cache=True, inline="always")
def grain_contacts(px, py, pz, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv):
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


@njit(cache=True, inline="always")
def sheet_contact(px, pz, top, R):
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
def put_contact(cnx, cny, cnz, cdl, cid, clv, i, nx_, ny_, nz_, delta, pid, lever):
    """Contact i of the contact arrays: normal, overlap, partner, rolling lever arm."""
    cnx[i] = nx_
    cny[i] = ny_
    cnz[i] = nz_
    cdl[i] = delta
    cid[i] = pid
    clv[i] = lever


@njit(cache=True, inline="always")
def wall_contacts(px, pz, R, top, sheet, nn):
    """The flat base and the launch sheet, when the ball touches them and nn contacts leave room:
    (on the base, on the sheet, the sheet's n_x, n_z and overlap)."""
    on_base = pz < R and nn < MAXC
    if on_base:
        nn += 1
    on_sheet, snx, snz, sdl = False, 0.0, 1.0, 0.0
    if sheet and px < R and pz > top and nn < MAXC:
        on_sheet, snx, snz, sdl = sheet_contact(px, pz, top, R)
    return on_base, on_sheet, snx, snz, sdl


@njit(cache=True, inline="always")
def carried_slot(tab_id, old, n_old, pid, c):
    """The slot of the last step's contact with partner pid, or -1: the contact is new. Slot c is tried
    first: while no contact begins or ends, a step finds its contacts in the last step's order. A partner
    holds one slot (a grain touched twice, through the periodic strip, needs a strip narrower than
    2 (R + r)), so this is the slot the search finds (one exit: see kernel.run_ball on arrays in pieces)."""
    q = c if c < n_old and tab_id[old, c] == pid else -1
    if q < 0:
        for k in range(n_old):
            hit = tab_id[old, k] == pid
            if hit and q < 0:
                q = k
    return q


@njit(cache=True, inline="always")
def carried_springs(tab_xi, old, q):
    """The tangential and rolling springs of the last step's contact in slot q; zero for a new contact
    (q = -1). (The table is read on every path.)"""
    qq = max(q, 0)
    xx, xy, xz = tab_xi[old, qq, 0], tab_xi[old, qq, 1], tab_xi[old, qq, 2]
    mx, my, mz = tab_xi[old, qq, 3], tab_xi[old, qq, 4], tab_xi[old, qq, 5]
    if q < 0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    return xx, xy, xz, mx, my, mz


@njit(cache=True, inline="always")
def keep_springs(tab_id, tab_xi, new, c, pid, forces):
    """Contact c's partner and its springs after this step (what one_contact returned), for the next
    step's carried_slot and carried_springs. (Without rolling resistance the rolling spring stays zero.)"""
    tab_id[new, c] = pid
    tab_xi[new, c, 0], tab_xi[new, c, 1], tab_xi[new, c, 2] = forces[6], forces[7], forces[8]
    tab_xi[new, c, 3], tab_xi[new, c, 4], tab_xi[new, c, 5] = forces[14], forces[15], forces[16]


@njit(cache=True, inline="always")
def no_forces():
    return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


@njit(cache=True, inline="always")
def add_forces(total, forces):
    """The running sums of the contacts' force, tangential torque and rolling torque, plus one contact's."""
    fx, fy, fz, tx, ty, tz, rtx, rty, rtz = total
    cfx, cfy, cfz, ctx, cty, ctz, _, _, _, _, _, rmx, rmy, rmz, _, _, _, _, _ = forces
    return fx + cfx, fy + cfy, fz + cfz, tx + ctx, ty + cty, tz + ctz, rtx + rmx, rty + rmy, rtz + rmz


@njit(cache=True, inline="always")
def one_contact(s, rolling, ncx, ncy, ncz, delta, lever, is_new, u, h, springs, dts):
    """The force and torques of one contact: normal spring-dashpot, tangential spring with its Coulomb
    cap (contact.contact_force), and, with rolling resistance on, the rolling spring with its cap
    (contact.rolling_torque) at the law's rolling stiffness. u, h: the predicted and half-step velocities
    (v and ω); springs: the tangential and rolling springs carried over (carried_springs). Returns force
    (3), tangential torque (3), tangential spring (3), the normal dashpot's part of F_n, whether the
    tangential force sits at its cap, rolling torque (3), rolling spring (3), whether it sits at its cap,
    and its stiffness."""
    ux, uy, uz, uwx, uwy, uwz = u
    hx, hy, hz, hwx, hwy, hwz = h
    xx, xy, xz, mx, my, mz = springs
    cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, fnd, slid = contact_force(
        ncx, ncy, ncz, delta, is_new, ux, uy, uz, uwx, uwy, uwz, hx, hy, hz,
        hwx, hwy, hwz, xx, xy, xz, s.R, s.k, s.eta, s.kt, s.etat, s.mu, s.law, s.clip, dts)
    rmx = rmy = rmz = 0.0
    at_cap = False
    krc = 0.0
    if rolling:
        fn = cfx * ncx + cfy * ncy + cfz * ncz
        kf = 1.0 if s.law == 0 else 1.5 * math.sqrt(delta)   # tangent stiffness / k
        krc = s.kr0 * kf * lever * lever
        rmx, rmy, rmz, mx, my, mz, at_cap = rolling_torque(
            ncx, ncy, ncz, fn, uwx, uwy, uwz, hwx, hwy, hwz, mx, my, mz, lever,
            krc, s.cr0 * math.sqrt(kf) * lever, s.mu_roll, dts)
    return (cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, fnd, slid,
            rmx, rmy, rmz, mx, my, mz, at_cap, krc)


@njit(cache=True, inline="always")
def mobilised(s, ncx, ncy, ncz, lever, is_new, forces):
    """Whether a contact breaks the static hold: no load, new, or a spring at (within 1e-9 of) its cap
    (api.setup says why a ball held by springs below their caps is trapped, not rolling). forces: what
    one_contact returned."""
    cfx, cfy, cfz, mx, my, mz = forces[0], forces[1], forces[2], forces[14], forces[15], forces[16]
    near = 1.0 - 1e-9
    fn = cfx * ncx + cfy * ncy + cfz * ncz
    mmax = s.mu_roll * lever * fn
    ftx = cfx - fn * ncx
    fty = cfy - fn * ncy
    ftz = cfz - fn * ncz
    flim = s.mu * fn
    return (fn <= 0.0 or is_new
            or mx * mx + my * my + mz * mz >= near * mmax * mmax
            or ftx * ftx + fty * fty + ftz * ftz >= near * flim * flim)
