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
F_X0, F_CX, F_CY, F_OVERLAP_MAX, F_SHEET = range(20, 25)
N_FLOAT = 25
# int parameter vector
I_LAW, I_CLIP, I_NMAX, I_NX, I_NY, I_SAMPLE_EVERY, I_STOP_RULE, I_LISTCAP = range(8)
N_INT = 8

MAXC = 16  # simultaneous contacts a ball can hold

# result slots
R_STATUS, R_STEP, R_REST_STEPS, R_ERR, R_NCOLL, R_AIR_STEPS, R_CONTACT_STEPS = range(7)
R_FREE_STEPS, R_JUMPS, R_JUMPED_STEPS, R_REBUILDS, R_NSAMP, R_NEV, R_NFL, R_OVERFLOW = range(7, 15)
R_NC_END = 15
N_IRES = 16
Q_X, Q_Y, Q_Z, Q_ERRVAL, Q_ERRPARTNER, Q_TAKEOFF_X = range(6)
N_FRES = 6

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
def _contact(nx_, ny_, nz_, delta, pid, v, w, vh, wh, fp, law, clip, dt,
             old_id, old_xi, n_old, new_id, new_xi, n_new, force, torque):
    """Add one contact's force and torque; store its tangential spring. Returns 1 if the contact is new."""
    R = fp[F_R]
    # contact-point velocity (partner fixed); the contact point sits at -R n from the centre
    cvx = v[0] - R * (w[1] * nz_ - w[2] * ny_)
    cvy = v[1] - R * (w[2] * nx_ - w[0] * nz_)
    cvz = v[2] - R * (w[0] * ny_ - w[1] * nx_)
    vn = cvx * nx_ + cvy * ny_ + cvz * nz_
    is_new = 1
    xx = 0.0
    xy = 0.0
    xz = 0.0
    for q in range(n_old):
        if old_id[q] == pid:
            is_new = 0
            xx = old_xi[q, 0]
            xy = old_xi[q, 1]
            xz = old_xi[q, 2]
            break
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
        fn = fp[F_K] * spring - wd * fp[F_ETA] * vn
        kt = fp[F_KT]
        etat = wd * fp[F_ETAT]
    else:
        sd = math.sqrt(delta)
        qd = math.sqrt(sd)
        fn = fp[F_K] * delta * sd - fp[F_ETA] * qd * vn
        kt = fp[F_KT] * sd
        etat = fp[F_ETAT] * qd
    if clip and fn < 0.0:
        fn = 0.0
    vtx = cvx - vn * nx_
    vty = cvy - vn * ny_
    vtz = cvz - vn * nz_
    # half-step slip velocity for the spring's growth
    hvx = vh[0] - R * (wh[1] * nz_ - wh[2] * ny_)
    hvy = vh[1] - R * (wh[2] * nx_ - wh[0] * nz_)
    hvz = vh[2] - R * (wh[0] * ny_ - wh[1] * nx_)
    hn = hvx * nx_ + hvy * ny_ + hvz * nz_
    hvx -= hn * nx_
    hvy -= hn * ny_
    hvz -= hn * nz_
    # keep the spring in the current tangent plane
    xn = xx * nx_ + xy * ny_ + xz * nz_
    xx = xx - xn * nx_ + hvx * dt
    xy = xy - xn * ny_ + hvy * dt
    xz = xz - xn * nz_ + hvz * dt
    ftx = -kt * xx - etat * vtx
    fty = -kt * xy - etat * vty
    ftz = -kt * xz - etat * vtz
    ft2 = ftx * ftx + fty * fty + ftz * ftz
    flim = fp[F_MU] * max(fn, 0.0)
    if ft2 > flim * flim:
        ft = math.sqrt(ft2)
        s = flim / ft
        ftx *= s
        fty *= s
        ftz *= s
        if kt > 0.0:
            # the spring that the Coulomb force implies
            xx = -(ftx + etat * vtx) / kt
            xy = -(fty + etat * vty) / kt
            xz = -(ftz + etat * vtz) / kt
    new_id[n_new] = pid
    new_xi[n_new, 0] = xx
    new_xi[n_new, 1] = xy
    new_xi[n_new, 2] = xz
    force[0] += fn * nx_ + ftx
    force[1] += fn * ny_ + fty
    force[2] += fn * nz_ + ftz
    # torque (-R n) x F_t
    torque[0] += -R * (ny_ * ftz - nz_ * fty)
    torque[1] += -R * (nz_ * ftx - nx_ * ftz)
    torque[2] += -R * (nx_ * fty - ny_ * ftx)
    return is_new


