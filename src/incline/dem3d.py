"""Soft-sphere DEM of one steel ball on a fixed bed of grains (Dippel et al., PRE 54 6845, PRE 56 3645).

Public: Params, trace, run_batch, launch_state, contact_constants, rolling_constants, effective_restitution.
Units are SI; the frame is the plane's: x downhill, y across the slope (periodic with the bed's
width), z normal to the plane; gravity is g (sin θ, 0, -cos θ). The kernels live in _dem3d_kernel.

Contacts: the bed's grains (fixed spheres), the flat base z = 0, and the smooth launch sheet, a
half-plane at the grain-top height covering x < 0 whose edge (x = 0) acts as a line contact, so the
ball rolls over the edge as over a corner. Normal force: linear spring-dashpot (or Hertz with a
restitution-preserving dashpot); tangential force: a Cundall–Strack spring k_t = 2/7 k with the same
damping ratio as the normal one, capped at μ F_n. The grain is fixed, so the effective mass is the
ball's mass.

Clipping convention (Params.clip_normal): False (the default) lets the linear dashpot pull at the end
of a contact, so that the restitution is exactly e_n: k = m (π² + ln² e_n)/t_c² and
η = -2 m ln e_n / t_c solve the damped oscillator whose half period is t_c. True clips F_n at zero
(no attraction); the contact then ends when the force vanishes, before the overlap does, and the
same η gives a larger effective restitution: 0.632 for e_n = 0.6 (effective_restitution computes it).
"""
import functools
import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from incline import records
from incline import _dem3d_kernel as K

ROLL_LEVERS = ("ball", "reduced")
STATUS_NAMES = {records.TRAPPED: "trapped", records.ESCAPED: "escaped", records.TIMEOUT: "timeout",
                records.ERROR: "error"}


@dataclass(frozen=True)
class Params:
    e_n: float = 0.6             # normal restitution of a ball-grain impact
    mu: float = 0.13             # Coulomb friction coefficient
    t_c: float = 5.0e-5          # contact duration, s; the overlap at 0.5 m/s is v t_c/π ≈ 8 µm (< 1% of R = 1 mm)
    dt: float | None = None      # time step, s; None → t_c/50, the coarsest allowed
    g: float = 9.81              # gravity, m s-2
    density: float = 7850.0      # ball density, kg m-3 (steel)
    v_stop: float = 1.0e-3       # a ball slower than this, m/s, ...
    t_rest: float = 0.05         # ... for this long, s, is trapped
    t_max: float = 20.0          # simulated time before a timeout, s
    plane_length: float | None = None   # escape beyond this x, m; None → the bed's length
    contact_law: str = "linear"  # "linear" spring-dashpot or "hertz" (F ∝ δ^3/2, dashpot ∝ δ^1/4 δ̇)
    clip_normal: bool = False    # clip F_n at zero (no attraction): raises the effective e, see module doc
    tangential_damping: bool = True    # tangential dashpot with the normal damping ratio (η_t = 2/7 η)
    hertz_v_ref: float = 0.1     # hertz only: the impact speed, m/s, whose contact lasts t_c
    mu_roll: float = 0.0         # rolling resistance coefficient (EPSD): torque cap μ_r · lever · F_n; 0 = off
    roll_lever: str = "ball"     # lever arm: "ball" (R) or "reduced" (R r/(R + r), LIGGGHTS epsd2)
    roll_damping: float = 0.3    # damping ratio of the rolling spring below its cap (Ai et al. 2011)

    def __post_init__(self):
        def need(ok, field, what):
            if not ok:
                raise ValueError(f"dem3d.Params.{field}={getattr(self, field)!r}: {what}")

        def real(field):
            value = getattr(self, field)
            return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)

        for field in ("e_n", "mu", "t_c", "g", "density", "v_stop", "t_rest", "t_max", "hertz_v_ref",
                      "mu_roll", "roll_damping"):
            need(real(field), field, "must be a finite number")
        need(0.0 < self.e_n <= 1.0, "e_n", "restitution must lie in (0, 1]")
        need(self.mu >= 0.0, "mu", "friction coefficient must be >= 0")
        need(self.t_c > 0.0, "t_c", "contact time must be > 0")
        need(self.g >= 0.0, "g", "gravity must be >= 0")
        need(self.density > 0.0, "density", "must be > 0")
        need(self.v_stop > 0.0, "v_stop", "must be > 0")
        need(self.t_rest > 0.0, "t_rest", "must be > 0")
        need(self.t_max > 0.0, "t_max", "must be > 0")
        need(self.hertz_v_ref > 0.0, "hertz_v_ref", "must be > 0")
        need(0.0 <= self.mu_roll <= 1.0, "mu_roll", "rolling resistance coefficient must lie in [0, 1]")
        need(self.roll_lever in ROLL_LEVERS, "roll_lever", f"must be one of {', '.join(ROLL_LEVERS)}")
        need(0.0 <= self.roll_damping <= 1.0, "roll_damping", "damping ratio must lie in [0, 1]")
        if self.dt is not None:
            need(real("dt") and self.dt > 0.0, "dt", "must be a positive number or None")
            need(self.dt <= self.t_c / 50.0 * (1.0 + 1e-9), "dt",
                 f"must be <= t_c/50 = {self.t_c / 50.0:.6g} s")
        if self.plane_length is not None:
            need(real("plane_length") and self.plane_length > 0.0, "plane_length", "must be > 0 or None")
        need(self.contact_law in ("linear", "hertz"), "contact_law", "must be 'linear' or 'hertz'")
        need(isinstance(self.clip_normal, (bool, np.bool_)), "clip_normal", "must be a bool")
        need(isinstance(self.tangential_damping, (bool, np.bool_)), "tangential_damping", "must be a bool")

    @property
    def time_step(self):
        """The step actually used, s."""
        return self.t_c / 50.0 if self.dt is None else float(self.dt)


