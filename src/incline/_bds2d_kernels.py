"""Numba kernels of the 2D stochastic model (private; see incline.bds2d for the physics and API).

Frame: the line's. x downhill along the line, z normal to it; gravity a = g (sin θ, -cos θ).
The ball's centre is confined above the *profile*: the upper envelope of the circles of radius
R + r_k around the grains' centres, of the launch sheet (a flat at h_s + R for x <= 0 joined
smoothly to a quarter circle of radius R around the sheet's edge (0, h_s)), and of the base
(z = R, exposed only in wide gaps). The profile is a sequence of *pieces*: circular arcs and
flats. Every kink of the profile is a V (concave), so the only local maxima of the height
H = z cos θ - x sin θ along it are arc tops, and between two tops lies exactly one valley.
"""
import math

import numpy as np
from numba import njit, prange

FLIGHT, ARC, SLIDE = 0, 1, 2
TRAPPED, ESCAPED, TIMEOUT, ERROR = 0, 1, 2, 3
ERR_NONE, ERR_MAX_EVENTS, ERR_T_MAX, ERR_MISSED, ERR_ZENO, ERR_NAN, ERR_STUCK = 0, 1, 2, 3, 4, 5, 6
GRAIN_BASE, GRAIN_SHEET = -1, -2

# flight outcomes
HIT, ESCAPE, TLIMIT, MISSED, NEED_MORE = 0, 1, 2, 3, 4

# per-ball float outputs
F_X, F_T, F_TAIR, F_DISS, F_WORK, F_KE0, F_KE1, F_Z = range(8)
N_F = 8
# per-ball int outputs
I_STATUS, I_NCOLL, I_NEVENTS, I_ERR, I_NARC, I_NREC = range(6)
N_I = 6

BLOCK = 32          # grains per block; each block's coverage is exactly the line's fraction
INF = np.inf


# ----------------------------------------------------------------------------------- random line
@njit(cache=True)
def _splitmix(state):
    state = (state + np.uint64(0x9E3779B97F4A7C15))
    z = state
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return state, z


