"""2D stochastic model: a disk going down a random line of fixed disks (after Batrouni, Dippel, Samson).

Public: Line, RegularLine, Params, run_batch, trace, profile.

This is a *reconstruction*. The original text (G. G. Batrouni, S. Dippel, L. Samson, PRE 53, 6496
(1996)) is not available to us; we implement the model as DESIGN.md §4 documents it, and this
docstring states every choice that text leaves open. Units are SI, angles in degrees; the frame is
the line's: x downhill along the line, z normal to it, gravity g (sin θ, -cos θ).

Geometry. The line's grains are disks resting on a flat base (centre height = radius r), radii
uniform in [r_min, r_max]. The line is drawn in blocks of 32 grains; in each block the gaps (one
before each grain) are exponential variates rescaled so that the block's coverage (sum of
diameters / length) is exactly `fraction` — uniform random spacings, the least structured choice.
The moving disk (radius R = D/2) starts on the launch sheet, a flat at the mean grain-top height
h_s = r_min + r_max covering x < 0, whose edge (0, h_s) is a corner the disk rolls over. Its centre
stays above the *profile*: the upper envelope of the circles of radius R + r around the grains, of
the sheet, and of the base (reached only through gaps wider than the disk).

Dynamics (event driven, no time step). Between contacts the centre flies on the exact parabola; the
next contact is the first root of |P(t) - C|² = (R + r)² (a quartic) over the profile's pieces the
flight passes, isolated between the critical points of the quartic so that grazing double crossings
are never missed. A collision reverses the normal velocity times e_n; the tangential velocity loses
at most μ (1 + e_n) |v_n| (Coulomb sliding during the impulse; rotation ignored, as in the paper;
μ = 0 disables it). If the outgoing normal speed is below v_contact the disk stays in contact and
slides without friction along the arc of the grain it touches, ψ̈ = g sin(ψ + θ)/ρ with ρ = R + r:
the energy integral gives ψ̇ at every angle, and the time between angles is an elliptic integral,
evaluated in closed form (Carlson's R_F), so arcs are exact too. On the arc the disk detaches when
the normal force vanishes, g cos(ψ + θ) = ρ ψ̇² (from rest at the top: cos = 2/3); it turns back
where ψ̇ = 0; at the arc's end it meets the next grain, a collision like any other.

Trapping. Energy only leaves at collisions, so a disk whose energy (kinetic plus g × height) is
below both rims of the basin it is in (the arc tops bounding its valley) can never leave it, and
the valley's corner is the only rest point inside: it is trapped there, at once. The kinetic and
potential energy it would lose in the remaining, ever smaller bounces is booked as dissipated, and
its stop_time is the time of that collision (a slight underestimate of the time to rest). A disk
reaching the line's end (x = length) has escaped (censored); t_max and max_events end a run as a
timeout. Dissipated energy (per unit mass) is accumulated at every collision, and at the
contact cut-off, so that the gravitational work equals ΔKE + dissipated energy to round-off.
"""
import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from incline import records
from incline import _bds2d_kernels as K

_ERRORS = {
    K.ERR_MAX_EVENTS: "max_events reached",
    K.ERR_T_MAX: "t_max reached",
    K.ERR_MISSED: "flight left the profile (missed collision)",
    K.ERR_ZENO: "stuck in zero-time events",
    K.ERR_NAN: "non-finite state",
    K.ERR_STUCK: "at rest on an unstable top",
}


def _need(ok, owner, field, value, what):
    if not ok:
        raise ValueError(f"bds2d.{owner}.{field}={value!r}: {what}")


def _real(value):
    return isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, bool) \
        and math.isfinite(value)


