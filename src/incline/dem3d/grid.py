"""The bed's grains as a cell grid over (x, y), y periodic with the bed's width, and the ball's neighbour list.

Setup (Python): bed_grid sorts a bed's grains into cells once per bed. Kernel (numba): build_list
gathers the grains within a skin of the ball; surface_gap bounds the distance to anything the ball
could touch, which sets how far a flight may be jumped.
"""
import math

import numpy as np
from numba import njit

_GRIDS = {}


def _grid(x, y, z, r, width):
    n = x.size
    rmax = float(r.max()) if n else 0.0
    size = max(2.0 * rmax, 1e-6)
    if n:
        x0 = float(x.min())
        nx = max(1, int(math.ceil((float(x.max()) - x0) / size)) + 1)
    else:
        x0, nx = 0.0, 1
    ny = max(1, int(width // size))
    cx, cy = size, width / ny
    ix = np.clip(np.floor((x - x0) / cx).astype(np.int64), 0, nx - 1)
    iy = np.clip(np.floor(np.mod(y, width) / cy).astype(np.int64), 0, ny - 1)
    cell = ix * ny + iy
    order = np.argsort(cell, kind="stable")
    counts = np.bincount(cell, minlength=nx * ny)
    start = np.zeros(nx * ny + 1, dtype=np.int64)
    np.cumsum(counts, out=start[1:])
    return dict(x=np.ascontiguousarray(x[order]), y=np.ascontiguousarray(np.mod(y, width)[order]),
                z=np.ascontiguousarray(z[order]), r=np.ascontiguousarray(r[order]),
                id=order.astype(np.int64), start=start, x0=x0, nx=nx, ny=ny, cx=cx, cy=cy,
                rmax=rmax, zgmax=float(z.max()) if n else -1.0, top=float((z + r).max()) if n else 0.0,
                rmin=float(r.min()) if n else 0.0, occupancy=int(counts.max()) if n else 0)


def bed_grid(bed):
    """The bed's cell grid, cached by content so that batches on one bed sort it once."""
    x, y, z, r = (np.ascontiguousarray(bed[v].values, dtype=np.float64) for v in ("x", "y", "z", "r"))
    width = float(bed.attrs["width"])
    key = (x.size, width) + tuple(hash(a.tobytes()) for a in (x, y, z, r))
    if key not in _GRIDS:
        if len(_GRIDS) >= 8:
            _GRIDS.pop(next(iter(_GRIDS)))
        _GRIDS[key] = _grid(x, y, z, r, width)
    return _GRIDS[key]


@njit(cache=True)
def build_list(px, py, pz, s, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid):
    """Grains whose surface lies within skin of the ball's: count, or -1 if the list is full."""
    R = s.R
    skin = s.skin
    reach = R + s.rmax + skin
    dz = pz - s.zgmax
    if dz > 0.0:
        h2 = reach * reach - dz * dz
        if h2 <= 0.0:
            return 0
        rho = math.sqrt(h2)
    else:
        rho = reach
    nx = s.nx
    ny = s.ny
    cx = s.cx
    cy = s.cy
    W = s.width
    ilo = int(math.floor((px - rho - s.x0) / cx))
    ihi = int(math.floor((px + rho - s.x0) / cx))
    ilo = max(0, min(nx - 1, ilo))
    ihi = max(0, min(nx - 1, ihi))
    jlo = int(math.floor((py - rho) / cy))
    jhi = int(math.floor((py + rho) / cy))
    cap = lx.shape[0]
    n = 0
    for j in range(jlo, jhi + 1):
        jj = j % ny
        shift = ((j - jj) // ny) * W
        for i in range(ilo, ihi + 1):
            c = i * ny + jj
            for q in range(cell_start[c], cell_start[c + 1]):
                yq = gy[q] + shift
                ddx = px - gx[q]
                ddy = py - yq
                ddz = pz - gz[q]
                lim = R + gr[q] + skin
                if ddx * ddx + ddy * ddy + ddz * ddz < lim * lim:
                    if n >= cap:
                        return -1
                    lx[n] = gx[q]
                    ly[n] = yq
                    lz[n] = gz[q]
                    lr[n] = gr[q]
                    lid[n] = gid[q]
                    n += 1
    return n


@njit(cache=True)
def surface_gap(px, py, pz, bx, by, bz, s, nl, lx, ly, lz, lr):
    """A lower bound on the distance between the ball's surface and any partner's."""
    R = s.R
    dx = px - bx
    dy = py - by
    dz = pz - bz
    moved = math.sqrt(dx * dx + dy * dy + dz * dz)
    top = s.top
    g = max(s.skin - moved, pz - R - top)  # grains off the list
    for q in range(nl):
        ex = px - lx[q]
        ey = py - ly[q]
        ez = pz - lz[q]
        d = math.sqrt(ex * ex + ey * ey + ez * ez) - R - lr[q]
        if d < g:
            g = d
    d = pz - R  # base
    if d < g:
        g = d
    if s.sheet:
        if px < 0.0:
            d = pz - top - R
        else:
            d = math.sqrt(px * px + (pz - top) * (pz - top)) - R
        if d < g:
            g = d
    return g
