"""Free flight: the exact parabola of the disk's centre and its first contact with the profile.

The next contact is the first root of |P(t) - C|² = (R + r)² (a quartic) over the profile's pieces the
flight passes, isolated between the critical points of the quartic so that grazing double crossings are
never missed. Outcomes of _next_contact: HIT (a collision with a piece), ESCAPE (the line's end),
TLIMIT (the time left ran out), MISSED (the flight left the profile: a numerical failure), NEED_MORE
(the profile is not yet final where the flight goes: grow the line).
"""
import math

import numpy as np
from numba import njit

from .envelope import FLAT_PIECE

HIT, ESCAPE, TLIMIT, MISSED, NEED_MORE = 0, 1, 2, 3, 4
INF = np.inf


@njit(cache=True)
def _pval(c0, c1, c2, c3, c4, t):
    return c0 + t * (c1 + t * (c2 + t * (c3 + t * c4)))


@njit(cache=True)
def _dval(c1, c2, c3, c4, t):
    return c1 + t * (2.0 * c2 + t * (3.0 * c3 + t * 4.0 * c4))


@njit(cache=True)
def _d2val(c2, c3, c4, t):
    return 2.0 * c2 + t * (6.0 * c3 + t * 12.0 * c4)


@njit(cache=True)
def _solve_monotone(c0, c1, c2, c3, c4, a, b, fa, deriv):
    """Root of a polynomial (deriv=0: p; deriv=1: p') on [a, b] where it changes sign once.

    Newton steps kept inside a shrinking bracket, bisection when they leave it.
    """
    lo, hi = a, b
    sgn_lo = fa > 0.0
    x = 0.5 * (lo + hi)
    for _ in range(100):
        if deriv == 0:
            f = _pval(c0, c1, c2, c3, c4, x)
            df = _dval(c1, c2, c3, c4, x)
        else:
            f = _dval(c1, c2, c3, c4, x)
            df = _d2val(c2, c3, c4, x)
        if f == 0.0:
            return x
        if (f > 0.0) == sgn_lo:
            lo = x
        else:
            hi = x
        if hi - lo <= 4e-16 * max(abs(lo), abs(hi)) + 1e-300:
            break
        xn = x - f / df if df != 0.0 else 0.5 * (lo + hi)
        if not (lo < xn < hi):
            xn = 0.5 * (lo + hi)
        elif abs(xn - x) <= 1e-16 * abs(x):
            return xn
        x = xn
    # the end of the bracket where the sign has already changed (never before the root)
    return hi if deriv == 0 else x


@njit(cache=True)
def _first_root(c0, c1, c2, c3, c4, lo, hi):
    """First t in [lo, hi] with p(t) <= 0 for p = c0 + c1 t + ... + c4 t^4, given p(lo) > 0; -1 if none.

    The interval is split at the critical points of p (roots of p', isolated between the roots of
    the quadratic p''), so that p is monotone on each part and no double crossing is missed.
    """
    # roots of p'' = 12 c4 t^2 + 6 c3 t + 2 c2
    qa = 12.0 * c4
    qb = 6.0 * c3
    qc = 2.0 * c2
    s1 = INF
    s2 = INF
    if qa != 0.0:
        disc = qb * qb - 4.0 * qa * qc
        if disc >= 0.0:
            sq = math.sqrt(disc)
            q = -0.5 * (qb + (sq if qb >= 0.0 else -sq))
            r1 = q / qa
            r2 = qc / q if q != 0.0 else r1
            s1 = min(r1, r2)
            s2 = max(r1, r2)
    elif qb != 0.0:
        s1 = -qc / qb
    # critical points of p
    pts = np.empty(5)
    npts = 0
    pts[0] = lo
    npts = 1
    edges = np.empty(4)
    ne = 0
    edges[ne] = lo
    ne += 1
    if lo < s1 < hi:
        edges[ne] = s1
        ne += 1
    if lo < s2 < hi:
        edges[ne] = s2
        ne += 1
    edges[ne] = hi
    ne += 1
    da = _dval(c1, c2, c3, c4, edges[0])
    for i in range(ne - 1):
        a = edges[i]
        b = edges[i + 1]
        db = _dval(c1, c2, c3, c4, b)
        if (da > 0.0) != (db > 0.0) and da != 0.0:
            pts[npts] = _solve_monotone(c0, c1, c2, c3, c4, a, b, da, 1)
            npts += 1
        da = db
    pts[npts] = hi
    npts += 1
    for i in range(npts - 1):
        a = pts[i]
        b = pts[i + 1]
        fb = _pval(c0, c1, c2, c3, c4, b)
        if fb <= 0.0:
            fa = _pval(c0, c1, c2, c3, c4, a)
            if fa <= 0.0:
                return a
            return _solve_monotone(c0, c1, c2, c3, c4, a, b, fa, 0)
    return -1.0



@njit(cache=True)
def _time_to(ox, ov, ax, X, direction):
    """Time for x(τ) = ox + ov τ + ½ ax τ² (monotone in `direction`) to reach X; inf if never."""
    dX = X - ox
    if direction > 0:
        if dX <= 0.0:
            return 0.0
        if ax > 0.0:
            den = ov + math.sqrt(ov * ov + 2.0 * ax * dX)
            # den = 0 (ov = 0 and ax dX underflowing, θ below ~1e-320 rad) or dX = inf: never, as for ax = 0
            return 2.0 * dX / den if den > 0.0 and dX < INF else INF
        if ov > 0.0:
            return dX / ov
        return INF
    if dX >= 0.0:
        return 0.0
    if X == -INF:
        return INF
    disc = ov * ov + 2.0 * ax * dX
    if disc < 0.0:
        return INF
    den = ov - math.sqrt(disc)
    if den >= 0.0:
        return INF
    return 2.0 * dX / den