@dataclass(frozen=True)
class Line:
    """A random line of fixed disks: radii uniform in [r_min, r_max] (m), coverage `fraction`,
    escape at x = length (m)."""
    r_min: float = 0.20e-3
    r_max: float = 0.25e-3
    fraction: float = 0.80
    length: float = 0.5

    def __post_init__(self):
        for f in ("r_min", "r_max", "fraction", "length"):
            _need(_real(getattr(self, f)), "Line", f, getattr(self, f), "must be a finite number")
        _need(self.r_min > 0.0, "Line", "r_min", self.r_min, "must be > 0")
        _need(self.r_max >= self.r_min, "Line", "r_max", self.r_max, "must be >= r_min")
        _need(0.0 < self.fraction < 1.0, "Line", "fraction", self.fraction, "must lie in (0, 1)")
        _need(self.length > 0.0, "Line", "length", self.length, "must be > 0")

    def realise(self, seed, length=None, ball=0):
        """Grain centres x and radii r (m) of a line, up to `length` (default: the line's).

        seed: int, SeedSequence or Generator; with ball=i it is the line of run_batch's ball i
        (line_per_ball mode) for that seed."""
        if isinstance(seed, np.random.Generator):
            s = np.uint64(seed.integers(0, 2**63))
        else:
            s = _ball_seeds(seed, int(ball) + 1, self, Params())[0][int(ball)]
        x, r, _ = K._realise(s, float(self.r_min), float(self.r_max),
                             float(self.fraction), float(self.length if length is None else length))
        return x, r


@dataclass(frozen=True)
class RegularLine:
    """Equal disks of radius r (m) with equal gaps `gap` (m) between them; escape at x = length."""
    r: float = 0.25e-3
    gap: float = 0.1e-3
    length: float = 0.05

    def __post_init__(self):
        for f in ("r", "gap", "length"):
            _need(_real(getattr(self, f)), "RegularLine", f, getattr(self, f), "must be a finite number")
        _need(self.r > 0.0, "RegularLine", "r", self.r, "must be > 0")
        _need(self.gap >= 0.0, "RegularLine", "gap", self.gap, "must be >= 0")
        _need(self.length > 0.0, "RegularLine", "length", self.length, "must be > 0")

    @property
    def r_min(self):
        return self.r

    @property
    def r_max(self):
        return self.r

    @property
    def fraction(self):
        return 2.0 * self.r / (2.0 * self.r + self.gap)

    def realise(self, seed=None, length=None):
        pitch = 2.0 * self.r + self.gap
        end = (self.length if length is None else length) + 0.1
        k = np.arange(int(math.ceil(end / pitch)) + 1)
        return self.gap + self.r + k * pitch, np.full(k.size, self.r)


@dataclass(frozen=True)
class Params:
    e_n: float = 0.6            # normal restitution of a disk-grain impact
    mu: float = 0.13            # impulse friction: |Δv_t| <= μ (1 + e_n) |v_n|; 0 disables it
    g: float = 9.81             # gravity, m s-2
    v_contact: float = 1.0e-3   # below this outgoing normal speed, m/s, the disk stays in contact
    t_max: float = 100.0        # simulated time before a timeout, s
    max_events: int = 2_000_000  # events (flights, arcs, turns) before a timeout
    line_per_ball: bool = True  # a fresh line per ball; False: one line per batch, random start offsets

    def __post_init__(self):
        for f in ("e_n", "mu", "g", "v_contact", "t_max"):
            _need(_real(getattr(self, f)), "Params", f, getattr(self, f), "must be a finite number")
        _need(0.0 < self.e_n <= 1.0, "Params", "e_n", self.e_n, "restitution must lie in (0, 1]")
        _need(self.mu >= 0.0, "Params", "mu", self.mu, "friction coefficient must be >= 0")
        _need(self.g > 0.0, "Params", "g", self.g, "gravity must be > 0")
        _need(self.v_contact >= 0.0, "Params", "v_contact", self.v_contact, "must be >= 0")
        _need(self.t_max > 0.0, "Params", "t_max", self.t_max, "must be > 0")
        _need(isinstance(self.max_events, (int, np.integer)) and not isinstance(self.max_events, bool)
              and self.max_events > 0, "Params", "max_events", self.max_events, "must be a positive int")
        _need(isinstance(self.line_per_ball, (bool, np.bool_)), "Params", "line_per_ball",
              self.line_per_ball, "must be a bool")


