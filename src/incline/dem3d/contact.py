"""The contact law of a ball on a fixed partner: the one place that says what force and torque a contact gives.

Setup (Python): contact_constants (k, η, k_t, η_t from the contact time and e_n), rolling_constants,
effective_restitution. Kernel (numba, scalars in and out): contact_force, rolling_torque.

Normal force: linear spring-dashpot, k = m (π² + ln² e_n)/t_c² and η = -2 m ln e_n / t_c, which solve
the damped oscillator whose half period is t_c (the grain is fixed, so the effective mass is the
ball's); or Hertz, F = k δ^{3/2} + η δ^{1/4} δ̇, with the dashpot coefficient that gives e_n.
Tangential force: a Cundall–Strack spring k_t = 2/7 k with the same damping ratio as the normal one,
capped at μ F_n. Rolling resistance: an EPSD torque spring capped at μ_r · lever · F_n (rolling_torque).

Clipping convention (Params.clip_normal): False (the default) lets the linear dashpot pull at the end
of a contact, so that the restitution is exactly e_n. True clips F_n at zero (no attraction); the
contact then ends when the force vanishes, before the overlap does, and the same η gives a larger
effective restitution: 0.632 for e_n = 0.6 (effective_restitution computes it).
"""
import functools
import math

from numba import njit

# The Hertz constants enter every hertz trajectory, and a chaotic trajectory turns a last-bit difference
# into micrometres: they are integrated with +, -, *, / and sqrt only (IEEE-exact, in a fixed order, no
# BLAS, no numpy SIMD dispatch, no libm), so every x86-64 CPU gets the same bits. solve_ivp did not:
# its steps go through OpenBLAS, whose kernel is chosen per CPU (SkylakeX and Haswell differ).
_HERTZ_STEP = 2.0**-16     # RK4 step in the impact's time unit; e and duration within 1e-7 (tests)
_HERTZ_SPAN = 50.0         # an impact not over by then is overdamped


@njit(cache=True)
def _hertz_accel(u, v, alpha):
    if u <= 0.0:
        return 0.0
    q = math.sqrt(u)
    return -(u * q) - alpha * math.sqrt(q) * v


@njit(cache=True)
def _hertz_end(u, v, alpha, clip):
    """The quantity whose sign change ends the contact: the overlap, or (clipped) the force."""
    if not clip:
        return u
    return -_hertz_accel(u, v, alpha) if u > 0.0 else -1.0


@njit(cache=True)
def _hertz_impact_rk4(alpha, clip, h, span):
    """u'' = -u^{3/2} - α u^{1/4} u', u(0) = 0, u'(0) = 1 by classical RK4 with step h; the end (u = 0,
    or the force = 0 when clipped) is located on the step's cubic Hermite interpolant by bisection.
    Returns (e, duration); (0, inf) if the contact has not ended by span."""
    u = 0.0
    v = 1.0
    s = 0.0
    while s < span:
        k1v = _hertz_accel(u, v, alpha)
        k2u = v + 0.5 * h * k1v
        k2v = _hertz_accel(u + 0.5 * h * v, k2u, alpha)
        k3u = v + 0.5 * h * k2v
        k3v = _hertz_accel(u + 0.5 * h * k2u, k3u, alpha)
        k4u = v + h * k3v
        k4v = _hertz_accel(u + h * k3u, k4u, alpha)
        un = u + h / 6.0 * (v + 2.0 * k2u + 2.0 * k3u + k4u)
        vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        if s > 0.0 and _hertz_end(un, vn, alpha, clip) <= 0.0:
            lo = 0.0
            hi = 1.0
            vt = vn
            for _ in range(64):
                t = 0.5 * (lo + hi)
                t2 = t * t
                t3 = t2 * t
                ut = (2.0 * t3 - 3.0 * t2 + 1.0) * u + (t3 - 2.0 * t2 + t) * h * v \
                    + (3.0 * t2 - 2.0 * t3) * un + (t3 - t2) * h * vn
                vt = (6.0 * t2 - 6.0 * t) / h * (u - un) + (3.0 * t2 - 4.0 * t + 1.0) * v \
                    + (3.0 * t2 - 2.0 * t) * vn
                if _hertz_end(ut, vt, alpha, clip) > 0.0:
                    lo = t
                else:
                    hi = t
            return -vt, s + hi * h
        u = un
        v = vn
        s += h
    return 0.0, math.inf


def _hertz_impact(alpha, clip):
    """Dimensionless Hertz impact u'' = -u^{3/2} - α u^{1/4} u', u(0)=0, u'(0)=1: (e, duration)."""
    e, duration = _hertz_impact_rk4(float(alpha), bool(clip), _HERTZ_STEP, _HERTZ_SPAN)
    return float(e), float(duration)


@functools.lru_cache(maxsize=64)
def _hertz_alpha(e_n, clip):
    """The Hertz dashpot coefficient α that gives restitution e_n, and the impact's duration."""
    # brentq is scalar C arithmetic: no dispatch by CPU
    from scipy.optimize import brentq
    if e_n >= 1.0:
        return 0.0, _hertz_impact(0.0, clip)[1]
    alpha = brentq(lambda a: _hertz_impact(a, clip)[0] - e_n, 0.0, 5.0, xtol=1e-12)
    return alpha, _hertz_impact(alpha, clip)[1]


