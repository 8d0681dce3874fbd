"""The numba kernels of bed generation: soft-disk forces through a cell list, and FIRE relaxation.

Private to incline.beds, which imports this module only when it generates a bed, so that the jobs
that only read a bed do not load numba for it.
"""
import numpy as np
from numba import njit


@njit(cache=True)
def _cells(length, width, cell):
    """The cell list's shape: nx cells along x, ny across (1 where fewer than three fit: no wrap-around)."""
    ny = int(width / cell)
    return max(1, int(length / cell)), ny if ny >= 3 else 1


@njit(cache=True)
def _work(n, nx, ny):
    """The arrays every force evaluation refills, allocated once per relaxation (allocated afresh, they
    took ~9 ms of a ~60 ms call on the 24 cm bed): each grain's cell, the cells' starts and fill
    counters, the grains in cell order (index, x, y, r) and their forces."""
    return (np.empty(n, np.int64), np.empty(nx * ny + 1, np.int64), np.empty(nx * ny, np.int64),
            np.empty(n, np.int64), np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n))


@njit(cache=True)
def _forces(x, y, r, length, width, nx, ny, work, fx, fy):
    """Harmonic soft-disk and wall forces through a cell list; returns (energy, largest overlap).

    Grains are copied into cell order so that the pair loop reads memory in sequence; each pair is
    visited once (a cell meets itself and four of its eight neighbours). y must lie in [0, width).
    """
    home, start, fill, members, px, py, pr, gx, gy = work
    n = x.size
    start[:] = 0
    for i in range(n):
        ix = min(max(int(x[i] / length * nx), 0), nx - 1)
        iy = min(int(y[i] / width * ny), ny - 1)
        home[i] = ix * ny + iy
        start[home[i] + 1] += 1
    for c in range(nx * ny):
        start[c + 1] += start[c]
        fill[c] = start[c]
    for i in range(n):
        a = fill[home[i]]
        members[a] = i
        px[a] = x[i]
        py[a] = y[i]
        pr[a] = r[i]
        fill[home[i]] += 1
    gx[:] = 0.0
    gy[:] = 0.0
    energy = 0.0
    worst = 0.0
    half = 0.5 * width
    for ix in range(nx):
        right = ix + 1 < nx
        for iy in range(ny):
            c = ix * ny + iy
            c0 = start[c]
            c1 = start[c + 1]
            if c0 == c1:
                continue
            below = iy - 1 if iy > 0 else ny - 1
            above = iy + 1 if iy + 1 < ny else 0
            for k in range(5):
                # itself, the cell above, then the next column's three (ny = 1: itself and the next)
                if k == 0:
                    d = c
                elif ny == 1:
                    if k > 1 or not right:
                        break
                    d = c + 1
                elif k == 1:
                    d = ix * ny + above
                elif not right:
                    break
                elif k == 2:
                    d = (ix + 1) * ny + below
                elif k == 3:
                    d = c + ny
                else:
                    d = (ix + 1) * ny + above
                d0 = start[d]
                d1 = start[d + 1]
                for a in range(c0, c1):
                    xa = px[a]
                    ya = py[a]
                    ra = pr[a]
                    fxa = 0.0
                    fya = 0.0
                    b0 = a + 1 if k == 0 else d0
                    for b in range(b0, d1):
                        ddx = px[b] - xa
                        ddy = py[b] - ya
                        if ddy > half:
                            ddy -= width
                        elif ddy < -half:
                            ddy += width
                        reach = ra + pr[b]
                        d2 = ddx * ddx + ddy * ddy
                        if d2 < reach * reach:
                            dist = np.sqrt(d2)
                            h = reach - dist
                            energy += 0.5 * h * h
                            if h > worst:
                                worst = h
                            if dist > 0:
                                ux = ddx / dist
                                uy = ddy / dist
                            else:
                                ux = 1.0
                                uy = 0.0
                            fxa -= h * ux
                            fya -= h * uy
                            gx[b] += h * ux
                            gy[b] += h * uy
                    gx[a] += fxa
                    gy[a] += fya
    for a in range(n):
        i = members[a]
        f = gx[a]
        h = pr[a] - px[a]
        if h > 0:
            f += h
            energy += 0.5 * h * h
            worst = max(worst, h)
        h = px[a] + pr[a] - length
        if h > 0:
            f -= h
            energy += 0.5 * h * h
            worst = max(worst, h)
        fx[i] = f
        fy[i] = gy[a]
    return energy, worst


@njit(cache=True)
def _relax(x, y, r, length, width, tolerance, max_steps):
    """FIRE (Bitzek et al., PRL 97, 170201) on unit-mass, unit-stiffness disks, in place.

    Stops when no overlap exceeds `tolerance`; returns (status, steps, largest overlap) with status 0
    done, 1 out of steps, 2 stalled (the energy fell less than half over 10 000 steps: jammed).
    """
    n = x.size
    nx, ny = _cells(length, width, 2.0 * r.max())
    work = _work(n, nx, ny)
    fx = np.zeros(n)
    fy = np.zeros(n)
    vx = np.zeros(n)
    vy = np.zeros(n)
    dt, dt_max, alpha, alpha0 = 0.1, 0.5, 0.1, 0.1
    since_negative = 0
    max_step = 0.1
    energy, worst = _forces(x, y, r, length, width, nx, ny, work, fx, fy)
    checkpoint = energy
    for step in range(max_steps):
        if worst <= tolerance:
            return 0, step, worst
        # A jammed packing keeps a residual energy: give up once it stops falling.
        if step > 0 and step % 10000 == 0:
            if energy > 0.5 * checkpoint:
                return 2, step, worst
            checkpoint = energy
        power = 0.0
        vnorm = 0.0
        fnorm = 0.0
        for i in range(n):
            power += fx[i] * vx[i] + fy[i] * vy[i]
            vnorm += vx[i] * vx[i] + vy[i] * vy[i]
            fnorm += fx[i] * fx[i] + fy[i] * fy[i]
        if power > 0:
            since_negative += 1
            if since_negative > 5:
                dt = min(dt * 1.1, dt_max)
                alpha *= 0.99
            mix = alpha * np.sqrt(vnorm / fnorm) if fnorm > 0 else 0.0
            for i in range(n):
                vx[i] = (1 - alpha) * vx[i] + mix * fx[i]
                vy[i] = (1 - alpha) * vy[i] + mix * fy[i]
        else:
            since_negative = 0
            dt *= 0.5
            alpha = alpha0
            for i in range(n):
                vx[i] = 0.0
                vy[i] = 0.0
        # semi-implicit Euler, each displacement capped so that a step never jumps a neighbour
        for i in range(n):
            vx[i] += dt * fx[i]
            vy[i] += dt * fy[i]
            sx = dt * vx[i]
            sy = dt * vy[i]
            s = np.sqrt(sx * sx + sy * sy)
            if s > max_step:
                sx *= max_step / s
                sy *= max_step / s
            x[i] += sx
            y[i] = (y[i] + sy) % width
        energy, worst = _forces(x, y, r, length, width, nx, ny, work, fx, fy)
    return 1, max_steps, worst