# --- contact constants -------------------------------------------------------------------------

def _hertz_impact(alpha, clip):
    """Dimensionless Hertz impact u'' = -u^{3/2} - α u^{1/4} u', u(0)=0, u'(0)=1: (e, duration)."""
    from scipy.integrate import solve_ivp

    def rhs(s, y):
        u = max(y[0], 0.0)
        return [y[1], -u**1.5 - alpha * u**0.25 * y[1]]

    def ends(s, y):
        u = max(y[0], 0.0)
        return u**1.5 + alpha * u**0.25 * y[1] if clip else y[0]
    ends.terminal = True
    ends.direction = -1
    sol = solve_ivp(rhs, (1e-9, 50.0), [1e-9, 1.0], events=ends, rtol=1e-11, atol=1e-13, max_step=0.01)
    if sol.t_events[0].size == 0:
        return 0.0, math.inf     # overdamped: the ball never comes back out
    return -sol.y_events[0][0][1], sol.t_events[0][0]


@functools.lru_cache(maxsize=64)
def _hertz_alpha(e_n, clip):
    """The Hertz dashpot coefficient α that gives restitution e_n, and the impact's duration."""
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
    """(k_r / lever², c_r / lever) of the EPSD rolling spring, Ai et al. (2011): k_r = 2.25 μ_r² lever² k
    and c_r = 2 η_r sqrt(I_r k_r), I_r = I + m R² = 7/5 m R² the ball's rolling inertia about the contact
    (the partner is fixed). For hertz the kernel scales k by the tangent stiffness 1.5 √δ."""
    kr0 = 2.25 * params.mu_roll**2 * k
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


# --- the bed as kernel arrays --------------------------------------------------------------------

def _ball_mass(R, params):
    return params.density * 4.0 / 3.0 * math.pi * R**3


_GRIDS = {}


def _grid(x, y, z, r, width):
    """Grains sorted into a cell grid over (x, y); y periodic with the bed's width."""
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


def _bed_grid(bed):
    """The bed's cell grid, cached by content so that batches on one bed sort it once."""
    x, y, z, r = (np.ascontiguousarray(bed[v].values, dtype=np.float64) for v in ("x", "y", "z", "r"))
    width = float(bed.attrs["width"])
    key = (x.size, width) + tuple(hash(a.tobytes()) for a in (x, y, z, r))
    if key not in _GRIDS:
        if len(_GRIDS) >= 8:
            _GRIDS.pop(next(iter(_GRIDS)))
        _GRIDS[key] = _grid(x, y, z, r, width)
    return _GRIDS[key]


