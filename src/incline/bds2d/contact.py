"""Motion in contact with the profile, and the collision rule that starts or ends it.

Public (numba): _arc_step, _slide_step, _collide, _arc_time.
On an arc the disk slides without friction, ψ̈ = g sin(ψ + θ)/ρ with ρ = R + r: the energy integral gives
ψ̇ at every angle, and the time between angles is an elliptic integral, evaluated in closed form
(Carlson's R_F), so arcs are exact. It detaches when the normal force vanishes, g cos(ψ + θ) = ρ ψ̇²
(from rest at the top: cos = 2/3); it turns back where ψ̇ = 0; at the arc's end it meets the next piece.
A collision reverses the normal velocity times e_n; the tangential velocity loses at most
μ (1 + e_n) |v_n| (Coulomb sliding during the impulse; rotation ignored). Below v_contact the outgoing
normal speed is set to zero and the disk stays in contact.

Each step returns (ball, t, dt, collided, status, err): the new state, the time after the step, its
duration, the piece to collide with (-1 if none), and status -1 to go on or the run's final status.
"""
import math

import numpy as np
from numba import njit

from incline.records import ERROR, ESCAPED, TIMEOUT, TRAPPED

from .envelope import ARC_PIECE, FLAT_PIECE, GRAIN_SHEET
from .flight import _time_to
from .state import ARC, ERR_MISSED, ERR_NONE, ERR_STUCK, ERR_T_MAX, FLIGHT, SLIDE, Ball

INF = np.inf


@njit(cache=True)
def _rf(x, y, z):
    """Carlson's symmetric elliptic integral R_F (duplication; relative error ~1e-16); x, y, z >= 0, one 0 at most."""
    for _ in range(200):
        A = (x + y + z) / 3.0
        dx = 1.0 - x / A
        dy = 1.0 - y / A
        dz = 1.0 - z / A
        if max(abs(dx), abs(dy), abs(dz)) < 1e-3:
            e2 = dx * dy - dz * dz
            e3 = dx * dy * dz
            return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / math.sqrt(A)
        sx = math.sqrt(x)
        sy = math.sqrt(y)
        sz = math.sqrt(z)
        lam = sx * (sy + sz) + sy * sz
        x = 0.25 * (x + lam)
        y = 0.25 * (y + lam)
        z = 0.25 * (z + lam)
    return np.nan


@njit(cache=True)
def _arc_time(phi0, phi1, C, B):
    """Time to slide monotonically from φ0 to φ1 on an arc, with ψ̇² = C + 2B sin²(φ/2), B = 2g/ρ.

    t = ∫ dφ/|ψ̇| = 2 ∫ du / sqrt((1-u²)(C + 2B u²)), u = sin(φ/2): Carlson R_F in closed form
    (C > 0: over the top; C < 0: with a turning point at u*² = -C/2B; C ≈ 0: the separatrix).
    The separatrix's log form holds where C is negligible against 2B u² at both ends; an end at the top
    (u = 0) with C = 0 exactly is the unstable equilibrium, reached or left only after an infinite time.
    """
    if phi0 == phi1:
        return 0.0
    u0 = math.sin(0.5 * phi0)
    u1 = math.sin(0.5 * phi1)
    b2 = 2.0 * B
    # |C| < 1e-13 2B u² at both ends, written so that nothing underflows for u down to 1e-323
    if 3.2e6 * math.sqrt(abs(C) / b2) < min(abs(u0), abs(u1)):
        a0 = abs(u0)
        a1 = abs(u1)
        l0 = math.log(a0 / (1.0 + math.sqrt(1.0 - a0 * a0)))
        l1 = math.log(a1 / (1.0 + math.sqrt(1.0 - a1 * a1)))
        return 2.0 / math.sqrt(b2) * abs(l1 - l0)
    if C == 0.0:
        return INF
    if C > 0.0:
        g0 = u0 * _rf(C * (1.0 - u0 * u0), C + b2 * u0 * u0, C)
        g1 = u1 * _rf(C * (1.0 - u1 * u1), C + b2 * u1 * u1, C)
        return 2.0 * abs(g1 - g0)
    us2 = -C / b2   # = sin²(φ*/2) < 1: arcs are caps, |φ| < π
    w0 = math.sqrt(max(u0 * u0 - us2, 0.0) / (1.0 - us2))
    w1 = math.sqrt(max(u1 * u1 - us2, 0.0) / (1.0 - us2))
    h0 = w0 * _rf(us2 * (1.0 - w0 * w0), us2 + (1.0 - us2) * w0 * w0, us2)
    h1 = w1 * _rf(us2 * (1.0 - w1 * w1), us2 + (1.0 - us2) * w1 * w1, us2)
    return 2.0 / math.sqrt(b2) * abs(h1 - h0)