@njit(cache=True)
def _forces(p, v, w, vh, wh, fp, ip, dt, nl, lx, ly, lz, lr, lid,
            old_id, old_xi, n_old, new_id, new_xi, force, torque, newc, errinfo):
    """All contact forces at position p. Returns the contact count, or -ERR code.

    newc receives the partner ids of the contacts that begin now; newc[0..] with count in errinfo[2].
    errinfo[0] = worst overlap / R, errinfo[1] = its partner.
    """
    R = fp[F_R]
    law = ip[I_LAW]
    clip = ip[I_CLIP]
    force[0] = 0.0
    force[1] = 0.0
    force[2] = 0.0
    torque[0] = 0.0
    torque[1] = 0.0
    torque[2] = 0.0
    n_new = 0
    n_begin = 0
    worst = 0.0
    worst_id = 0
    px = p[0]
    py = p[1]
    pz = p[2]
    for q in range(nl):
        ex = px - lx[q]
        ey = py - ly[q]
        ez = pz - lz[q]
        lim = R + lr[q]
        d2 = ex * ex + ey * ey + ez * ez
        if d2 < lim * lim:
            if n_new >= MAXC:
                return -ERR_CONTACTS
            d = math.sqrt(d2)
            inv = 1.0 / d
            delta = lim - d
            if delta > worst:
                worst = delta
                worst_id = lid[q]
            if _contact(ex * inv, ey * inv, ez * inv, delta, lid[q], v, w, vh, wh, fp, law, clip, dt,
                        old_id, old_xi, n_old, new_id, new_xi, n_new, force, torque):
                newc[n_begin] = lid[q]
                n_begin += 1
            n_new += 1
    if pz < R:  # the flat base
        if n_new >= MAXC:
            return -ERR_CONTACTS
        delta = R - pz
        if delta > worst:
            worst = delta
            worst_id = BASE
        if _contact(0.0, 0.0, 1.0, delta, BASE, v, w, vh, wh, fp, law, clip, dt,
                    old_id, old_xi, n_old, new_id, new_xi, n_new, force, torque):
            newc[n_begin] = BASE
            n_begin += 1
        n_new += 1
    if fp[F_SHEET] > 0.0 and px < R:
        # the sheet: a half-plane at top for x < 0, its edge a line along y at (0, top)
        top = fp[F_TOP]
        hz = pz - top
        if hz > 0.0:
            if px <= 0.0:
                d = hz
                nx_ = 0.0
                nz_ = 1.0
            else:
                d = math.sqrt(px * px + hz * hz)
                nx_ = px / d
                nz_ = hz / d
            if d < R:
                if n_new >= MAXC:
                    return -ERR_CONTACTS
                delta = R - d
                if delta > worst:
                    worst = delta
                    worst_id = SHEET
                if _contact(nx_, 0.0, nz_, delta, SHEET, v, w, vh, wh, fp, law, clip, dt,
                            old_id, old_xi, n_old, new_id, new_xi, n_new, force, torque):
                    newc[n_begin] = SHEET
                    n_begin += 1
                n_new += 1
    errinfo[0] = worst / R
    errinfo[1] = worst_id
    errinfo[2] = n_begin
    return n_new