def _seed_sequence(seed):
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0:
        return np.random.SeedSequence(int(seed))
    raise ValueError(f"bds2d: seed={seed!r} must be an int >= 0 or a numpy.random.SeedSequence")


def _ball_seeds(seed, n_balls, line, params):
    """Per ball: the line generator's seed and the start offset along it (m).

    Ball i's words are a splitmix64 hash of (the batch's SeedSequence state, i): they depend on the
    ball's index only, never on chunking or threads.
    """
    words = _seed_sequence(seed).generate_state(2, np.uint64)
    return K._ball_seeds(np.uint64(words[0]), np.uint64(words[1]), int(n_balls),
                         not params.line_per_ball, float(line.length))


def _check(line, D, theta_deg, V_i, where):
    if not hasattr(line, "realise"):
        raise ValueError(f"bds2d.{where}: line must be a bds2d.Line or bds2d.RegularLine, got {line!r}")
    _need(_real(D) and D > 0, where, "D", D, "ball diameter must be > 0 (m)")
    R = 0.5 * D
    _need(R > line.r_min + line.r_max, where, "D", D,
          f"the disk must be larger than the grains: R = D/2 > r_min + r_max = {line.r_min + line.r_max:g} m")
    _need(_real(theta_deg) and 0.0 <= theta_deg < 80.0, where, "theta_deg", theta_deg, "must lie in [0, 80)")
    _need(_real(V_i) and V_i >= 0.0, where, "V_i", V_i, "must be a finite speed >= 0 (m/s)")


def _fixed(line):
    if isinstance(line, Line):
        return np.empty(0), np.empty(0)
    x, r = line.realise(None)
    return np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(r, dtype=float)


def _args(line, D, theta_deg, V_i, params):
    return (float(line.r_min), float(line.r_max), float(line.fraction), float(line.length), 0.5 * float(D),
            float(line.r_min + line.r_max), math.radians(float(theta_deg)), float(V_i),
            float(params.e_n), float(params.mu), float(params.g), float(params.v_contact),
            float(params.t_max), int(params.max_events))


