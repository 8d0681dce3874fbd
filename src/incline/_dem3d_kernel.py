"""Numba kernels of the dem3d engine: one ball, fixed grains, walls; private, arrays and scalars only.

Integration is velocity Verlet. Positional forces see the new positions; the dashpots see the
predicted velocity v + a dt, and the tangential springs grow by the half-step slip velocity times dt
(the midpoint rule, the same displacement velocity Verlet gives the centre). With no contact the
acceleration is gravity and velocity Verlet is exact, so a flight is advanced in one jump of a
whole number of steps: the trajectory is the one stepping would give (up to rounding), and the time
stays on the grid t = n dt.
"""
import math

import numpy as np
from numba import njit, prange

# float parameter vector
F_DT, F_R, F_M, F_I, F_GX, F_GY, F_GZ, F_K, F_ETA, F_KT, F_ETAT, F_MU = range(12)
F_TOP, F_VSTOP, F_TREST, F_LPLANE, F_SKIN, F_RMAX, F_ZGMAX, F_W = range(12, 20)
F_X0, F_CX, F_CY, F_OVERLAP_MAX, F_SHEET, F_MU_ROLL, F_KR0, F_CR0 = range(20, 28)
N_FLOAT = 28
# int parameter vector
I_LAW, I_CLIP, I_NMAX, I_NX, I_NY, I_SAMPLE_EVERY, I_STOP_RULE, I_LISTCAP, I_JUMPS, I_LEVER = range(10)
N_INT = 10
LEVER_BALL, LEVER_REDUCED = 0, 1

MAXC = 16  # simultaneous contacts a ball can hold

# result slots
R_STATUS, R_STEP, R_REST_STEPS, R_ERR, R_NCOLL, R_AIR_STEPS, R_CONTACT_STEPS = range(7)
R_FREE_STEPS, R_JUMPS, R_JUMPED_STEPS, R_REBUILDS, R_NSAMP, R_NEV, R_NFL, R_OVERFLOW = range(7, 15)
R_NC_END = 15
N_IRES = 16
Q_X, Q_Y, Q_Z, Q_ERRVAL, Q_ERRPARTNER, Q_TAKEOFF_X, Q_ROLL_WORK = range(7)
N_FRES = 7

ST_TRAPPED, ST_ESCAPED, ST_TIMEOUT, ST_ERROR = 0, 1, 2, 3
ERR_NONE, ERR_NAN, ERR_OVERLAP, ERR_LIST, ERR_CONTACTS = 0, 1, 2, 3, 4

BASE, SHEET = -1, -2


@njit(cache=True)
def _build_list(px, py, pz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid):
    """Grains whose surface lies within skin of the ball's: count, or -1 if the list is full."""
    R = fp[F_R]
    skin = fp[F_SKIN]
    reach = R + fp[F_RMAX] + skin
    dz = pz - fp[F_ZGMAX]
    if dz > 0.0:
        h2 = reach * reach - dz * dz
        if h2 <= 0.0:
            return 0
        rho = math.sqrt(h2)
    else:
        rho = reach
    nx = ip[I_NX]
    ny = ip[I_NY]
    cx = fp[F_CX]
    cy = fp[F_CY]
    W = fp[F_W]
    ilo = int(math.floor((px - rho - fp[F_X0]) / cx))
    ihi = int(math.floor((px + rho - fp[F_X0]) / cx))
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
def _gap(px, py, pz, bx, by, bz, fp, nl, lx, ly, lz, lr):
    """A lower bound on the distance between the ball's surface and any partner's."""
    R = fp[F_R]
    dx = px - bx
    dy = py - by
    dz = pz - bz
    moved = math.sqrt(dx * dx + dy * dy + dz * dz)
    top = fp[F_TOP]
    g = max(fp[F_SKIN] - moved, pz - R - top)  # grains off the list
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
    if fp[F_SHEET] > 0.0:
        if px < 0.0:
            d = pz - top - R
        else:
            d = math.sqrt(px * px + (pz - top) * (pz - top)) - R
        if d < g:
            g = d
    return g


