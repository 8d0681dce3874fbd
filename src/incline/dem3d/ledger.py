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

from numba import njit

from incline.dem3d.layout import (
    N_CHANNELS,
    NORMAL_DASHPOT,
    ROLLING_DASHPOT,
    ROLLING_FRICTION,
    SLIDING,
    TANGENTIAL_DASHPOT,
)


@njit(cache=True, inline="always")
def add(chan, c, fx, fy, fz, tx, ty, tz):
    chan[c, 0] += fx
    chan[c, 1] += fy
    chan[c, 2] += fz
    chan[c, 3] += tx
    chan[c, 4] += ty
    chan[c, 5] += tz


@njit(cache=True, inline="always")
def charge(lost, chan, scale, vx, vy, vz, wx, wy, wz):
    """Charge each channel scale times its power F·v + T·ω (its energy lost is minus its work)."""
    for c in range(N_CHANNELS):
        lost[c] -= scale * (chan[c, 0] * vx + chan[c, 1] * vy + chan[c, 2] * vz
                            + chan[c, 3] * wx + chan[c, 4] * wy + chan[c, 5] * wz)


@njit(cache=True, inline="always")
def charge_half(lost, chan, scale, hdt, vx, vy, vz, wx, wy, wz, ax, ay, az, alx, aly, alz):
    """The run's first evaluation acts over its second half kick only, the last one over its first:
    charge scale (±dt/2) times the power at v + a dt/4, the mean velocity of that half kick."""
    charge(lost, chan, scale, vx + 0.5 * hdt * ax, vy + 0.5 * hdt * ay, vz + 0.5 * hdt * az,
           wx + 0.5 * hdt * alx, wy + 0.5 * hdt * aly, wz + 0.5 * hdt * alz)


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
def open_evaluation(chan, matched, n_old):
    """A force evaluation begins: no channel has a force yet, no contact of the last step is found
    again yet. Returns the springs' stored energy so far (0)."""
    for c in range(N_CHANNELS):
        for j in range(6):
            chan[c, j] = 0.0
    for q in range(n_old):
        matched[q] = False
    return 0.0


# The pieces below read and write their arrays on every path, and branch on scalars only: numba
# increfs an inlined piece's array arguments on entry and decrefs them after their last use, and an
# array whose last use sits in one branch leaves a pair LLVM's refcount pruning cannot remove: two
# atomic operations per array per contact (measured: the ledger's step 2-3x slower).

@njit(cache=True, inline="always")
def charge_contact(chan, lost, tab_xi, old, q, new, c, matched, touched, n_touched, stored, s, rolling,
                   pid, delta, ncx, ncy, ncz, forces):
    """One contact's channels: its normal dashpot, its tangential force (the dashpot's part below the
    cap, the whole at it: sliding, with the stored energy the cap took), its rolling torque (likewise:
    dashpot or rolling friction); its springs' energy stored, and the grains touched. Slot q of the
    last step (-1 if new) holds the springs' energies then; slot c of this one gets them now.
    forces: what step.one_contact returned. Returns (stored energy so far, grains touched)."""
    cfx, cfy, cfz, ctx, cty, ctz, xx, xy, xz, fnd, slid, rmx, rmy, rmz, mx, my, mz, at_cap, krc = forces
    carried = q >= 0
    k = max(q, 0)
    e_t_old = tab_xi[old, k, 6]
    e_r_old = tab_xi[old, k, 7]
    matched[k] = matched[k] or carried
    if not carried:
        e_t_old = 0.0
        e_r_old = 0.0
    fn = cfx * ncx + cfy * ncy + cfz * ncz
    add(chan, NORMAL_DASHPOT, fnd * ncx, fnd * ncy, fnd * ncz, 0.0, 0.0, 0.0)
    ktc = s.kt if s.law == 0 else s.kt * math.sqrt(delta)    # the law's k_t (∝ √δ for hertz)
    e_t = 0.5 * ktc * (xx * xx + xy * xy + xz * xz)
    if slid:     # at the cap the whole tangential force slides, and the energy the cap took is lost
        tch = SLIDING
        dfx, dfy, dfz = cfx - fn * ncx, cfy - fn * ncy, cfz - fn * ncz
        dtx, dty, dtz = ctx, cty, ctz
        slide = e_t_old - e_t
    else:        # below it, the dashpot's part of F_t = -k_t ξ - η_t v_t
        tch = TANGENTIAL_DASHPOT
        dfx = cfx - fn * ncx + ktc * xx
        dfy = cfy - fn * ncy + ktc * xy
        dfz = cfz - fn * ncz + ktc * xz
        R = s.R
        dtx, dty, dtz = -R * (ncy * dfz - ncz * dfy), -R * (ncz * dfx - ncx * dfz), -R * (ncx * dfy - ncy * dfx)
        slide = 0.0
    add(chan, tch, dfx, dfy, dfz, dtx, dty, dtz)
    lost[SLIDING] += slide
    tab_xi[new, c, 6] = e_t
    stored += normal_energy(s.k, delta, s.law) + e_t
    g = max(pid, 0)     # touched has room for grain 0 even on a bed without grains
    seen = touched[g]
    fresh = not (carried or pid < 0 or seen)
    touched[g] = seen or fresh
    if fresh:
        n_touched += 1
    # the rolling spring: with rolling resistance off every term is 0 and adds nothing
    e_r = 0.0
    rch = ROLLING_DASHPOT
    dtx = dty = dtz = roll = 0.0
    if rolling:
        e_r = 0.5 * (mx * mx + my * my + mz * mz) / krc if krc > 0.0 else 0.0
        if at_cap:
            rch = ROLLING_FRICTION
            dtx, dty, dtz = rmx, rmy, rmz
            roll = e_r_old - e_r
        else:
            dtx, dty, dtz = rmx - mx, rmy - my, rmz - mz
    add(chan, rch, 0.0, 0.0, 0.0, dtx, dty, dtz)
    lost[ROLLING_FRICTION] += roll
    tab_xi[new, c, 7] = e_r
    stored += e_r
    return stored, n_touched


@njit(cache=True, inline="always")
def charge_ended(lost, tab_xi, old, n_old, matched):
    """A contact of the last step not found again takes its springs' stored energy with it."""
    for q in range(n_old):
        ended = not matched[q]
        e_t = tab_xi[old, q, 6]
        e_r = tab_xi[old, q, 7]
        if ended:
            lost[SLIDING] += e_t
            lost[ROLLING_FRICTION] += e_r


@njit(cache=True, inline="always")
def off_sheet(was_on_sheet, on_sheet, ke_off, x_off, z_off, mass, inertia, px, pz, vx, vy, vz, wx, wy, wz):
    """The ball's kinetic energy and place when it last left the launch sheet."""
    if was_on_sheet and not on_sheet:
        return kinetic(mass, inertia, vx, vy, vz, wx, wy, wz), px, pz
    return ke_off, x_off, z_off


@njit(cache=True)
def write_ledger(results, b, s, p0, v0, w0, px, py, pz, vx, vy, vz, wx, wy, wz, lost, stored_start, stored,
                 ke_off, x_off, z_off, n_long, long_length, n_touched):
    """The ledger's fields of the ball's record (zeros in the channels when the ledger is off)."""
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
    out.kinetic_off_sheet = ke_off
    out.x_off_sheet = x_off
    out.z_off_sheet = z_off
    out.n_flights_long = n_long
    out.flight_long_length = long_length
    out.n_grains_touched = n_touched