def run_batch(line, D, theta_deg, V_i, n_balls, seed, params=None, progress=None, chunk=None):
    """Per-ball records (incline.records.ball_dataset) of n_balls disks launched at V_i from the sheet.

    seed: int or numpy.random.SeedSequence; ball i's line comes from a hash of the seed's state and i,
    so the result is bit-identical whatever the chunk size or numba thread count. progress(n_done,
    n_total) is called after each chunk. Extra variables: n_events, dissipated_energy,
    gravitational_work (J/kg), line_offset (m).
    """
    params = params or Params()
    _check(line, D, theta_deg, V_i, "run_batch")
    n_balls = int(n_balls)
    if n_balls < 0:
        raise ValueError("bds2d.run_batch: n_balls must be >= 0")
    seeds, offsets = _ball_seeds(seed, n_balls, line, params)
    fx, fr = _fixed(line)
    fout = np.zeros((n_balls, K.N_F))
    iout = np.zeros((n_balls, K.N_I), dtype=np.int64)
    args = _args(line, D, theta_deg, V_i, params)
    chunk = max(1, int(chunk) if chunk else -(-n_balls // 4) if n_balls else 1)
    done = 0
    while done < n_balls:
        sl = slice(done, min(n_balls, done + chunk))
        K._run_many(seeds[sl], offsets[sl], fx, fr, *args, fout[sl], iout[sl])
        done = sl.stop
        if progress is not None:
            progress(done, n_balls)
    status = iout[:, K.I_STATUS].astype(np.int8)
    stop_time = fout[:, K.F_T]
    stop_distance = fout[:, K.F_X].copy()
    with np.errstate(invalid="ignore", divide="ignore"):
        airborne = np.where(stop_time > 0, fout[:, K.F_TAIR] / np.where(stop_time > 0, stop_time, 1.0), 0.0)
        mean_speed = np.where(stop_time > 0, stop_distance / np.where(stop_time > 0, stop_time, 1.0), 0.0)
    err = status == records.ERROR
    stop_distance[err] = np.nan
    mean_speed[err] = np.nan
    reasons = [_ERRORS.get(int(c), "") if s in (records.ERROR, records.TIMEOUT) else ""
               for s, c in zip(status, iout[:, K.I_ERR])]
    ds = records.ball_dataset(stop_distance, stop_time, status, iout[:, K.I_NCOLL], airborne, mean_speed,
                              attrs=dict(engine="bds2d", D=float(D), theta_deg=float(theta_deg),
                                         V_i=float(V_i), e_n=params.e_n, mu=params.mu,
                                         v_contact=params.v_contact,
                                         line_per_ball=int(bool(params.line_per_ball)),
                                         line=repr(line)),
                              error_reason=reasons)
    ds["n_events"] = ("ball", iout[:, K.I_NEVENTS].copy(), {"units": "1", "long_name": "simulated events"})
    ds["dissipated_energy"] = ("ball", fout[:, K.F_DISS].copy(),
                               {"units": "J kg-1", "long_name": "energy dissipated per unit mass"})
    ds["gravitational_work"] = ("ball", fout[:, K.F_WORK].copy(),
                                {"units": "J kg-1", "long_name": "work of gravity per unit mass"})
    ds["line_offset"] = ("ball", offsets, {"units": "m", "long_name": "start of the ball's line on the batch's line"})
    return ds


def trace(line, D, theta_deg, V_i, params=None, seed=0, ball=0, max_records=200_000, start=None):
    """One disk's trajectory: its state after every event (dim `time`) and its collisions.

    With seed and ball as in run_batch, it is that batch's ball `ball` (same line, same result).
    start: optional free state (x, z, vx, vz) of the centre (m, m/s) replacing the launch from the
    sheet (V_i is then ignored); it must not overlap the profile.
    Variables over `time`: x, z, vx, vz (centre, SI), mode (0 flight, 1 arc, 2 slide, -1 end).
    Over `collision`: collision_time, collision_x, collision_grain (-1 base, -2 sheet).
    Attrs: status, stop_distance, stop_time, dissipated_energy, gravitational_work, kinetic_energy_0,
    kinetic_energy_1 (J/kg), small_bounce_time (s; after it no flight rises more than R).
    """
    params = params or Params()
    _check(line, D, theta_deg, V_i, "trace")
    seeds, offsets = _ball_seeds(seed, int(ball) + 1, line, params)
    fx, fr = _fixed(line)
    n = int(max_records)
    rec_t, rec_x, rec_z, rec_vx, rec_vz = (np.zeros(n) for _ in range(5))
    rec_mode = np.zeros(n, dtype=np.int64)
    rec_grain = np.zeros(n, dtype=np.int64)
    rec_coll = np.zeros(n, dtype=np.bool_)
    fout = np.zeros(K.N_F)
    iout = np.zeros(K.N_I, dtype=np.int64)
    args = _args(line, D, theta_deg, V_i, params)
    st = np.empty(0) if start is None else np.asarray(start, dtype=float).reshape(4)
    K._simulate(seeds[ball], offsets[ball], fx, fr, *args, st, fout, iout,
                n, rec_t, rec_x, rec_z, rec_vx, rec_vz, rec_mode, rec_grain, rec_coll)
    k = int(iout[K.I_NREC])
    c = rec_coll[:k]
    ds = xr.Dataset(
        {"x": ("time", rec_x[:k], {"units": "m", "long_name": "centre, along the line"}),
         "z": ("time", rec_z[:k], {"units": "m", "long_name": "centre, normal to the line"}),
         "vx": ("time", rec_vx[:k], {"units": "m s-1"}),
         "vz": ("time", rec_vz[:k], {"units": "m s-1"}),
         "mode": ("time", rec_mode[:k].astype(np.int8),
                  {"units": "1", "flag_values": np.array([-1, 0, 1, 2], dtype=np.int8),
                   "flag_meanings": "end flight arc slide", "long_name": "motion after the event"}),
         "collision_time": ("collision", rec_t[:k][c], {"units": "s"}),
         "collision_x": ("collision", rec_x[:k][c], {"units": "m"}),
         "collision_grain": ("collision", rec_grain[:k][c].astype(np.int32),
                             {"units": "1", "long_name": "grain index (-1 base, -2 sheet)"})},
        coords={"time": ("time", rec_t[:k], {"units": "s"})})
    status = int(iout[K.I_STATUS])
    ds.attrs.update(engine="bds2d", D=float(D), theta_deg=float(theta_deg), V_i=float(V_i), status=status,
                    error_reason=_ERRORS.get(int(iout[K.I_ERR]), ""), stop_distance=float(fout[K.F_X]),
                    stop_time=float(fout[K.F_T]), n_collisions=int(iout[K.I_NCOLL]),
                    n_events=int(iout[K.I_NEVENTS]), airborne_time=float(fout[K.F_TAIR]),
                    dissipated_energy=float(fout[K.F_DISS]), gravitational_work=float(fout[K.F_WORK]),
                    kinetic_energy_0=float(fout[K.F_KE0]), kinetic_energy_1=float(fout[K.F_KE1]),
                    truncated=int(k >= n), small_bounce_time=_small_bounce_time(ds, 0.5 * D, params.g,
                                                                                theta_deg))
    return ds


def _small_bounce_time(ds, R, g, theta_deg):
    """Start of the last stretch in which no flight rises more than R above its take-off."""
    gc = g * math.cos(math.radians(theta_deg))
    mode = ds["mode"].values
    vz = ds["vz"].values
    t = ds["time"].values
    rise = np.where(mode == 0, np.maximum(vz, 0.0) ** 2 / (2.0 * gc), 0.0)
    big = np.nonzero(rise > R)[0]
    if t.size == 0:
        return float("nan")
    if big.size == 0:
        return float(t[0])
    nxt = big[-1] + 1
    return float(t[nxt]) if nxt < t.size else float("nan")


def profile(line, D, theta_deg, seed=0, ball=0, params=None):
    """The profile the disk's centre moves on (pieces: arcs and flats), as a Dataset over `piece`."""
    params = params or Params()
    _check(line, D, theta_deg, 0.0, "profile")
    seeds, offsets = _ball_seeds(seed, int(ball) + 1, line, params)
    fx, fr = _fixed(line)
    R = 0.5 * D
    if fx.size:
        gx, gr = fx, fr
    else:
        gx, gr, _ = K._realise(seeds[ball], float(line.r_min), float(line.r_max), float(line.fraction),
                               float(offsets[ball] + line.length + 0.02))
        keep = gx - gr >= offsets[ball]
        gx, gr = gx[keep] - offsets[ball], gr[keep]
    p = K._build_profile(gx, gr, gx.size, R, float(line.r_min + line.r_max), float(line.length),
                         math.radians(theta_deg), True, float(line.r_min), float(line.r_max))
    names = ("kind", "grain", "cx", "cz", "rho", "xa", "xb", "psia", "psib")
    ds = xr.Dataset({n_: ("piece", v) for n_, v in zip(names, p[:9])})
    ds["top_x"] = ("piece", p[13])
    ds["grain_x"] = ("line_grain", gx, {"units": "m"})
    ds["grain_r"] = ("line_grain", gr, {"units": "m"})
    return ds