@njit(cache=True)
def _contact_force(nx_, ny_, nz_, delta, is_new, vx, vy, vz, wx, wy, wz, hx, hy, hz, hwx, hwy, hwz,
                   xx, xy, xz, R, k, eta, kt0, etat0, mu, law, clip, dt):
    """One contact's force on the ball and its new tangential spring (scalars in, scalars out).

    n points from the partner to the ball's centre; v, w are the predicted velocities the dashpots
    see, h, hw the half-step ones the spring grows with; xx, xy, xz the spring before the step.
    Returns (force, torque, spring) as 9 numbers.
    """
    # contact-point velocity (partner fixed); the contact point sits at -R n from the centre
    cvx = vx - R * (wy * nz_ - wz * ny_)
    cvy = vy - R * (wz * nx_ - wx * nz_)
    cvz = vz - R * (wx * ny_ - wy * nx_)
    vn = cvx * nx_ + cvy * ny_ + cvz * nz_
    if law == 0:
        # A force sample stands for the step around it. At a contact's first and last sample (less
        # than one step of motion from its edge) the dashpot, which jumps to η|v_n| there, and the
        # spring, whose slope jumps, are replaced by their exact averages over the part of the
        # contact that falls in the steps around the edge (δ moving linearly at v_n). Without this
        # e_n scatters by ±|ln e_n| dt/t_c, and energy by ~(dt/t_c)², with the phase of the steps.
        wd = 1.0
        spring = delta
        if dt > 0.0:
            sv = abs(vn) * dt
            if delta < sv and (is_new or vn > 0.0):
                wd = 0.5 + delta / sv
                spring = (delta + 0.5 * sv) ** 2 / (2.0 * sv)
            elif is_new and sv > 0.0:
                # a first sample a hair deeper than one step (rounding): the same weights, continuous
                wd = 1.5
                spring = delta + 0.125 * sv
        fn = k * spring - wd * eta * vn
        kt = kt0
        etat = wd * etat0
    else:
        sd = math.sqrt(delta)
        qd = math.sqrt(sd)
        fn = k * delta * sd - eta * qd * vn
        kt = kt0 * sd
        etat = etat0 * qd
    if clip and fn < 0.0:
        fn = 0.0
    vtx = cvx - vn * nx_
    vty = cvy - vn * ny_
    vtz = cvz - vn * nz_
    # half-step slip velocity for the spring's growth
    hvx = hx - R * (hwy * nz_ - hwz * ny_)
    hvy = hy - R * (hwz * nx_ - hwx * nz_)
    hvz = hz - R * (hwx * ny_ - hwy * nx_)
    hn = hvx * nx_ + hvy * ny_ + hvz * nz_
    # keep the spring in the current tangent plane
    xn = xx * nx_ + xy * ny_ + xz * nz_
    xx = xx - xn * nx_ + (hvx - hn * nx_) * dt
    xy = xy - xn * ny_ + (hvy - hn * ny_) * dt
    xz = xz - xn * nz_ + (hvz - hn * nz_) * dt
    ftx = -kt * xx - etat * vtx
    fty = -kt * xy - etat * vty
    ftz = -kt * xz - etat * vtz
    ft2 = ftx * ftx + fty * fty + ftz * ftz
    flim = mu * max(fn, 0.0)
    if ft2 > flim * flim:
        s = flim / math.sqrt(ft2)
        ftx *= s
        fty *= s
        ftz *= s
        if kt > 0.0:
            # the spring that the Coulomb force implies
            xx = -(ftx + etat * vtx) / kt
            xy = -(fty + etat * vty) / kt
            xz = -(ftz + etat * vtz) / kt
    # torque (-R n) x F_t
    return (fn * nx_ + ftx, fn * ny_ + fty, fn * nz_ + ftz,
            -R * (ny_ * ftz - nz_ * fty), -R * (nz_ * ftx - nx_ * ftz), -R * (nx_ * fty - ny_ * ftx),
            xx, xy, xz)