def contact_constants(params, mass):
    """(k, η, k_t, η_t) for a ball of this mass; for hertz, F = k δ^{3/2} + η δ^{1/4} δ̇."""
    e = params.e_n
    if params.contact_law == "linear":
        lne = math.log(e)
        k = mass * (math.pi**2 + lne**2) / params.t_c**2
        eta = -2.0 * mass * lne / params.t_c
        kt = 2.0 / 7.0 * k
    else:
        alpha, s_c = _hertz_alpha(e, bool(params.clip_normal))
        # duration t_c = s_c T with T = (m² / (k² v))^{1/5} at v = hertz_v_ref
        T = params.t_c / s_c
        k = mass / (T**2.5 * math.sqrt(params.hertz_v_ref))
        eta = alpha * math.sqrt(mass * k)
        kt = 2.0 / 7.0 * 1.5 * k    # times sqrt(δ): 2/7 of the tangent stiffness dF/dδ
    etat = 2.0 / 7.0 * eta if params.tangential_damping else 0.0
    return k, eta, kt, etat


def rolling_constants(params, mass, R, k):
    """(k_r / lever², c_r / lever) of the EPSD rolling spring; for hertz the kernel scales k by the
    tangent stiffness 1.5 √δ (and so k_r, whichever convention).

    roll_spring "ai2011" (Ai et al., Powder Technol. 206, 269 (2011)): k_r = 2.25 μ_r² lever² k and a
    dashpot c_r = 2 η_r sqrt(I_r k_r), I_r = I + m R² = 7/5 m R² the ball's rolling inertia about the
    contact (the partner is fixed). "epsd2" (LIGGGHTS rolling_model_epsd2.h: kr = kt · reff²): k_r =
    k_t lever² = 2/7 k lever² and no dashpot; with the ball's lever at μ_r 0.04 it is ~80× stiffer than
    ai2011. Either is multiplied by params.roll_stiffness.
    """
    if params.roll_spring == "epsd2":
        return 2.0 / 7.0 * k * params.roll_stiffness, 0.0
    kr0 = 2.25 * params.mu_roll**2 * k * params.roll_stiffness
    cr0 = 2.0 * params.roll_damping * math.sqrt(1.4 * mass * R * R * kr0)
    return kr0, cr0


def effective_restitution(params):
    """The restitution a head-on impact on a fixed grain really has under these params (no gravity)."""
    if params.contact_law == "hertz":
        alpha, _ = _hertz_alpha(params.e_n, bool(params.clip_normal))
        return _hertz_impact(alpha, bool(params.clip_normal))[0]
    if not params.clip_normal or params.e_n >= 1.0:
        return params.e_n
    # damped oscillator x = e^{-γt} sin(ωt) (m = 1, t_c = 1): the force k x + η ẋ vanishes at t*
    lne = math.log(params.e_n)
    k, eta = math.pi**2 + lne**2, -2.0 * lne
    gam = eta / 2.0
    om = math.sqrt(k - gam * gam)
    ts = (math.pi - math.atan2(eta * om, k - eta * gam)) / om
    return -math.exp(-gam * ts) * (math.cos(om * ts) - gam / om * math.sin(om * ts))


@njit(cache=True, inline="always")
def contact_force(nx_, ny_, nz_, delta, is_new, vx, vy, vz, wx, wy, wz, hx, hy, hz, hwx, hwy, hwz,
                   xx, xy, xz, R, k, eta, kt0, etat0, mu, law, clip, dt):
    """One contact's force on the ball and its new tangential spring (scalars in, scalars out).

    n points from the partner to the ball's centre; v, w are the predicted velocities the dashpots
    see, h, hw the half-step ones the spring grows with; xx, xy, xz the spring before the step.
    Returns (force, torque, spring) as 9 numbers, then what the energy ledger splits the force by: the
    normal dashpot's part of F_n (as applied: with clipping, what cancels the spring) and whether the
    tangential force sits at its Coulomb cap (below it the tangential dashpot's part is F_t + k_t ξ).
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
        fs = k * spring
        fn = fs - wd * eta * vn
        kt = kt0
        etat = wd * etat0
    else:
        sd = math.sqrt(delta)
        qd = math.sqrt(sd)
        fs = k * delta * sd
        fn = fs - eta * qd * vn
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
    capped = ft2 > flim * flim
    if capped:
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
            xx, xy, xz, fn - fs, capped)


@njit(cache=True, inline="always")
def rolling_torque(nx_, ny_, nz_, fn, wx, wy, wz, hwx, hwy, hwz, mx, my, mz, lever, kr, cr, mu_r, dt):
    """EPSD rolling resistance (Ai et al., Powder Technol. 206, 269 (2011), model C) on the ball.

    A torque spring M grows by -k_r ω_r dt, ω_r the ball's angular velocity perpendicular to n (the
    partner is fixed), and is capped at μ_r · lever · F_n; below the cap a dashpot -c_r ω_r adds to
    it (the sum capped at μ_r · lever · F_n too), at the cap the damping is off. w is the predicted
    angular velocity the dashpot sees, hw the half-step one the spring grows with. Returns (torque,
    spring) as 6 numbers and whether the spring sits at its cap (the energy ledger's split).
    """
    if fn <= 0.0 or lever <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, True    # a cap of zero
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
        return mx, my, mz, mx, my, mz, True
    wn = wx * nx_ + wy * ny_ + wz * nz_
    tx = mx - cr * (wx - wn * nx_)
    ty = my - cr * (wy - wn * ny_)
    tz = mz - cr * (wz - wn * nz_)
    # the dashpot only settles the spring's oscillations: spring and dashpot together never resist
    # more than the fully mobilised torque (else a contact whose load rises faster than its spring
    # winds up would brake the spin by c_r ω, far beyond μ_r · lever · F_n)
    t2 = tx * tx + ty * ty + tz * tz
    if t2 > mmax * mmax:
        s = mmax / math.sqrt(t2)
        tx *= s
        ty *= s
        tz *= s
    return tx, ty, tz, mx, my, mz, False