def _setup(bed, D, theta_deg, params, t_max, sample_every, stop_rule, jumps=True):
    if not (isinstance(D, (int, float, np.floating)) and D > 0 and math.isfinite(D)):
        raise ValueError(f"dem3d: ball diameter D={D!r} must be a positive number (m)")
    if not math.isfinite(theta_deg):
        raise ValueError(f"dem3d: theta_deg={theta_deg!r} must be finite")
    R = 0.5 * float(D)
    grid = _bed_grid(bed)
    m = _ball_mass(R, params)
    k, eta, kt, etat = contact_constants(params, m)
    th = math.radians(theta_deg)
    top = float(bed.attrs.get("top_height", grid["top"]))
    top = max(top, grid["top"])
    # the skin trades neighbour-list length against rebuilds: a fraction of the grain size
    skin = 0.25 * grid["rmin"] if grid["rmin"] > 0 else 0.1 * R
    skin = min(skin, 0.1 * R)
    dt = params.time_step
    fp = np.zeros(K.N_FLOAT)
    fp[K.F_DT] = dt
    fp[K.F_R] = R
    fp[K.F_M] = m
    fp[K.F_I] = 0.4 * m * R * R
    fp[K.F_GX] = params.g * math.sin(th)
    fp[K.F_GY] = 0.0
    fp[K.F_GZ] = -params.g * math.cos(th)
    fp[K.F_K], fp[K.F_ETA], fp[K.F_KT], fp[K.F_ETAT] = k, eta, kt, etat
    fp[K.F_MU] = params.mu
    fp[K.F_TOP] = top
    fp[K.F_VSTOP] = params.v_stop
    fp[K.F_TREST] = params.t_rest
    fp[K.F_LPLANE] = float(params.plane_length if params.plane_length is not None else bed.attrs["length"])
    fp[K.F_SKIN] = skin
    fp[K.F_RMAX] = grid["rmax"]
    fp[K.F_ZGMAX] = grid["zgmax"]
    fp[K.F_W] = float(bed.attrs["width"])
    fp[K.F_X0] = grid["x0"]
    fp[K.F_CX] = grid["cx"]
    fp[K.F_CY] = grid["cy"]
    fp[K.F_OVERLAP_MAX] = 0.05
    fp[K.F_SHEET] = 1.0
    fp[K.F_MU_ROLL] = params.mu_roll
    fp[K.F_KR0], fp[K.F_CR0] = rolling_constants(params, m, R, k)
    ip = np.zeros(K.N_INT, dtype=np.int64)
    ip[K.I_LAW] = 0 if params.contact_law == "linear" else 1
    ip[K.I_CLIP] = int(bool(params.clip_normal))
    ip[K.I_NMAX] = int(math.floor(t_max / dt + 1e-9))
    ip[K.I_NX] = grid["nx"]
    ip[K.I_NY] = grid["ny"]
    ip[K.I_SAMPLE_EVERY] = sample_every
    ip[K.I_STOP_RULE] = int(bool(stop_rule))
    ip[K.I_JUMPS] = int(bool(jumps))
    ip[K.I_LEVER] = K.LEVER_BALL if params.roll_lever == "ball" else K.LEVER_REDUCED
    reach = R + grid["rmax"] + skin
    span = int(math.ceil(2.0 * reach / min(grid["cx"], grid["cy"]))) + 2
    ip[K.I_LISTCAP] = max(16, span * span * max(grid["occupancy"], 1))
    return grid, fp, ip


def _error_reason(code, t, value, partner):
    if code == K.ERR_NAN:
        return f"non-finite state at t={t:.6g} s"
    if code == K.ERR_OVERLAP:
        return f"overlap {value:.3g} R with partner {int(partner)} exceeds 0.05 R at t={t:.6g} s"
    if code == K.ERR_LIST:
        return "neighbour list capacity exceeded"
    if code == K.ERR_CONTACTS:
        return f"more than {K.MAXC} simultaneous contacts at t={t:.6g} s"
    return f"error code {code}"


def _vec3(v, name):
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"dem3d.trace: {name} must be a finite 3-vector, got {v!r}")
    return a


def launch_state(bed, D, V_i, y, params=None, theta_deg=0.0):
    """Centre, velocity and spin of a ball leaving the sheet's edge rolling at V_i (y across the slope).

    The centre sits above the edge (x = 0) at top_height + R, lowered by the static overlap under
    gravity so that the ball starts in equilibrium on the sheet; ω = V_i/R about +y rolls it downhill.
    """
    params = params or Params()
    R = 0.5 * float(D)
    top = max(float(bed.attrs.get("top_height", 0.0)), _bed_grid(bed)["top"])
    m = _ball_mass(R, params)
    k = contact_constants(params, m)[0]
    load = m * params.g * math.cos(math.radians(theta_deg))
    sag = load / k if params.contact_law == "linear" else (load / k) ** (2.0 / 3.0)
    return (np.array([0.0, float(y), top + R - sag]), np.array([float(V_i), 0.0, 0.0]),
            np.array([0.0, float(V_i) / R, 0.0]))