@njit(cache=True, inline="always")
def _rolling_torque(nx_, ny_, nz_, fn, wx, wy, wz, hwx, hwy, hwz, mx, my, mz, lever, kr, cr, mu_r, dt):
    """EPSD rolling resistance (Ai et al., Powder Technol. 206, 269 (2011), model C) on the ball.

    A torque spring M grows by -k_r ω_r dt, ω_r the ball's angular velocity perpendicular to n (the
    partner is fixed), and is capped at μ_r · lever · F_n; below the cap a dashpot -c_r ω_r adds to
    it, at the cap the damping is off. w is the predicted angular velocity the dashpot sees, hw the
    half-step one the spring grows with. Returns (torque, spring) as 6 numbers.
    """
    if fn <= 0.0 or lever <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    hwn = hwx * nx_ + hwy * ny_ + hwz * nz_
    # keep the spring in the current tangent plane, then grow it
    mn = mx * nx_ + my * ny_ + mz * nz_
    mx = mx - mn * nx_ - kr * (hwx - hwn * nx_) * dt
    my = my - mn * ny_ - kr * (hwy - hwn * ny_) * dt
    mz = mz - mn * nz_ - kr * (hwz - hwn * nz_) * dt
    mmax = mu_r * lever * fn
    m2 = mx * mx + my * my + mz * mz
    if m2 > mmax * mmax:
        s = mmax / math.sqrt(m2)
        mx *= s
        my *= s
        mz *= s
        return mx, my, mz, mx, my, mz
    wn = wx * nx_ + wy * ny_ + wz * nz_
    return (mx - cr * (wx - wn * nx_), my - cr * (wy - wn * ny_), mz - cr * (wz - wn * nz_),
            mx, my, mz)


@njit(cache=True)
def _flight_steps(speed, gnorm, gap, dt):
    """Whole steps the ball can fly before its surface can have moved by gap."""
    if gnorm > 0.0:
        t = 2.0 * gap / (speed + math.sqrt(speed * speed + 2.0 * gnorm * gap))
    elif speed > 0.0:
        t = gap / speed
    else:
        return 1 << 60
    if t > 1e18 * dt:
        return 1 << 60
    return int(math.floor(t / dt))


@njit(cache=True)
def _steps_to_plane(pz, vz, gz, level, dt):
    """Whole steps before the centre's height falls to level (exact parabola), or 0 if it is there."""
    h = pz - level
    if h <= 0.0:
        return 0
    # solve h + vz t + gz t^2 / 2 = 0 for the first t > 0
    if gz < 0.0:
        disc = vz * vz - 2.0 * gz * h
        t = (vz + math.sqrt(disc)) / (-gz)
    elif vz < 0.0:
        if gz == 0.0:
            t = h / (-vz)
        else:
            disc = vz * vz - 2.0 * gz * h
            if disc < 0.0:
                return 1 << 60
            t = 2.0 * h / (-vz + math.sqrt(disc))
    else:
        return 1 << 60
    if t > 1e18 * dt:
        return 1 << 60
    return int(math.floor(t / dt))