@njit(cache=True)
def _flight_steps(v, gnorm, gap, dt):
    """Whole steps the ball can fly before its surface can have moved by gap."""
    s = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if gnorm > 0.0:
        t = 2.0 * gap / (s + math.sqrt(s * s + 2.0 * gnorm * gap))
    elif s > 0.0:
        t = gap / s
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
    """
    dt = fp[F_DT]
    R = fp[F_R]
    m = fp[F_M]
    inertia = fp[F_I]
    g = np.empty(3)
    g[0] = fp[F_GX]
    g[1] = fp[F_GY]
    g[2] = fp[F_GZ]
    gnorm = math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
    vstop2 = fp[F_VSTOP] * fp[F_VSTOP]
    rest_need = int(math.ceil(fp[F_TREST] / dt - 1e-9))
    lplane = fp[F_LPLANE]
    omax = fp[F_OVERLAP_MAX]
    nmax = ip[I_NMAX]
    every = ip[I_SAMPLE_EVERY]
    stop_rule = ip[I_STOP_RULE]
    skin = fp[F_SKIN]
    rebuild_at = 0.5 * skin

    cap = ip[I_LISTCAP]
    lx = np.empty(cap)
    ly = np.empty(cap)
    lz = np.empty(cap)
    lr = np.empty(cap)
    lid = np.empty(cap, dtype=np.int64)
    ida = np.empty(MAXC, dtype=np.int64)
    xia = np.zeros((MAXC, 3))
    idb = np.empty(MAXC, dtype=np.int64)
    xib = np.zeros((MAXC, 3))
    newc = np.empty(MAXC + 2, dtype=np.int64)
    errinfo = np.zeros(3)
    p = p0.copy()
    v = v0.copy()
    w = w0.copy()
    vh = v0.copy()
    wh = w0.copy()
    vp = v0.copy()
    wp = w0.copy()
    force = np.zeros(3)
    torque = np.zeros(3)
    a = np.zeros(3)
    al = np.zeros(3)

    for k in range(N_IRES):
        ires[k] = 0
    ns_cap = samples.shape[0]
    ne_cap = events.shape[0]
    nf_cap = flights.shape[0]
    n_s = 0
    n_e = 0
    n_f = 0

    bx = p[0]
    by = p[1]
    bz = p[2]
    nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
    n_rebuild = 1
    status = -1
    err = ERR_NONE
    if nl < 0:
        status = ST_ERROR
        err = ERR_LIST
        nl = 0
    nc = _forces(p, v, w, v, w, fp, ip, 0.0, nl, lx, ly, lz, lr, lid,
                 ida, xia, 0, idb, xib, force, torque, newc, errinfo)
    if nc < 0:
        status = ST_ERROR
        err = -nc
        nc = 0
    n_coll = 0
    step = 0
    for q in range(int(errinfo[2])):
        if newc[q] >= BASE:
            n_coll += 1
        if n_e < ne_cap:
            events[n_e, 0] = 0.0
            events[n_e, 1] = p[0]
            events[n_e, 2] = newc[q]
            n_e += 1
        else:
            ires[R_OVERFLOW] = 1
    # the springs live in buffer b now
    n_old = nc
    cur_is_a = False
    for k in range(3):
        a[k] = force[k] / m + g[k]
        al[k] = torque[k] / inertia
    rest = 0
    air_steps = 0
    contact_steps = 0
    free_steps = 0
    jumps = 0
    jumped = 0
    takeoff_t = 0.0
    takeoff_x = p[0]
    next_sample = 0
    if every > 0 and n_s < ns_cap:
        samples[0, 0] = 0.0
        for k in range(3):
            samples[0, 1 + k] = p[k]
            samples[0, 4 + k] = v[k]
            samples[0, 7 + k] = w[k]
        n_s = 1
        next_sample = every

    while status < 0:
        if nc == 0:
            # flight: jump whole steps of the exact parabola while no contact is possible
            dx = p[0] - bx
            dy = p[1] - by
            dz = p[2] - bz
            if dx * dx + dy * dy + dz * dz > rebuild_at * rebuild_at:
                bx = p[0]
                by = p[1]
                bz = p[2]
                nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
                n_rebuild += 1
                if nl < 0:
                    status = ST_ERROR
                    err = ERR_LIST
                    break
            gap = _gap(p[0], p[1], p[2], bx, by, bz, fp, nl, lx, ly, lz, lr)
            nj = _flight_steps(v, gnorm, gap, dt)
            # above the highest grain top nothing can be touched until the centre falls to top + R
            nz_ = _steps_to_plane(p[2], v[2], g[2], fp[F_TOP] + R, dt)
            if nz_ > nj:
                nj = nz_
            nj -= 1
            if nj > nmax - step:
                nj = nmax - step
            if every > 0 and n_s < ns_cap and nj > next_sample - step:
                nj = next_sample - step
            if nj >= 2:
                tj = nj * dt
                for k in range(3):
                    p[k] += v[k] * tj + 0.5 * g[k] * tj * tj
                    v[k] += g[k] * tj
                step += nj
                jumps += 1
                jumped += nj
                air_steps += nj
                rest = 0
                if not (p[0] == p[0] and p[2] == p[2] and v[0] == v[0]):
                    status = ST_ERROR
                    err = ERR_NAN
                    break
                if stop_rule and p[0] > lplane:
                    status = ST_ESCAPED
                    break
                if step >= nmax:
                    status = ST_TIMEOUT
                    break
                if every > 0 and step == next_sample and n_s < ns_cap:
                    samples[n_s, 0] = step * dt
                    for k in range(3):
                        samples[n_s, 1 + k] = p[k]
                        samples[n_s, 4 + k] = v[k]
                        samples[n_s, 7 + k] = w[k]
                    n_s += 1
                    next_sample += every
                continue
        # one velocity Verlet step
        for k in range(3):
            vh[k] = v[k] + 0.5 * dt * a[k]
            wh[k] = w[k] + 0.5 * dt * al[k]
            p[k] += dt * vh[k]
            vp[k] = vh[k] + 0.5 * dt * a[k]
            wp[k] = wh[k] + 0.5 * dt * al[k]
        step += 1
        dx = p[0] - bx
        dy = p[1] - by
        dz = p[2] - bz
        if dx * dx + dy * dy + dz * dz > rebuild_at * rebuild_at:
            bx = p[0]
            by = p[1]
            bz = p[2]
            nl = _build_list(bx, by, bz, fp, ip, gx, gy, gz, gr, gid, cell_start, lx, ly, lz, lr, lid)
            n_rebuild += 1
            if nl < 0:
                status = ST_ERROR
                err = ERR_LIST
                break
        had = nc
        if cur_is_a:
            nc = _forces(p, vp, wp, vh, wh, fp, ip, dt, nl, lx, ly, lz, lr, lid,
                         ida, xia, n_old, idb, xib, force, torque, newc, errinfo)
        else:
            nc = _forces(p, vp, wp, vh, wh, fp, ip, dt, nl, lx, ly, lz, lr, lid,
                         idb, xib, n_old, ida, xia, force, torque, newc, errinfo)
        if nc < 0:
            status = ST_ERROR
            err = -nc
            break
        cur_is_a = not cur_is_a
        n_old = nc
        for k in range(3):
            a[k] = force[k] / m + g[k]
            al[k] = torque[k] / inertia
            v[k] = vh[k] + 0.5 * dt * a[k]
            w[k] = wh[k] + 0.5 * dt * al[k]
        if nc > 0:
            contact_steps += 1
        else:
            free_steps += 1
            air_steps += 1
        t_now = step * dt
        for q in range(int(errinfo[2])):
            if newc[q] >= BASE:
                n_coll += 1
            if n_e < ne_cap:
                events[n_e, 0] = t_now
                events[n_e, 1] = p[0]
                events[n_e, 2] = newc[q]
                n_e += 1
            elif ne_cap > 0:
                ires[R_OVERFLOW] = 1
        if had > 0 and nc == 0:
            takeoff_x = p[0]
        if nf_cap > 0:
            if had > 0 and nc == 0:
                takeoff_t = t_now
                takeoff_x = p[0]
            elif had == 0 and nc > 0:
                if n_f < nf_cap:
                    flights[n_f, 0] = takeoff_t
                    flights[n_f, 1] = t_now
                    flights[n_f, 2] = p[0] - takeoff_x
                    n_f += 1
                else:
                    ires[R_OVERFLOW] = 1
        if not (p[0] == p[0] and p[1] == p[1] and p[2] == p[2] and v[0] == v[0] and v[1] == v[1]
                and v[2] == v[2] and w[0] == w[0] and w[1] == w[1] and w[2] == w[2]):
            status = ST_ERROR
            err = ERR_NAN
            break
        if errinfo[0] > omax:
            status = ST_ERROR
            err = ERR_OVERLAP
            break
        if every > 0 and step == next_sample and n_s < ns_cap:
            samples[n_s, 0] = t_now
            for k in range(3):
                samples[n_s, 1 + k] = p[k]
                samples[n_s, 4 + k] = v[k]
                samples[n_s, 7 + k] = w[k]
            n_s += 1
            next_sample += every
        if stop_rule:
            if v[0] * v[0] + v[1] * v[1] + v[2] * v[2] < vstop2:
                rest += 1
                if rest >= rest_need:
                    status = ST_TRAPPED
                    break
            else:
                rest = 0
            if p[0] > lplane:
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
    fres[Q_X] = p[0]
    fres[Q_Y] = p[1]
    fres[Q_Z] = p[2]
    fres[Q_ERRVAL] = errinfo[0]
    fres[Q_ERRPARTNER] = errinfo[1]
    fres[Q_TAKEOFF_X] = takeoff_x
    ires[R_NC_END] = nc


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