# --- public API ----------------------------------------------------------------------------------

def trace(bed, D, theta_deg, pos, vel, omega, params=None, t_max=None, sample_dt=1e-3, stop_rule=True,
          jumps=True):
    """One ball's trajectory from an arbitrary state, sampled every sample_dt (rounded to whole steps).

    Returns a Dataset with x, y, z, vx, vy, vz, wx, wy, wz on `time` (y unwrapped across the periodic
    strip); the contacts that begin (collision_time, collision_x, collision_grain: grain index, -1 base,
    -2 sheet) on `collision`; the flights (flight_start, flight_end, flight_length in x) on `flight`;
    attrs small_bounce_time (end of the last flight at least R long, when contacts follow it; 0 if no
    flight is that long; NaN if the run ends in such a flight), status, stop_time, stop_distance,
    error_reason. With stop_rule the run ends as run_batch's do (trapped, escaped or t_max).
    jumps=False steps through flights too (for checks and benchmarks; same trajectory, slower).
    """
    params = params or Params()
    t_max = params.t_max if t_max is None else float(t_max)
    p0, v0, w0 = _vec3(pos, "pos"), _vec3(vel, "vel"), _vec3(omega, "omega")
    dt = params.time_step
    every = max(1, int(round(sample_dt / dt)))
    grid, fp, ip = _setup(bed, D, theta_deg, params, t_max, every, stop_rule, jumps)
    nmax = int(ip[K.I_NMAX])
    ns = nmax // every + 2
    ne, nf = 4096, 4096
    while True:
        samples = np.zeros((ns, 10))
        events = np.zeros((ne, 3))
        flights = np.zeros((nf, 3))
        ires = np.zeros(K.N_IRES, dtype=np.int64)
        fres = np.zeros(K.N_FRES)
        K._run_ball(p0, v0, w0, fp, ip, grid["x"], grid["y"], grid["z"], grid["r"], grid["id"],
                    grid["start"], samples, events, flights, ires, fres)
        if not ires[K.R_OVERFLOW]:
            break
        ne, nf = ne * 8, nf * 8
    R = fp[K.F_R]
    s = samples[: ires[K.R_NSAMP]]
    e = events[: ires[K.R_NEV]]
    f = flights[: ires[K.R_NFL]]
    status = int(ires[K.R_STATUS])
    steps = int(ires[K.R_STEP])
    names = ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")
    units = ("m",) * 3 + ("m s-1",) * 3 + ("s-1",) * 3
    ds = xr.Dataset(
        {n: ("time", s[:, 1 + i], {"units": u}) for i, (n, u) in enumerate(zip(names, units))},
        coords={"time": ("time", s[:, 0], {"units": "s"})},
    )
    ds["collision_time"] = ("collision", e[:, 0], {"units": "s", "long_name": "time a contact begins"})
    ds["collision_x"] = ("collision", e[:, 1], {"units": "m", "long_name": "ball centre x then"})
    ds["collision_grain"] = ("collision", e[:, 2].astype(np.int64),
                             {"units": "1", "long_name": "partner: grain index, -1 base, -2 sheet"})
    ds["flight_start"] = ("flight", f[:, 0], {"units": "s", "long_name": "time the last contact ends"})
    ds["flight_end"] = ("flight", f[:, 1], {"units": "s", "long_name": "time the next contact begins"})
    ds["flight_length"] = ("flight", f[:, 2], {"units": "m", "long_name": "x distance flown"})
    big = np.nonzero(f[:, 2] >= R)[0]
    small = float(f[big[-1], 1]) if big.size else 0.0
    if ires[K.R_NC_END] == 0 and fres[K.Q_X] - fres[K.Q_TAKEOFF_X] >= R:
        small = math.nan    # the run ends in a long flight: the bounces never became small
    rest_steps = int(ires[K.R_REST_STEPS])
    ds.attrs.update(
        small_bounce_time=small, status=status, status_name=STATUS_NAMES.get(status, "?"),
        stop_time=(steps - rest_steps) * dt, stop_distance=float(fres[K.Q_X]),
        error_reason=_error_reason(int(ires[K.R_ERR]), steps * dt, fres[K.Q_ERRVAL], fres[K.Q_ERRPARTNER])
        if status == records.ERROR else "",
        D=float(D), theta_deg=float(theta_deg), dt=dt, t_c=params.t_c, e_n=params.e_n, mu=params.mu,
        contact_law=params.contact_law, clip_normal=int(bool(params.clip_normal)),
        n_contact_steps=int(ires[K.R_CONTACT_STEPS]), n_free_steps=int(ires[K.R_FREE_STEPS]),
        n_jumps=int(ires[K.R_JUMPS]), n_jumped_steps=int(ires[K.R_JUMPED_STEPS]),
        n_list_builds=int(ires[K.R_REBUILDS]), mu_roll=params.mu_roll, roll_lever=params.roll_lever,
        roll_work=float(fres[K.Q_ROLL_WORK]),
    )
    return ds


