"""The profile the moving disk's centre runs on: pieces (arcs and flats) and the basins between tops.

Public: Profile, PIECE, BASIN, ARC_PIECE, FLAT_PIECE, GRAIN_BASE, GRAIN_SHEET;
_build_profile (numba) makes a Profile.
The centre is confined above the upper envelope of the circles of radius R + r_k around the grains'
centres, of the launch sheet (a flat at h_s + R for x <= 0 joined smoothly to a quarter circle of radius
R around the sheet's edge (0, h_s)), and of the base (z = R, exposed only in wide gaps). Every kink of
the profile is a V (concave), so the only local maxima of the height H = z cos θ - x sin θ along it are
arc tops, and between two tops lies exactly one valley: a basin.
"""
import math
from collections import namedtuple

import numpy as np
from numba import njit

GRAIN_BASE, GRAIN_SHEET = -1, -2   # Profile.grain of a piece on the base or the sheet
INF = np.inf

# One piece of the profile: kind (ARC_PIECE or FLAT_PIECE), grain (its index, GRAIN_BASE or GRAIN_SHEET),
# the arc's centre (cx, cz) and radius rho (a flat's height is cz), its x range [xa, xb] and angles
# [psia, psib] of the arc's radius from the vertical, its highest z (zmax), beyond (past the line's end),
# smooth (joins the next piece without a kink), basin (the basin of its points left of its top) and
# top_x (the x of its top, NaN if none).
PIECE = np.dtype([("kind", np.int64), ("grain", np.int64), ("cx", np.float64), ("cz", np.float64),
                  ("rho", np.float64), ("xa", np.float64), ("xb", np.float64), ("psia", np.float64),
                  ("psib", np.float64), ("zmax", np.float64), ("top_x", np.float64), ("basin", np.int64),
                  ("beyond", np.bool_), ("smooth", np.bool_)], align=True)
ARC_PIECE, FLAT_PIECE = 0, 1
# One basin, the stretch between two tops (numbered from 0 at the sheet): the heights H of its left and
# right rims, its valley corner (valley_x, valley_z), and the x of its right top.
BASIN = np.dtype([("rim_left", np.float64), ("rim_right", np.float64), ("valley_x", np.float64),
                  ("valley_z", np.float64), ("right_top_x", np.float64)], align=True)
# pieces (PIECE array), basins (BASIN array); valid_x: the profile is final for x below it (grains
# added later cannot change it).
Profile = namedtuple("Profile", "pieces basins valid_x")


@njit(cache=True)
def _circle_upper_x(x1, z1, r1, x2, z2, r2):
    """x of the upper intersection of two circles (x2 > x1)."""
    dx = x2 - x1
    dz = z2 - z1
    d2 = dx * dx + dz * dz
    d = math.sqrt(d2)   # > 0: grain centres are 2 r_min apart at least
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
    """The Profile of the first n grains (centres gx, radii gr) for a disk of radius R at slope theta.

    complete: no grains will be added (the profile is final everywhere); otherwise valid_x says where
    the grains still to come could change it.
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
            kind[np_] = 1
            grain[np_] = GRAIN_SHEET
            cx[np_] = 0.0
            cz[np_] = hs + R
            rho[np_] = 0.0
            xa[np_] = -INF
            xb[np_] = fend
            np_ += 1
            if end > 0.0:
                kind[np_] = 0
                grain[np_] = GRAIN_SHEET
                cx[np_] = 0.0
                cz[np_] = hs
                rho[np_] = R
                xa[np_] = 0.0
                xb[np_] = end
                np_ += 1
        else:
            kind[np_] = 0
            grain[np_] = e - 1
            cx[np_] = ex[e]
            cz[np_] = ez[e]
            rho[np_] = erho[e]
            xa[np_] = s
            xb[np_] = end
            np_ += 1
        if nxt > end:
            kind[np_] = 1
            grain[np_] = GRAIN_BASE
            cx[np_] = 0.0
            cz[np_] = R
            rho[np_] = 0.0
            xa[np_] = end
            xb[np_] = nxt
            np_ += 1
    # split the piece holding the line's end, so that escape is a piece boundary
    for m in range(np_):
        if xa[m] < length < xb[m]:
            for j in range(np_, m, -1):
                kind[j] = kind[j - 1]
                grain[j] = grain[j - 1]
                cx[j] = cx[j - 1]
                cz[j] = cz[j - 1]
                rho[j] = rho[j - 1]
                xa[j] = xa[j - 1]
                xb[j] = xb[j - 1]
            xb[m] = length
            xa[m + 1] = length
            np_ += 1
            break
    kind = kind[:np_]
    grain = grain[:np_]
    cx = cx[:np_]
    cz = cz[:np_]
    rho = rho[:np_]
    xa = xa[:np_]
    xb = xb[:np_]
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
    pieces = np.empty(np_, dtype=PIECE)
    for m in range(np_):
        p = pieces[m]
        p.kind = kind[m]
        p.grain = grain[m]
        p.cx = cx[m]
        p.cz = cz[m]
        p.rho = rho[m]
        p.xa = xa[m]
        p.xb = xb[m]
        p.psia = psia[m]
        p.psib = psib[m]
        p.zmax = zmax[m]
        p.top_x = top_x[m]
        p.basin = basin_of[m]
        p.beyond = beyond[m]
        p.smooth = smooth[m]
    basins = np.empty(nb, dtype=BASIN)
    for j in range(nb):
        b = basins[j]
        b.rim_left = b_rimL[j]
        b.rim_right = b_rimR[j]
        b.valley_x = b_vx[j]
        b.valley_z = b_vz[j]
        b.right_top_x = b_topR[j]
    return Profile(pieces, basins, valid_x)