@njit(cache=True, inline="always")
def _arc_step(ball, t, t_max, theta, g, length, pieces):
    """Slide along the arc of piece ball.m to its next event: its end, a turning point or detachment."""
    m, psi, om = ball.m, ball.psi, ball.om
    p = pieces[m]
    rr = p.rho
    B = 2.0 * g / rr
    phi = psi + theta
    if om > 0.0:
        s = 1.0
    elif om < 0.0:
        s = -1.0
    else:
        sp = math.sin(phi)
        if sp > 0.0:
            s = 1.0
        elif sp < 0.0:
            s = -1.0
        else:
            return ball, t, 0.0, -1, TIMEOUT, ERR_STUCK
    psi_end = p.psib if s > 0.0 else p.psia
    cphi = math.cos(phi)
    C = om * om - 2.0 * B * math.sin(0.5 * phi) ** 2
    if s * phi < 0.0:
        ctn = cphi + rr * om * om / (2.0 * g)
        # C > 0: it passes the top, even where the kinetic energy is below cos φ's resolution (ctn = 1)
        if ctn <= 1.0 and C <= 0.0:
            psi_ev = math.copysign(math.acos(ctn), phi) - theta
            ev_kind = 1
        else:
            cd = (rr * om * om + 2.0 * g * cphi) / (3.0 * g)
            psi_ev = s * math.acos(min(cd, 1.0)) - theta
            ev_kind = 2
    else:
        cd = (rr * om * om + 2.0 * g * cphi) / (3.0 * g)
        psi_ev = s * math.acos(min(cd, 1.0)) - theta
        ev_kind = 2
    # ev: 0 end of the piece, 1 turning point, 2 detachment
    if s * (psi_ev - psi_end) < 0.0:
        ev = ev_kind
        psi1 = psi_ev
    else:
        ev = 0
        psi1 = psi_end
    dt = _arc_time(phi, psi1 + theta, C, B)
    if dt == INF:
        # creeping up to (or off) the top on the separatrix: at rest on an unstable top
        return ball, t, 0.0, -1, TIMEOUT, ERR_STUCK
    if t + dt > t_max:
        return ball, t, dt, -1, TIMEOUT, ERR_T_MAX
    t += dt
    psi = psi1
    if ev == 1:
        om = 0.0
    else:
        w2 = C + 2.0 * B * math.sin(0.5 * (psi + theta)) ** 2
        om = s * math.sqrt(max(w2, 0.0))
    sn = math.sin(psi)
    cs = math.cos(psi)
    x = p.cx + rr * sn
    z = p.cz + rr * cs
    vx = rr * om * cs
    vz = -rr * om * sn
    mode = ball.mode
    collided = -1
    if ev == 2:
        mode = FLIGHT
    elif ev == 0:
        mn = m + 1 if s > 0.0 else m - 1
        if mn < 0 or mn >= pieces.size:
            return Ball(mode, m, x, z, vx, vz, psi, om), t, dt, -1, ERROR, ERR_MISSED
        q = pieces[mn]
        if s > 0.0:
            x = p.xb
        else:
            x = p.xa
        if q.beyond and s > 0.0:
            return Ball(mode, m, length, z, vx, vz, psi, om), t, dt, -1, ESCAPED, ERR_NONE
        sm = p.smooth if s > 0.0 else q.smooth
        if sm:
            if q.kind == FLAT_PIECE:
                mode = SLIDE
                vx = rr * om
                vz = 0.0
                z = q.cz
        else:
            collided = mn
        m = mn
    return Ball(mode, m, x, z, vx, vz, psi, om), t, dt, collided, -1, ERR_NONE