def _launch_arrays(bed, D, theta_deg, V_i, ys, params):
    n = ys.size
    p0, v0, w0 = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    for b in range(n):
        p0[b], v0[b], w0[b] = launch_state(bed, D, V_i, ys[b], params, theta_deg)
    return p0, v0, w0


def run_batch(bed, D, theta_deg, V_i, n_balls, seed, params=None, progress=None, chunk=None,
              diagnostics=False, jumps=True):
    """Per-ball records of n_balls launched from the sheet's edge at V_i, at random y drawn from seed.

    seed: int or numpy.random.SeedSequence. Balls are independent (numba prange over balls), so the
    result is bit-identical whatever the chunk size or thread count. progress(n_done, n_total) is
    called after each chunk. With diagnostics, step counts per ball are added (n_contact_steps, ...).
    """
    params = params or Params()
    n_balls = int(n_balls)
    if n_balls < 0:
        raise ValueError("dem3d.run_batch: n_balls must be >= 0")
    if not (V_i >= 0 and math.isfinite(V_i)):
        raise ValueError(f"dem3d.run_batch: V_i={V_i!r} must be a finite speed >= 0 (m/s)")
    rng = np.random.default_rng(seed)
    width = float(bed.attrs["width"])
    ys = rng.uniform(0.0, width, n_balls)
    grid, fp, ip = _setup(bed, D, theta_deg, params, params.t_max, 0, True, jumps)
    p0, v0, w0 = _launch_arrays(bed, D, theta_deg, V_i, ys, params)
    ires = np.zeros((n_balls, K.N_IRES), dtype=np.int64)
    fres = np.zeros((n_balls, K.N_FRES))
    if chunk is None:
        chunk = max(1, -(-n_balls // 5))
    done = 0
    while done < n_balls:
        sl = slice(done, min(n_balls, done + chunk))
        K._run_many(p0[sl], v0[sl], w0[sl], fp, ip, grid["x"], grid["y"], grid["z"], grid["r"],
                    grid["id"], grid["start"], ires[sl], fres[sl])
        done = sl.stop
        if progress is not None:
            progress(done, n_balls)
    dt = params.time_step
    status = ires[:, K.R_STATUS].astype(np.int8)
    steps = ires[:, K.R_STEP]
    stop_steps = steps - ires[:, K.R_REST_STEPS]
    stop_time = stop_steps * dt
    stop_distance = fres[:, K.Q_X].copy()
    with np.errstate(invalid="ignore", divide="ignore"):
        airborne = np.where(steps > 0, ires[:, K.R_AIR_STEPS] / np.maximum(steps, 1), 0.0)
        mean_speed = np.where(stop_time > 0, stop_distance / np.where(stop_time > 0, stop_time, 1.0), 0.0)
    reasons = [_error_reason(int(ires[b, K.R_ERR]), steps[b] * dt, fres[b, K.Q_ERRVAL], fres[b, K.Q_ERRPARTNER])
               if status[b] == records.ERROR else "" for b in range(n_balls)]
    err = status == records.ERROR
    stop_distance[err] = np.nan
    mean_speed[err] = np.nan
    ds = records.ball_dataset(stop_distance, stop_time, status, ires[:, K.R_NCOLL], airborne, mean_speed,
                              attrs=dict(engine="dem3d", D=float(D), theta_deg=float(theta_deg),
                                         V_i=float(V_i), dt=dt, t_c=params.t_c),
                              error_reason=reasons)
    ds["y_start"] = ("ball", ys, {"units": "m", "long_name": "lateral launch position"})
    if diagnostics:
        for name, slot in (("n_contact_steps", K.R_CONTACT_STEPS), ("n_free_steps", K.R_FREE_STEPS),
                           ("n_jumps", K.R_JUMPS), ("n_jumped_steps", K.R_JUMPED_STEPS),
                           ("n_list_builds", K.R_REBUILDS), ("n_steps", K.R_STEP)):
            ds[name] = ("ball", ires[:, slot].copy(), {"units": "1"})
    return ds