@njit(cache=True)
def _run_ball(p0, v0, w0, fp, ip, gx, gy, gz, gr, gid, cell_start,
              samples, events, flights, ires, fres):
    """Simulate one ball to rest, escape, timeout or error.

    samples (ns, 10): t, x, y, z, vx, vy, vz, wx, wy, wz every ip[I_SAMPLE_EVERY] steps (0: none).
    events (ne, 3): t, x, partner of each contact that begins. flights (nf, 3): takeoff time,
    landing time, x distance flown. Arrays of length 0 record nothing; ires[R_OVERFLOW] flags a full one.
    The state lives in scalars and the hot loop calls only scalar functions: passing arrays to a
    function costs reference counting that would dominate a step.
    """
    dt = fp[F_DT]
    R = fp[F_R]
    inv_m = 1.0 / fp[F_M]
    inv_i = 1.0 / fp[F_I]
    gxx = fp[F_GX]
    gyy = fp[F_GY]
    gzz = fp[F_GZ]
    gnorm = math.sqrt(gxx * gxx + gyy * gyy + gzz * gzz)
    k = fp[F_K]
    eta = fp[F_ETA]
    kt = fp[F_KT]
    etat = fp[F_ETAT]
    mu = fp[F_MU]
    mu_r = fp[F_MU_ROLL]
    rolling = mu_r > 0.0
    kr0 = fp[F_KR0]
    cr0 = fp[F_CR0]
    reduced = ip[I_LEVER] == LEVER_REDUCED
    top = fp[F_TOP]
    sheet = fp[F_SHEET] > 0.0
    law = ip[I_LAW]
    clip = ip[I_CLIP]
    vstop2 = fp[F_VSTOP] * fp[F_VSTOP]
    rest_need = int(math.ceil(fp[F_TREST] / dt - 1e-9))
    lplane = fp[F_LPLANE]
    omax = fp[F_OVERLAP_MAX] * R
    nmax = ip[I_NMAX]
    every = ip[I_SAMPLE_EVERY]
    stop_rule = ip[I_STOP_RULE]
    use_jumps = ip[I_JUMPS]
    skin = fp[F_SKIN]
    rebuild2 = (0.5 * skin) ** 2

    cap = ip[I_LISTCAP]
    lx = np.empty(cap)
    ly = np.empty(cap)
    lz = np.empty(cap)
    lr = np.empty(cap)
    lid = np.empty(cap, dtype=np.int64)
    tab_id = np.zeros((2, MAXC), dtype=np.int64)
    tab_xi = np.zeros((2, MAXC, 6))   # per contact: tangential spring, rolling torque spring
    cnx = np.empty(MAXC)
    cny = np.empty(MAXC)
    cnz = np.empty(MAXC)
    cdl = np.empty(MAXC)
    cid = np.empty(MAXC, dtype=np.int64)
    clv = np.empty(MAXC)    # rolling lever arm of each contact

    px, py, pz = p0[0], p0[1], p0[2]
    vx, vy, vz = v0[0], v0[1], v0[2]
    wx, wy, wz = w0[0], w0[1], w0[2]
    hx, hy, hz = vx, vy, vz
    hwx, hwy, hwz = wx, wy, wz
    ux, uy, uz = vx, vy, vz
    uwx, uwy, uwz = wx, wy, wz
    ax, ay, az = gxx, gyy, gzz
    alx, aly, alz = 0.0, 0.0, 0.0

    for q in range(N_IRES):
        ires[q] = 0
    ns_cap = samples.shape[0]
    ne_cap = events.shape[0]
    nf_cap = flights.shape[0]
    n_s = 0
    n_e = 0
    n_f = 0
    overflow = 0

    bx, by, bz = px, py, pz
    nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    n_rebuild = 1
    status = -1
    err = ERR_NONE
    if nl < 0:
        status = ST_ERROR
        err = ERR_LIST
        nl = 0
    cur = 0
    n_old = 0
    nc = 0
    n_coll = 0
    step = 0
    rest = 0
    air_steps = 0
    contact_steps = 0
    free_steps = 0
    jumps = 0
    jumped = 0
    takeoff_t = 0.0
    takeoff_x = px
    next_sample = 0
    worst = 0.0
    worst_id = 0
    roll_work = 0.0
    rtx = 0.0
    rty = 0.0
    rtz = 0.0
    dts = 0.0    # the springs do not grow in the evaluation at t = 0
    first = True

    while status < 0:
        if not first:
            if nc == 0 and use_jumps:
                # flight: jump whole steps of the exact parabola while no contact is possible
                ddx = px - bx
                ddy = py - by
                ddz = pz - bz
                if ddx * ddx + ddy * ddy + ddz * ddz > rebuild2:
                    bx, by, bz = px, py, pz
                    nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                    n_rebuild += 1
                    if nl < 0:
                        status = ST_ERROR
                        err = ERR_LIST
                        break
                gap = _gap(px, py, pz, bx, by, bz, fp, nl, lx, ly, lz, lr)
                nj = _flight_steps(math.sqrt(vx * vx + vy * vy + vz * vz), gnorm, gap, dt)
                # above the highest grain top nothing can be touched until the centre falls to top + R
                nz_ = _steps_to_plane(pz, vz, gzz, top + R, dt)
                if nz_ > nj:
                    nj = nz_
                nj -= 1
                if nj > nmax - step:
                    nj = nmax - step
                if nj >= 2:
                    # samples inside the jump are read off the parabola; the jump itself does not
                    # depend on them, so a trace follows the same trajectory as a batch
                    while every > 0 and n_s < ns_cap and next_sample <= step + nj:
                        tau = (next_sample - step) * dt
                        samples[n_s, 0] = next_sample * dt
                        samples[n_s, 1] = px + vx * tau + 0.5 * gxx * tau * tau
                        samples[n_s, 2] = py + vy * tau + 0.5 * gyy * tau * tau
                        samples[n_s, 3] = pz + vz * tau + 0.5 * gzz * tau * tau
                        samples[n_s, 4] = vx + gxx * tau
                        samples[n_s, 5] = vy + gyy * tau
                        samples[n_s, 6] = vz + gzz * tau
                        samples[n_s, 7] = wx
                        samples[n_s, 8] = wy
                        samples[n_s, 9] = wz
                        n_s += 1
                        next_sample += every
                    tj = nj * dt
                    px += vx * tj + 0.5 * gxx * tj * tj
                    py += vy * tj + 0.5 * gyy * tj * tj
                    pz += vz * tj + 0.5 * gzz * tj * tj
                    vx += gxx * tj
                    vy += gyy * tj
                    vz += gzz * tj
                    step += nj
                    jumps += 1
                    jumped += nj
                    air_steps += nj
                    rest = 0
                    if not (px == px and pz == pz and vx == vx):
                        status = ST_ERROR
                        err = ERR_NAN
                        break
                    if stop_rule and px > lplane:
                        status = ST_ESCAPED
                        break
                    if step >= nmax:
                        status = ST_TIMEOUT
                        break
                    continue
            # velocity Verlet: half kick, drift, predicted end velocity for the dashpots
            hdt = 0.5 * dt
            hx = vx + hdt * ax
            hy = vy + hdt * ay
            hz = vz + hdt * az
            hwx = wx + hdt * alx
            hwy = wy + hdt * aly
            hwz = wz + hdt * alz
            px += dt * hx
            py += dt * hy
            pz += dt * hz
            ux = hx + hdt * ax
            uy = hy + hdt * ay
            uz = hz + hdt * az
            uwx = hwx + hdt * alx
            uwy = hwy + hdt * aly
            uwz = hwz + hdt * alz
            step += 1
            dts = dt
            ddx = px - bx
            ddy = py - by
            ddz = pz - bz
            if ddx * ddx + ddy * ddy + ddz * ddz > rebuild2:
                bx, by, bz = px, py, pz
                nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                n_rebuild += 1
                if nl < 0:
                    status = ST_ERROR
                    err = ERR_LIST
                    break

        # --- contacts at the new position
        nn = 0
        too_many = False
        for q in range(nl):
            ex = px - lx[q]
            ey = py - ly[q]
            ez = pz - lz[q]
            lim = R + lr[q]
            d2 = ex * ex + ey * ey + ez * ez
            if d2 < lim * lim:
                if nn >= MAXC:
                    too_many = True
                    break
                d = math.sqrt(d2)
                inv = 1.0 / d
                cnx[nn] = ex * inv
                cny[nn] = ey * inv
                cnz[nn] = ez * inv
                cdl[nn] = lim - d
                cid[nn] = lid[q]
                clv[nn] = R * lr[q] / lim if reduced else R
                nn += 1
        if pz < R and nn < MAXC:  # the flat base
            cnx[nn] = 0.0
            cny[nn] = 0.0
            cnz[nn] = 1.0
            cdl[nn] = R - pz
            cid[nn] = BASE
            clv[nn] = R     # a plane: the reduced radius is R too
            nn += 1
        if sheet and px < R and pz > top and nn < MAXC:
            # the sheet: a half-plane at top for x < 0, its edge a line along y at (0, top)
            hgt = pz - top
            if px <= 0.0:
                if hgt < R:
                    cnx[nn] = 0.0
                    cny[nn] = 0.0
                    cnz[nn] = 1.0
                    cdl[nn] = R - hgt
                    cid[nn] = SHEET
                    clv[nn] = 0.0   # the smooth launch sheet has no rolling resistance
                    nn += 1
            else:
                d = math.sqrt(px * px + hgt * hgt)
                if d < R:
                    cnx[nn] = px / d
                    cny[nn] = 0.0
                    cnz[nn] = hgt / d
                    cdl[nn] = R - d
                    cid[nn] = SHEET
                    clv[nn] = 0.0
                    nn += 1
        if too_many or nn >= MAXC:
            status = ST_ERROR
            err = ERR_CONTACTS
            break
        had = nc
        old = cur
        new = 1 - cur
        fx = 0.0
        fy = 0.0
        fz = 0.0
        tx = 0.0
        ty = 0.0
        tz = 0.0
        rtx = 0.0
        rty = 0.0
        rtz = 0.0
        worst = 0.0
        t_now = step * dt
        for c in range(nn):
            pid = cid[c]
            is_new = True
            xx = 0.0
            xy = 0.0
            xz = 0.0
            mx = 0.0
            my = 0.0
            mz = 0.0
            for q in range(n_old):
                if tab_id[old, q] == pid:
                    is_new = False
                    xx = tab_xi[old, q, 0]
                    xy = tab_xi[old, q, 1]
                    xz = tab_xi[old, q, 2]
                    mx = tab_xi[old, q, 3]
                    my = tab_xi[old, q, 4]
                    mz = tab_xi[old, q, 5]
                    break
            delta = cdl[c]
            if delta > worst:
                worst = delta
                worst_id = pid
            cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz = _contact_force(
                cnx[c], cny[c], cnz[c], delta, is_new, ux, uy, uz, uwx, uwy, uwz, hx, hy, hz,
                hwx, hwy, hwz, xx, xy, xz, R, k, eta, kt, etat, mu, law, clip, dts)
            fx += cfx
            fy += cfy
            fz += cfz
            tx += ctx
            ty += cty
            tz += ctz
            if rolling:
                lever = clv[c]
                fn = cfx * cnx[c] + cfy * cny[c] + cfz * cnz[c]
                kf = 1.0 if law == 0 else 1.5 * math.sqrt(delta)   # tangent stiffness / k
                rmx, rmy, rmz, mx, my, mz = _rolling_torque(
                    cnx[c], cny[c], cnz[c], fn, uwx, uwy, uwz, hwx, hwy, hwz, mx, my, mz, lever,
                    kr0 * kf * lever * lever, cr0 * math.sqrt(kf) * lever, mu_r, dts)
                rtx += rmx
                rty += rmy
                rtz += rmz
                tab_xi[new, c, 3] = mx
                tab_xi[new, c, 4] = my
                tab_xi[new, c, 5] = mz
            tab_id[new, c] = pid
            tab_xi[new, c, 0] = xx
            tab_xi[new, c, 1] = xy
            tab_xi[new, c, 2] = xz
            if is_new:
                if pid >= BASE:
                    n_coll += 1
                if n_e < ne_cap:
                    events[n_e, 0] = t_now
                    events[n_e, 1] = px
                    events[n_e, 2] = pid
                    n_e += 1
                elif ne_cap > 0:
                    overflow = 1
        cur = new
        n_old = nn
        nc = nn
        ax = fx * inv_m + gxx
        ay = fy * inv_m + gyy
        az = fz * inv_m + gzz
        alx = (tx + rtx) * inv_i
        aly = (ty + rty) * inv_i
        alz = (tz + rtz) * inv_i

        if first:
            first = False
            if rolling:
                # this torque acts over the first half kick only
                roll_work += 0.5 * dt * (rtx * wx + rty * wy + rtz * wz)
            if every > 0 and ns_cap > 0:
                samples[0, 0] = 0.0
                samples[0, 1] = px
                samples[0, 2] = py
                samples[0, 3] = pz
                samples[0, 4] = vx
                samples[0, 5] = vy
                samples[0, 6] = vz
                samples[0, 7] = wx
                samples[0, 8] = wy
                samples[0, 9] = wz
                n_s = 1
                next_sample = every
            continue

        hdt = 0.5 * dt
        vx = hx + hdt * ax
        vy = hy + hdt * ay
        vz = hz + hdt * az
        wx = hwx + hdt * alx
        wy = hwy + hdt * aly
        wz = hwz + hdt * alz
        if rolling:
            roll_work += dt * (rtx * wx + rty * wy + rtz * wz)
        if nc > 0:
            contact_steps += 1
        else:
            free_steps += 1
            air_steps += 1
        if had > 0 and nc == 0:
            takeoff_t = t_now
            takeoff_x = px
        elif had == 0 and nc > 0 and nf_cap > 0:
            if n_f < nf_cap:
                flights[n_f, 0] = takeoff_t
                flights[n_f, 1] = t_now
                flights[n_f, 2] = px - takeoff_x
                n_f += 1
            else:
                overflow = 1
        if not (px == px and py == py and pz == pz and vx == vx and vy == vy and vz == vz
                and wx == wx and wy == wy and wz == wz):
            status = ST_ERROR
            err = ERR_NAN
            break
        if worst > omax:
            status = ST_ERROR
            err = ERR_OVERLAP
            break
        if every > 0 and step == next_sample and n_s < ns_cap:
            samples[n_s, 0] = t_now
            samples[n_s, 1] = px
            samples[n_s, 2] = py
            samples[n_s, 3] = pz
            samples[n_s, 4] = vx
            samples[n_s, 5] = vy
            samples[n_s, 6] = vz
            samples[n_s, 7] = wx
            samples[n_s, 8] = wy
            samples[n_s, 9] = wz
            n_s += 1
            next_sample += every
        if stop_rule:
            if vx * vx + vy * vy + vz * vz < vstop2:
                rest += 1
                if rest >= rest_need:
                    status = ST_TRAPPED
                    break
            else:
                rest = 0
            if px > lplane:
                status = ST_ESCAPED
                break
        if step >= nmax:
            status = ST_TIMEOUT
            break

    ires[R_STATUS] = status
    ires[R_STEP] = step
    ires[R_REST_STEPS] = rest if status == ST_TRAPPED else 0
    ires[R_ERR] = err
    ires[R_NCOLL] = n_coll
    ires[R_AIR_STEPS] = air_steps
    ires[R_CONTACT_STEPS] = contact_steps
    ires[R_FREE_STEPS] = free_steps
    ires[R_JUMPS] = jumps
    ires[R_JUMPED_STEPS] = jumped
    ires[R_REBUILDS] = n_rebuild
    ires[R_NSAMP] = n_s
    ires[R_NEV] = n_e
    ires[R_NFL] = n_f
    ires[R_OVERFLOW] = overflow
    ires[R_NC_END] = nc
    fres[Q_X] = px
    fres[Q_Y] = py
    fres[Q_Z] = pz
    fres[Q_ERRVAL] = worst / R
    fres[Q_ERRPARTNER] = worst_id
    fres[Q_TAKEOFF_X] = takeoff_x
    fres[Q_ROLL_WORK] = roll_work


@njit(cache=True, parallel=True)
def _run_many(p0, v0, w0, fp, ip, gx, gy, gz, gr, gid, cell_start, ires, fres):
    """Independent balls in parallel; each writes only its own row, so thread count cannot matter."""
    n = p0.shape[0]
    for b in prange(n):
        samples = np.empty((0, 10))
        events = np.empty((0, 3))
        flights = np.empty((0, 3))
        _run_ball(p0[b], v0[b], w0[b], fp, ip, gx, gy, gz, gr, gid, cell_start,
                  samples, events, flights, ires[b], fres[b])