@njit(cache=True)
def _uniform(state):
    state, z = _splitmix(state)
    # 53 random bits in (0, 1): never 0, so log() is safe
    return state, (np.float64(z >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def _grow_line(gx, gr, n, state, x_end, r_min, r_max, fraction, x_until):
    """Append blocks of BLOCK grains until the line's end passes x_until.

    Radii are uniform in [r_min, r_max]; the BLOCK gaps (one before each grain) are exponential
    variates rescaled so that the block's coverage is exactly `fraction` (uniform spacings).
    Returns the (possibly reallocated) arrays, the count, the generator state and the line's end.
    """
    rr = np.empty(BLOCK)
    ee = np.empty(BLOCK)
    while x_end < x_until:
        if n + BLOCK > gx.size:
            cap = 2 * gx.size + BLOCK
            nx = np.empty(cap)
            nr = np.empty(cap)
            nx[:n] = gx[:n]
            nr[:n] = gr[:n]
            gx, gr = nx, nr
        s = 0.0
        se = 0.0
        for i in range(BLOCK):
            state, u = _uniform(state)
            rr[i] = r_min + (r_max - r_min) * u
            s += 2.0 * rr[i]
            state, u = _uniform(state)
            ee[i] = -math.log(u)
            se += ee[i]
        free = s * (1.0 - fraction) / fraction
        x = x_end
        for i in range(BLOCK):
            x += free * ee[i] / se + rr[i]
            gx[n] = x
            gr[n] = rr[i]
            n += 1
            x += rr[i]
        x_end = x
    return gx, gr, n, state, x_end


@njit(cache=True)
def _ball_seeds(base, line_word, n, shared, length):
    """Per-ball line seeds and start offsets from the batch's two state words (a hash of the index)."""
    seeds = np.empty(n, dtype=np.uint64)
    offsets = np.zeros(n)
    for i in range(n):
        _, h = _splitmix(base ^ (np.uint64(i) * np.uint64(0xD1B54A32D192ED03)))
        st, w = _splitmix(h)
        if shared:
            seeds[i] = line_word
            _, u = _uniform(w)
            offsets[i] = u * length
        else:
            seeds[i] = w
    return seeds, offsets


@njit(cache=True)
def _realise(seed, r_min, r_max, fraction, length):
    gx = np.empty(256)
    gr = np.empty(256)
    gx, gr, n, state, x_end = _grow_line(gx, gr, 0, np.uint64(seed), 0.0, r_min, r_max, fraction, length)
    return gx[:n].copy(), gr[:n].copy(), x_end


# ----------------------------------------------------------------------------------- profile
@njit(cache=True)
def _circle_upper_x(x1, z1, r1, x2, z2, r2):
    """x of the upper intersection of two circles (x2 > x1)."""
    dx = x2 - x1
    dz = z2 - z1
    d2 = dx * dx + dz * dz
    d = math.sqrt(d2)
    a = (r1 * r1 - r2 * r2 + d2) / (2.0 * d)
    h = math.sqrt(max(r1 * r1 - a * a, 0.0))
    za = z1 + (a * dz + h * dx) / d
    zb = z1 + (a * dz - h * dx) / d
    if za >= zb:
        return x1 + (a * dx - h * dz) / d
    return x1 + (a * dx + h * dz) / d


@njit(cache=True)
def _crossing(e1, e2, ex, ez, erho, hs, R):
    """x where element e2 (a grain cap, starting further right) rises above e1."""
    if e1 == 0:
        zf = hs + R
        dzf = zf - ez[e2]
        if erho[e2] > dzf:
            xl = ex[e2] - math.sqrt(erho[e2] * erho[e2] - dzf * dzf)
            if xl <= 0.0:
                return xl
        # on the edge's quarter circle: the grain minus the sheet grows monotonically with x
        lo = max(0.0, ex[e2] - erho[e2])
        hi = min(R, ex[e2] + erho[e2])
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            fb = ez[e2] + math.sqrt(max(erho[e2] * erho[e2] - (mid - ex[e2]) ** 2, 0.0))
            fs = hs + math.sqrt(max(R * R - mid * mid, 0.0))
            if fb >= fs:
                hi = mid
            else:
                lo = mid
            if hi - lo <= 1e-16 * R:
                break
        return hi
    return _circle_upper_x(ex[e1], ez[e1], erho[e1], ex[e2], ez[e2], erho[e2])


@njit(cache=True)
def _build_profile(gx, gr, n, R, hs, length, theta, complete, r_min, r_max):
    """Pieces of the profile for the first n grains, and its basins.

    Returns (kind, grain, cx, cz, rho, xa, xb, psia, psib, zmax, beyond, smooth_next, basin_of,
    top_x, b_rimL, b_rimR, b_vx, b_vz, b_topR, valid_x). kind 0 arc / 1 flat (cz is then the flat's height);
    grain: index, -1 base, -2 sheet. basin_of[m] is the basin of piece m's points left of its top
    (top_x[m], NaN if none); basins are numbered from 0 at the sheet. valid_x: the profile is final
    for x below it (later grains cannot change it).
    """
    st = math.sin(theta)
    ct = math.cos(theta)
    ne = n + 1
    ex = np.empty(ne)
    ez = np.empty(ne)
    erho = np.empty(ne)
    eleft = np.empty(ne)
    eright = np.empty(ne)
    ex[0] = 0.0
    ez[0] = hs
    erho[0] = R
    eleft[0] = -INF
    eright[0] = math.sqrt(max(R * R - (R - hs) * (R - hs), 0.0))
    for k in range(n):
        w = 2.0 * math.sqrt(R * gr[k])
        ex[k + 1] = gx[k]
        ez[k + 1] = gr[k]
        erho[k + 1] = R + gr[k]
        eleft[k + 1] = gx[k] - w
        eright[k + 1] = gx[k] + w
    order = np.argsort(eleft[1:], kind="mergesort") + 1
    st_e = np.empty(ne, dtype=np.int64)
    st_s = np.empty(ne)
    top = 0
    st_e[0] = 0
    st_s[0] = -INF
    for oi in range(n):
        b = order[oi]
        while True:
            t = st_e[top]
            if eleft[b] >= eright[t]:
                top += 1
                st_e[top] = b
                st_s[top] = eleft[b]
                break
            if eright[b] <= eright[t]:
                break  # hidden under t
            xs = _crossing(t, b, ex, ez, erho, hs, R)
            if xs <= st_s[top] and top > 0:
                top -= 1
                continue
            top += 1
            st_e[top] = b
            st_s[top] = max(xs, eleft[b])
            break
    nst = top + 1
    cap = 2 * nst + 8
    kind = np.empty(cap, dtype=np.int8)
    grain = np.empty(cap, dtype=np.int64)
    cx = np.empty(cap)
    cz = np.empty(cap)
    rho = np.empty(cap)
    xa = np.empty(cap)
    xb = np.empty(cap)
    np_ = 0
    for i in range(nst):
        e = st_e[i]
        s = st_s[i]
        end = eright[e]
        nxt = st_s[i + 1] if i + 1 < nst else INF
        if nxt < end:
            end = nxt
        if e == 0:
            fend = min(0.0, end)
            kind[np_] = 1; grain[np_] = GRAIN_SHEET; cx[np_] = 0.0; cz[np_] = hs + R; rho[np_] = 0.0
            xa[np_] = -INF; xb[np_] = fend
            np_ += 1
            if end > 0.0:
                kind[np_] = 0; grain[np_] = GRAIN_SHEET; cx[np_] = 0.0; cz[np_] = hs; rho[np_] = R
                xa[np_] = 0.0; xb[np_] = end
                np_ += 1
        else:
            kind[np_] = 0; grain[np_] = e - 1; cx[np_] = ex[e]; cz[np_] = ez[e]; rho[np_] = erho[e]
            xa[np_] = s; xb[np_] = end
            np_ += 1
        if nxt > end:
            kind[np_] = 1; grain[np_] = GRAIN_BASE; cx[np_] = 0.0; cz[np_] = R; rho[np_] = 0.0
            xa[np_] = end; xb[np_] = nxt
            np_ += 1
    # split the piece holding the line's end, so that escape is a piece boundary
    for m in range(np_):
        if xa[m] < length < xb[m]:
            for j in range(np_, m, -1):
                kind[j] = kind[j - 1]; grain[j] = grain[j - 1]; cx[j] = cx[j - 1]; cz[j] = cz[j - 1]
                rho[j] = rho[j - 1]; xa[j] = xa[j - 1]; xb[j] = xb[j - 1]
            xb[m] = length
            xa[m + 1] = length
            np_ += 1
            break
    kind = kind[:np_]; grain = grain[:np_]; cx = cx[:np_]; cz = cz[:np_]; rho = rho[:np_]
    xa = xa[:np_]; xb = xb[:np_]
    psia = np.zeros(np_)
    psib = np.zeros(np_)
    zmax = np.empty(np_)
    beyond = np.zeros(np_, dtype=np.bool_)
    smooth = np.zeros(np_, dtype=np.bool_)
    top_x = np.full(np_, np.nan)
    for m in range(np_):
        beyond[m] = xa[m] >= length
        if kind[m] == 0:
            sa = (xa[m] - cx[m]) / rho[m]
            sb = (xb[m] - cx[m]) / rho[m]
            psia[m] = math.asin(min(1.0, max(-1.0, sa)))
            psib[m] = math.asin(min(1.0, max(-1.0, sb)))
            if psia[m] <= 0.0 <= psib[m]:
                zmax[m] = cz[m] + rho[m]
            else:
                zmax[m] = cz[m] + rho[m] * max(math.cos(psia[m]), math.cos(psib[m]))
            if psia[m] <= -theta <= psib[m] and grain[m] != GRAIN_SHEET:
                top_x[m] = cx[m] - rho[m] * st
        else:
            zmax[m] = cz[m]
        if m + 1 < np_:
            smooth[m] = (grain[m] == GRAIN_SHEET and grain[m + 1] == GRAIN_SHEET) or \
                        (xb[m] == length and kind[m] == kind[m + 1] and grain[m] == grain[m + 1])
    # basins: between consecutive tops
    basin_of = np.empty(np_, dtype=np.int64)
    ntop = 0
    for m in range(np_):
        basin_of[m] = ntop
        if not math.isnan(top_x[m]):
            ntop += 1
    nb = ntop + 1
    b_rimL = np.empty(nb)
    b_rimR = np.empty(nb)
    b_vx = np.full(nb, np.nan)
    b_vz = np.full(nb, np.nan)
    b_vH = np.full(nb, INF)
    hsheet = (hs + R) * ct
    b_rimL[0] = INF if theta > 0.0 else hsheet
    j = 0
    for m in range(np_):
        if not math.isnan(top_x[m]):
            htop = (cz[m] * ct - cx[m] * st) + rho[m]
            b_rimR[j] = htop
            j += 1
            b_rimL[j] = htop
    b_rimR[nb - 1] = -INF
    for m in range(np_ - 1):
        if smooth[m]:
            continue
        xc = xb[m]
        if kind[m] == 0:
            zc = cz[m] + rho[m] * math.cos(psib[m])
        else:
            zc = cz[m]
        hc = zc * ct - xc * st
        bj = basin_of[m] + (0 if math.isnan(top_x[m]) else 1)
        if hc < b_vH[bj]:
            b_vH[bj] = hc
            b_vx[bj] = xc
            b_vz[bj] = zc
    # x of each basin's right rim (its top), to know whether later grains could still move it
    b_topR = np.full(nb, INF)
    j = 0
    for m in range(np_):
        if not math.isnan(top_x[m]):
            b_topR[j] = top_x[m]
            j += 1
    if complete:
        valid_x = INF
    elif n == 0:
        valid_x = -INF
    else:
        # a later grain's cap starts at or after this x, and can change the profile only beyond it
        valid_x = gx[n - 1] + gr[n - 1] + r_min - 2.0 * math.sqrt(R * r_max)
    return (kind, grain, cx, cz, rho, xa, xb, psia, psib, zmax, beyond, smooth, basin_of, top_x,
            b_rimL, b_rimR, b_vx, b_vz, b_topR, valid_x)


# ----------------------------------------------------------------------------------- roots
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


# ----------------------------------------------------------------------------------- arc time
@njit(cache=True)
def _rf(x, y, z):
    """Carlson's symmetric elliptic integral R_F (duplication; relative error ~1e-16)."""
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
    """
    if phi0 == phi1:
        return 0.0
    u0 = math.sin(0.5 * phi0)
    u1 = math.sin(0.5 * phi1)
    b2 = 2.0 * B
    if abs(C) < 1e-13 * b2:
        a0 = abs(u0)
        a1 = abs(u1)
        l0 = math.log(a0 / (1.0 + math.sqrt(1.0 - a0 * a0)))
        l1 = math.log(a1 / (1.0 + math.sqrt(1.0 - a1 * a1)))
        return 2.0 / math.sqrt(b2) * abs(l1 - l0)
    if C > 0.0:
        g0 = u0 * _rf(C * (1.0 - u0 * u0), C + b2 * u0 * u0, C)
        g1 = u1 * _rf(C * (1.0 - u1 * u1), C + b2 * u1 * u1, C)
        return 2.0 * abs(g1 - g0)
    us2 = -C / b2
    w0 = math.sqrt(max(u0 * u0 - us2, 0.0) / (1.0 - us2))
    w1 = math.sqrt(max(u1 * u1 - us2, 0.0) / (1.0 - us2))
    h0 = w0 * _rf(us2 * (1.0 - w0 * w0), us2 + (1.0 - us2) * w0 * w0, us2)
    h1 = w1 * _rf(us2 * (1.0 - w1 * w1), us2 + (1.0 - us2) * w1 * w1, us2)
    return 2.0 / math.sqrt(b2) * abs(h1 - h0)


# ----------------------------------------------------------------------------------- flight
@njit(cache=True)
def _time_to(ox, ov, ax, X, direction):
    """Time for x(τ) = ox + ov τ + ½ ax τ² (monotone in `direction`) to reach X; inf if never."""
    dX = X - ox
    if direction > 0:
        if dX <= 0.0:
            return 0.0
        if ax > 0.0:
            return 2.0 * dX / (ov + math.sqrt(ov * ov + 2.0 * ax * dX))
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
def _piece_root(m, lo, hi, px, pz, vx, vz, ax, az, kind, cx, cz, rho, g, gc):
    """First time in [lo, hi] at which the centre meets piece m's element; -1 if none."""
    if kind[m] == 1:
        c0 = pz - cz[m]
        touching = lo == 0.0 and abs(c0) <= 1e-12 * cz[m]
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
        r = (vz + math.sqrt(vz * vz + 2.0 * gc * c0)) / gc
        return r if r <= hi else -1.0
    dx = px - cx[m]
    dz = pz - cz[m]
    rr = rho[m]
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
def _flight(px, pz, vx, vz, m0, t_lim, ax, az, g, gc, R, kind, cx, cz, rho, xa, xb, zmax, beyond,
            valid_x):
    """Next event of a free flight from (px, pz, vx, vz) on piece m0: (outcome, dt, piece)."""
    npc = xa.size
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
                ox, ov, t0, t1 = px - vx * vx / (2.0 * ax), 0.0, tstar, INF
            else:
                ox, ov, t0, t1 = px, vx, 0.0, INF
        if t0 > t_lim or t0 > t_floor:
            break
        # the piece holding the phase's start, leaning in its direction
        if direction > 0:
            while m + 1 < npc and ox >= xb[m]:
                m += 1
            while m > 0 and ox < xa[m]:
                m -= 1
        else:
            while m > 0 and ox <= xa[m]:
                m -= 1
            while m + 1 < npc and ox > xb[m]:
                m += 1
        first = True
        while True:
            if direction > 0 and xb[m] > valid_x:
                return NEED_MORE, 0.0, m
            if direction > 0:
                ta = t0 if first else t0 + _time_to(ox, ov, ax, xa[m], 1)
                tb = t0 + _time_to(ox, ov, ax, xb[m], 1)
                if beyond[m]:
                    if ta <= t_lim:
                        return ESCAPE, ta, m
                    return TLIMIT, t_lim, m
            else:
                ta = t0 if first else t0 + _time_to(ox, ov, ax, xb[m], -1)
                tb = t0 + _time_to(ox, ov, ax, xa[m], -1)
            first = False
            if tb > t1:
                tb = t1
            hi = min(tb, t_floor, t_lim)
            if hi >= ta:
                za = pz + ta * (vz + 0.5 * az * ta)
                zb = pz + hi * (vz + 0.5 * az * hi)
                if min(za, zb) <= zmax[m]:
                    r = _piece_root(m, ta, hi, px, pz, vx, vz, ax, az, kind, cx, cz, rho, g, gc)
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


# ----------------------------------------------------------------------------------- the ball
@njit(cache=True)
def _extend(gx, gr, n_all, state, x_end, x_need, x_total, offset, r_min, r_max, fraction, R, hs,
            length, theta):
    """Grow the line to x_need (absolute), and rebuild the ball's profile (line coordinates)."""
    gx, gr, n_all, state, x_end = _grow_line(gx, gr, n_all, state, x_end, r_min, r_max, fraction,
                                             min(x_total, x_need))
    complete = x_end >= x_total
    lx = np.empty(n_all)
    lr = np.empty(n_all)
    nl = 0
    for k in range(n_all):
        if gx[k] - gr[k] >= offset:
            lx[nl] = gx[k] - offset
            lr[nl] = gr[k]
            nl += 1
    prof = _build_profile(lx, lr, nl, R, hs, length, theta, complete, r_min, r_max)
    return gx, gr, n_all, state, x_end, complete, prof


@njit(cache=True)
def _simulate(seed, offset, fixed_x, fixed_r, r_min, r_max, fraction, length, R, hs, theta, V_i,
              e_n, mu, g, v_contact, t_max, max_events, start, fout, iout,
              rec_n, rec_t, rec_x, rec_z, rec_vx, rec_vz, rec_mode, rec_grain, rec_coll):
    """One ball down its line. rec_n > 0 records up to rec_n events (trace)."""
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
        prof = _build_profile(gx, gr, n_all, R, hs, length, theta, True, r_min, r_max)
    else:
        gx = np.empty(256)
        gr = np.empty(256)
        gx, gr, n_all, state, x_end, complete, prof = _extend(
            gx, gr, 0, np.uint64(seed), 0.0, offset + 0.005 + margin, x_total, offset, r_min, r_max,
            fraction, R, hs, length, theta)
    (kind, grain, cx, cz, rho, xa, xb, psia, psib, zmax, beyond, smooth, basin_of, top_x,
     b_rimL, b_rimR, b_vx, b_vz, b_topR, valid_x) = prof

    # launch: sliding on the sheet at V_i, arriving at its edge (or at a grain poking above it)
    mode = SLIDE
    m = 0
    x = min(0.0, xb[0])
    z = hs + R
    vx = V_i
    vz = 0.0
    psi = 0.0
    om = 0.0
    t = 0.0
    t_air = 0.0
    diss = 0.0
    n_coll = 0
    n_arc = 0
    nev = 0
    n_zero = 0
    if start.size == 4:
        # a given free state (tests): x, z, vx, vz
        mode = FLIGHT
        x, z, vx, vz = start[0], start[1], start[2], start[3]
        m = 0
        while m + 1 < xa.size and x >= xb[m]:
            m += 1
    H0 = z * ct - x * st
    ke0 = 0.5 * (vx * vx + vz * vz)
    status = -1
    err = ERR_NONE
    nrec = 0
    x_req = -INF
    while True:
        nev += 1
        if nev > max_events:
            status = TIMEOUT
            err = ERR_MAX_EVENTS
            break
        if (max(x, x_req) + margin > valid_x) and not complete:
            x_need = offset + max(2.0 * (x_end - offset), max(x, x_req) + 4.0 * margin)
            gx, gr, n_all, state, x_end, complete, prof = _extend(
                gx, gr, n_all, state, x_end, x_need, x_total, offset, r_min, r_max, fraction, R, hs,
                length, theta)
            (kind, grain, cx, cz, rho, xa, xb, psia, psib, zmax, beyond, smooth, basin_of, top_x,
             b_rimL, b_rimR, b_vx, b_vz, b_topR, valid_x) = prof
            nev -= 1
            continue
        collided = -1      # piece hit at this event (a collision to resolve), -1 if none
        if mode == FLIGHT:
            outcome, dt, mh = _flight(x, z, vx, vz, m, t_max - t, ax, az, g, gc, R, kind, cx, cz, rho,
                                      xa, xb, zmax, beyond, valid_x)
            if outcome == NEED_MORE:
                x_req = xb[mh] + margin
                nev -= 1
                continue
            n_zero = n_zero + 1 if dt == 0.0 else 0
            x = x + dt * (vx + 0.5 * ax * dt)
            z = z + dt * (vz + 0.5 * az * dt)
            vx = vx + ax * dt
            vz = vz + az * dt
            t += dt
            t_air += dt
            m = mh
            if outcome == ESCAPE:
                status = ESCAPED
                x = length
                break
            if outcome == TLIMIT:
                status = TIMEOUT
                err = ERR_T_MAX
                break
            if outcome == MISSED:
                status = ERROR
                err = ERR_MISSED
                break
            collided = m
        elif mode == ARC:
            rr = rho[m]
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
                    status = TIMEOUT
                    err = ERR_STUCK
                    break
            psi_end = psib[m] if s > 0.0 else psia[m]
            cphi = math.cos(phi)
            ev = 0   # 0 end of piece, 1 turn, 2 detach
            if s * phi < 0.0:
                ctn = cphi + rr * om * om / (2.0 * g)
                if ctn <= 1.0:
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
            if s * (psi_ev - psi_end) < 0.0:
                ev = ev_kind
                psi1 = psi_ev
            else:
                ev = 0
                psi1 = psi_end
            C = om * om - 2.0 * B * math.sin(0.5 * phi) ** 2
            dt = _arc_time(phi, psi1 + theta, C, B)
            if t + dt > t_max:
                status = TIMEOUT
                err = ERR_T_MAX
                break
            t += dt
            if dt == 0.0:
                n_zero += 1
            else:
                n_zero = 0
            psi = psi1
            if ev == 1:
                om = 0.0
            else:
                w2 = C + 2.0 * B * math.sin(0.5 * (psi + theta)) ** 2
                om = s * math.sqrt(max(w2, 0.0))
            sn = math.sin(psi)
            cs = math.cos(psi)
            x = cx[m] + rr * sn
            z = cz[m] + rr * cs
            vx = rr * om * cs
            vz = -rr * om * sn
            if ev == 2:
                mode = FLIGHT
            elif ev == 0:
                mn = m + 1 if s > 0.0 else m - 1
                if mn < 0 or mn >= kind.size:
                    status = ERROR
                    err = ERR_MISSED
                    break
                if s > 0.0:
                    x = xb[m]
                else:
                    x = xa[m]
                if beyond[mn] and s > 0.0:
                    status = ESCAPED
                    x = length
                    break
                sm = smooth[m] if s > 0.0 else smooth[mn]
                if sm:
                    if kind[mn] == 1:
                        mode = SLIDE
                        vx = rr * om
                        vz = 0.0
                        z = cz[mn]
                    m = mn
                else:
                    collided = mn
                    m = mn
        else:  # SLIDE on a flat
            zf = cz[m]
            z = zf
            if vx == 0.0 and ax == 0.0:
                # at rest on a level flat
                status = TRAPPED
                break
            tr = _time_to(x, vx, ax, xb[m], 1) if vx >= 0.0 else INF
            tl = INF
            if vx < 0.0:
                tl = _time_to(x, vx, ax, xa[m], -1)
                if tl == INF:
                    # turns back: reaches the right end after the turn
                    ts = -vx / ax if ax > 0.0 else INF
                    xs = x - vx * vx / (2.0 * ax) if ax > 0.0 else x
                    tr = ts + _time_to(xs, 0.0, ax, xb[m], 1)
            if tl < tr:
                dt = tl
                side = -1
            else:
                dt = tr
                side = 1
            if dt == INF or t + dt > t_max:
                status = TIMEOUT
                err = ERR_T_MAX
                break
            t += dt
            n_zero = n_zero + 1 if dt == 0.0 else 0
            x = xa[m] if side < 0 else xb[m]
            vx = vx + ax * dt
            mn = m + side
            if mn < 0 or mn >= kind.size:
                status = ERROR
                err = ERR_MISSED
                break
            if beyond[mn] and side > 0:
                status = ESCAPED
                x = length
                break
            sm = smooth[m] if side > 0 else smooth[mn]
            if sm:
                if kind[mn] == 0:
                    mode = ARC
                    rr = rho[mn]
                    psi = 0.0 if grain[mn] == GRAIN_SHEET else math.asin(min(1.0, max(-1.0, (x - cx[mn]) / rr)))
                    om = vx / (rr * math.cos(psi))
                    z = cz[mn] + rr * math.cos(psi)
                    # does the normal force hold on the new arc?
                    q2 = rr * rr * om * om - g * rr * math.cos(psi + theta)
                    if q2 > 0.0:
                        mode = FLIGHT
                m = mn
            else:
                collided = mn
                m = mn
        if n_zero > 200:
            # caught in a V: the ball stops in the corner
            diss += 0.5 * (vx * vx + vz * vz)
            vx = 0.0
            vz = 0.0
            n_zero = 0
        # ------------------------------------------------------------------ collision
        if collided >= 0:
            q = collided
            n_coll += 1
            if kind[q] == 1:
                nx_ = 0.0
                nz_ = 1.0
                z = cz[q]
            else:
                dxq = x - cx[q]
                dzq = z - cz[q]
                dq = math.sqrt(dxq * dxq + dzq * dzq)
                nx_ = dxq / dq
                nz_ = dzq / dq
                x = cx[q] + rho[q] * nx_
                z = cz[q] + rho[q] * nz_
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
            diss += 0.5 * (v2 - (vx * vx + vz * vz))
            if un > 0.0:
                mode = FLIGHT
            elif kind[q] == 1:
                mode = SLIDE
                vx = vt
                vz = 0.0
            else:
                rr = rho[q]
                psi = math.atan2(nx_, nz_)
                om = vt / rr
                q2 = vt * vt - g * rr * math.cos(psi + theta)
                tol2 = 1e-10 * (vt * vt + g * rr)
                climbing = (ax * vx + az * vz) < 0.0
                if q2 < -tol2 or (q2 <= tol2 and climbing):
                    mode = ARC
                    n_arc += 1
                else:
                    mode = FLIGHT
            if rec_n > 0 and nrec < rec_n:
                rec_t[nrec] = t; rec_x[nrec] = x; rec_z[nrec] = z; rec_vx[nrec] = vx; rec_vz[nrec] = vz
                rec_mode[nrec] = mode; rec_grain[nrec] = grain[q]; rec_coll[nrec] = True
                nrec += 1
            # trapped: the ball's energy lies below both rims of its basin (it can never leave,
            # and the only rest point inside is the basin's valley)
            j = basin_of[m]
            if not math.isnan(top_x[m]) and x >= top_x[m]:
                j += 1
            E = 0.5 * (vx * vx + vz * vz) + g * (z * ct - x * st)
            rim = min(b_rimL[j], b_rimR[j])
            if E < g * rim and b_topR[j] + margin > valid_x and not complete:
                x_req = b_topR[j]
            elif E < g * rim and not math.isnan(b_vx[j]):
                Hv = b_vz[j] * ct - b_vx[j] * st
                diss += E - g * Hv
                x = b_vx[j]
                z = b_vz[j]
                vx = 0.0
                vz = 0.0
                status = TRAPPED
                break
        elif rec_n > 0 and nrec < rec_n:
            rec_t[nrec] = t; rec_x[nrec] = x; rec_z[nrec] = z; rec_vx[nrec] = vx; rec_vz[nrec] = vz
            rec_mode[nrec] = mode; rec_grain[nrec] = -3; rec_coll[nrec] = False
            nrec += 1
        if not (math.isfinite(x) and math.isfinite(vx) and math.isfinite(vz)):
            status = ERROR
            err = ERR_NAN
            break
    if rec_n > 0 and nrec < rec_n:
        rec_t[nrec] = t; rec_x[nrec] = x; rec_z[nrec] = z; rec_vx[nrec] = vx; rec_vz[nrec] = vz
        rec_mode[nrec] = -1; rec_grain[nrec] = -3; rec_coll[nrec] = False
        nrec += 1
    fout[F_X] = x
    fout[F_Z] = z
    fout[F_T] = t
    fout[F_TAIR] = t_air
    fout[F_DISS] = diss
    fout[F_WORK] = g * (H0 - (z * ct - x * st))
    fout[F_KE0] = ke0
    fout[F_KE1] = 0.5 * (vx * vx + vz * vz)
    iout[I_STATUS] = status
    iout[I_NCOLL] = n_coll
    iout[I_NEVENTS] = nev
    iout[I_ERR] = err
    iout[I_NARC] = n_arc
    iout[I_NREC] = nrec


@njit(cache=True, parallel=True)
def _run_many(seeds, offsets, fixed_x, fixed_r, r_min, r_max, fraction, length, R, hs, theta, V_i,
              e_n, mu, g, v_contact, t_max, max_events, fout, iout):
    n = seeds.size
    d0 = np.empty(1)
    i0 = np.empty(1, dtype=np.int64)
    b0 = np.empty(1, dtype=np.bool_)
    no_start = np.empty(0)
    for b in prange(n):
        _simulate(seeds[b], offsets[b], fixed_x, fixed_r, r_min, r_max, fraction, length, R, hs, theta, V_i,
                  e_n, mu, g, v_contact, t_max, max_events, no_start, fout[b], iout[b],
                  0, d0, d0, d0, d0, d0, i0, i0, b0)