@njit(cache=True, inline="always")
def _slide_step(ball, t, t_max, theta, g, ax, length, pieces):
    """Slide along the flat of piece ball.m (accelerating at ax) to one of its ends."""
    m, x, vx, vz, psi, om = ball.m, ball.x, ball.vx, ball.vz, ball.psi, ball.om
    mode = ball.mode
    p = pieces[m]
    z = p.cz
    if vx == 0.0 and ax == 0.0:
        # at rest on a level flat
        return Ball(mode, m, x, z, vx, vz, psi, om), t, 0.0, -1, TRAPPED, ERR_NONE
    tr = _time_to(x, vx, ax, p.xb, 1) if vx >= 0.0 else INF
    tl = INF
    if vx < 0.0:
        tl = _time_to(x, vx, ax, p.xa, -1)
        if tl == INF:
            # turns back: reaches the right end after the turn
            ts = -vx / ax if ax > 0.0 else INF
            xs = x - vx * vx / (2.0 * ax) if ax > 0.0 else x
            tr = ts + _time_to(xs, 0.0, ax, p.xb, 1)
    if tl < tr:
        dt = tl
        side = -1
    else:
        dt = tr
        side = 1
    if dt == INF or t + dt > t_max:
        return Ball(mode, m, x, z, vx, vz, psi, om), t, dt, -1, TIMEOUT, ERR_T_MAX
    t += dt
    x = p.xa if side < 0 else p.xb
    vx = vx + ax * dt
    mn = m + side
    if mn < 0 or mn >= pieces.size:
        return Ball(mode, m, x, z, vx, vz, psi, om), t, dt, -1, ERROR, ERR_MISSED
    q = pieces[mn]
    if q.beyond and side > 0:
        return Ball(mode, m, length, z, vx, vz, psi, om), t, dt, -1, ESCAPED, ERR_NONE
    sm = p.smooth if side > 0 else q.smooth
    collided = -1
    if sm:
        if q.kind == ARC_PIECE:
            mode = ARC
            rr = q.rho
            psi = 0.0 if q.grain == GRAIN_SHEET else math.asin(min(1.0, max(-1.0, (x - q.cx) / rr)))
            om = vx / (rr * math.cos(psi))   # cos ψ = 1: a flat joins smoothly only the sheet's quarter circle
            z = q.cz + rr * math.cos(psi)
            # does the normal force hold on the new arc?
            q2 = rr * rr * om * om - g * rr * math.cos(psi + theta)
            if q2 > 0.0:
                mode = FLIGHT
    else:
        collided = mn
    return Ball(mode, mn, x, z, vx, vz, psi, om), t, dt, collided, -1, ERR_NONE


@njit(cache=True, inline="always")
def _collide(ball, p, e_n, mu, v_contact, g, theta, ax, az):
    """The impulse at a collision with the piece p (a PIECE record).

    Returns the ball after it, the energy dissipated per unit mass, and 1 if an arc begins (else 0)."""
    x, z, vx, vz, psi, om = ball.x, ball.z, ball.vx, ball.vz, ball.psi, ball.om
    if p.kind == FLAT_PIECE:
        nx_ = 0.0
        nz_ = 1.0
        z = p.cz
    else:
        dxq = x - p.cx
        dzq = z - p.cz
        dq = math.sqrt(dxq * dxq + dzq * dzq)   # = rho at a contact; 0 only with the centre inside the grain
        nx_ = dxq / dq
        nz_ = dzq / dq
        x = p.cx + p.rho * nx_
        z = p.cz + p.rho * nz_
    tx_ = nz_
    tz_ = -nx_
    vn = min(vx * nx_ + vz * nz_, 0.0)
    vt = vx * tx_ + vz * tz_
    v2 = vx * vx + vz * vz
    un = -e_n * vn
    dvt = min(abs(vt), mu * (1.0 + e_n) * (-vn))
    vt = vt - math.copysign(dvt, vt)
    if un < v_contact:
        un = 0.0
    vx = un * nx_ + vt * tx_
    vz = un * nz_ + vt * tz_
    lost = 0.5 * (v2 - (vx * vx + vz * vz))
    n_arc = 0
    if un > 0.0:
        mode = FLIGHT
    elif p.kind == FLAT_PIECE:
        mode = SLIDE
        vx = vt
        vz = 0.0
    else:
        rr = p.rho
        psi = math.atan2(nx_, nz_)
        om = vt / rr
        q2 = vt * vt - g * rr * math.cos(psi + theta)
        tol2 = 1e-10 * (vt * vt + g * rr)
        climbing = (ax * vx + az * vz) < 0.0
        if q2 < -tol2 or (q2 <= tol2 and climbing):
            mode = ARC
            n_arc = 1
        else:
            mode = FLIGHT
    return Ball(mode, ball.m, x, z, vx, vz, psi, om), lost, n_arc