@njit(cache=True)
def _piece_root(lo, hi, px, pz, vx, vz, ax, az, kind, cx, cz, rho, g, gc):
    """First time in [lo, hi] at which the centre meets a piece (kind, centre or height, radius); -1 if none."""
    if kind == FLAT_PIECE:
        c0 = pz - cz
        touching = lo == 0.0 and abs(c0) <= 1e-12 * cz
        if touching:
            if vz <= 0.0:
                return 0.0
            r = 2.0 * vz / gc if gc > 0.0 else INF
            return r if r <= hi else -1.0
        f_lo = c0 + vz * lo - 0.5 * gc * lo * lo
        if f_lo <= 0.0:
            return lo
        if gc <= 0.0:
            if vz < 0.0:
                r = -c0 / vz
                return r if r <= hi else -1.0
            return -1.0
        # a graze at the flight's apex can round the discriminant below 0: the touch is at the apex
        r = (vz + math.sqrt(max(vz * vz + 2.0 * gc * c0, 0.0))) / gc
        return r if r <= hi else -1.0
    dx = px - cx
    dz = pz - cz
    rr = rho
    c4 = 0.25 * g * g
    c3 = ax * vx + az * vz
    v2 = vx * vx + vz * vz
    c2 = v2 + ax * dx + az * dz
    c1 = 2.0 * (vx * dx + vz * dz)
    c0 = dx * dx + dz * dz - rr * rr
    if lo == 0.0 and abs(c0) <= 1e-12 * rr * rr:
        vv = math.sqrt(v2)
        tol1 = 1e-10 * vv * rr
        if c1 < -tol1:
            return 0.0
        if c1 > tol1:
            return _first_root(c1, c2, c3, c4, 0.0, 0.0, hi)
        tol2 = 1e-10 * (v2 + g * rr)
        if c2 < -tol2:
            return 0.0
        if c2 > tol2:
            return _first_root(c2, c3, c4, 0.0, 0.0, 0.0, hi)
        if c3 < 0.0:
            return 0.0
        return -1.0
    if _pval(c0, c1, c2, c3, c4, lo) <= 0.0:
        return lo
    return _first_root(c0, c1, c2, c3, c4, lo, hi)


@njit(cache=True)
def _next_contact(px, pz, vx, vz, m0, t_lim, ax, az, g, gc, R, pieces, valid_x):
    """Next event of a free flight from (px, pz, vx, vz) on piece m0: (outcome, dt, piece)."""
    npc = pieces.size
    # the time the centre would sink below the base: a collision must come before it
    t_floor = INF
    if gc > 0.0:
        dz0 = pz - 0.5 * R
        t_floor = (vz + math.sqrt(max(vz * vz + 2.0 * gc * dz0, 0.0))) / gc
    if vx < 0.0:
        nph = 2
        tstar = -vx / ax if ax > 0.0 else INF
    else:
        nph = 1
        tstar = INF
    m = m0
    for ph in range(nph):
        if nph == 2 and ph == 0:
            direction = -1
            ox, ov, t0, t1 = px, vx, 0.0, tstar
        else:
            direction = 1
            if nph == 2:
                # ax > 0 here: with ax = 0, tstar = INF and the first phase returns (tb = INF ends it)
                ox, ov, t0, t1 = px - vx * vx / (2.0 * ax), 0.0, tstar, INF
            else:
                ox, ov, t0, t1 = px, vx, 0.0, INF
        if t0 > t_lim or t0 > t_floor:
            break
        # the piece holding the phase's start, leaning in its direction
        if direction > 0:
            while m + 1 < npc and ox >= pieces[m].xb:
                m += 1
            while m > 0 and ox < pieces[m].xa:
                m -= 1
        else:
            while m > 0 and ox <= pieces[m].xa:
                m -= 1
            while m + 1 < npc and ox > pieces[m].xb:
                m += 1
        first = True
        while True:
            p = pieces[m]
            if direction > 0 and p.xb > valid_x:
                return NEED_MORE, 0.0, m
            if direction > 0:
                ta = t0 if first else t0 + _time_to(ox, ov, ax, p.xa, 1)
                tb = t0 + _time_to(ox, ov, ax, p.xb, 1)
                if p.beyond:
                    if ta <= t_lim:
                        return ESCAPE, ta, m
                    return TLIMIT, t_lim, m
            else:
                ta = t0 if first else t0 + _time_to(ox, ov, ax, p.xb, -1)
                tb = t0 + _time_to(ox, ov, ax, p.xa, -1)
            first = False
            if tb > t1:
                tb = t1
            hi = min(tb, t_floor, t_lim)
            if hi >= ta:
                za = pz + ta * (vz + 0.5 * az * ta)
                zb = pz + hi * (vz + 0.5 * az * hi)
                if min(za, zb) <= p.zmax:
                    r = _piece_root(ta, hi, px, pz, vx, vz, ax, az, p.kind, p.cx, p.cz, p.rho, g, gc)
                    if r >= 0.0:
                        return HIT, r, m
            if tb >= t_floor:
                return MISSED, t_floor, m
            if tb >= t_lim:
                return TLIMIT, t_lim, m
            if tb >= t1:
                break
            m += direction
            if m < 0 or m >= npc:
                return MISSED, ta, m - direction
    return TLIMIT, t_lim, m

