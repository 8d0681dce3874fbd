"""dem3d's public functions: a ball's trajectory (trace), a batch of per-ball records (run_batch), the launch.

The bed arrives as an xarray Dataset (beds.make_bed / beds.generate); Params in SI. This module turns
both into the kernel's Setup and arrays, and the kernel's records back into xarray.
"""
import math

import numpy as np
import xarray as xr

from incline import records
from incline.dem3d import kernel, layout
from incline.dem3d.contact import contact_constants, rolling_constants
from incline.dem3d.grid import bed_grid
from incline.dem3d.params import Params

STATUS_NAMES = {records.TRAPPED: "trapped", records.ESCAPED: "escaped", records.TIMEOUT: "timeout",
                records.ERROR: "error"}
OVERLAP_MAX = 0.05   # an overlap beyond this fraction of R is a numerical failure


def setup(bed, D, theta_deg, params, t_max, sample_every, stop_rule, jumps=True):
    """The kernel's Setup and the bed's grid for one ball size and slope.

    The static hold (Params.t_hold, with rolling resistance on): a ball slower than v_stop whose
    contacts stay the same and whose every tangential and rolling spring stays below its cap for
    t_hold is trapped without waiting t_rest. It cannot take a slow roller for a trapped ball: a
    spring below its cap moves elastically, |M| = k_r |Δφ| < μ_r lever F_n, so over the window the
    ball has turned by less than 2 μ_r lever F_n / k_r = 2 δ_n / (2.25 μ_r lever) (~10⁻⁵ rad) and slid by
    less than 2 μ F_n / k_t: it is held, not rolling. A rolling ball winds its spring to the cap
    within that angle and stays there while it rolls.
    """
    if not (isinstance(D, (int, float, np.floating)) and D > 0 and math.isfinite(D)):
        raise ValueError(f"dem3d: ball diameter D={D!r} must be a positive number (m)")
    if not math.isfinite(theta_deg):
        raise ValueError(f"dem3d: theta_deg={theta_deg!r} must be finite")
    R = 0.5 * float(D)
    grid = bed_grid(bed)
    m = params.ball_mass(R)
    k, eta, kt, etat = contact_constants(params, m)
    kr0, cr0 = rolling_constants(params, m, R, k)
    th = math.radians(theta_deg)
    top = max(float(bed.attrs.get("top_height", grid["top"])), grid["top"])
    # the skin trades neighbour-list length against rebuilds: a fraction of the grain size
    skin = 0.25 * grid["rmin"] if grid["rmin"] > 0 else 0.1 * R
    skin = min(skin, 0.1 * R)
    dt = params.time_step
    reach = R + grid["rmax"] + skin
    span = int(math.ceil(2.0 * reach / min(grid["cx"], grid["cy"]))) + 2
    s = layout.Setup(
        dt=dt, R=R, mass=m, inertia=0.4 * m * R * R,
        gx=params.g * math.sin(th), gy=0.0, gz=-params.g * math.cos(th),
        k=k, eta=eta, kt=kt, etat=etat, mu=float(params.mu), law=0 if params.contact_law == "linear" else 1,
        clip=int(bool(params.clip_normal)),
        mu_roll=float(params.mu_roll), kr0=kr0, cr0=cr0,
        lever=layout.LEVER_BALL if params.roll_lever == "ball" else layout.LEVER_REDUCED,
        top=top, sheet=True,
        plane_length=float(params.plane_length if params.plane_length is not None else bed.attrs["length"]),
        overlap_max=OVERLAP_MAX, skin=skin, rmax=grid["rmax"], zgmax=grid["zgmax"],
        width=float(bed.attrs["width"]), x0=grid["x0"], cx=grid["cx"], cy=grid["cy"], nx=grid["nx"],
        ny=grid["ny"], list_cap=max(16, span * span * grid["occupancy"]),
        v_stop=float(params.v_stop), t_rest=float(params.t_rest), t_hold=float(params.t_hold), n_max=int(math.floor(t_max / dt + 1e-9)),
        sample_every=int(sample_every), stop_rule=bool(stop_rule), jumps=bool(jumps),
        flight_min=flight_threshold(bed, R),
    )
    return grid, s


def flight_threshold(bed, R):
    """The shortest flight the ledger counts: one mean grain spacing sqrt(area / grains) of the bed
    (the ball passes over at least one grain: shorter losses of contact are chatter and micro-hops);
    R on a bed without grains."""
    n = int(bed.sizes["grain"])
    if n == 0:
        return float(R)
    return math.sqrt(float(bed.attrs["length"]) * float(bed.attrs["width"]) / n)


LEDGER = {   # the per-ball energy ledger and flight statistics (ledger.py says how the balance closes)
    "kinetic_start": ("J", "kinetic energy (translation and spin) at launch"),
    "kinetic_off_sheet": ("J", "kinetic energy when the ball last left the launch sheet"),
    "kinetic_end": ("J", "kinetic energy at the end of the run"),
    "gravity_work": ("J", "work of gravity from launch to the end of the run"),
    "gravity_work_bed": ("J", "work of gravity from leaving the sheet to the end of the run"),
    "elastic_start": ("J", "energy stored in the contact springs at launch"),
    "elastic_end": ("J", "energy stored in the contact springs at the end of the run"),
    "loss_normal_dashpot": ("J", "energy dissipated by the normal dashpots"),
    "loss_tangential_dashpot": ("J", "energy dissipated by the tangential dashpots below the Coulomb cap"),
    "loss_sliding": ("J", "energy dissipated by Coulomb sliding (tangential force at its cap)"),
    "loss_rolling_friction": ("J", "energy dissipated by the rolling-resistance torque at its cap"),
    "loss_rolling_dashpot": ("J", "energy dissipated by the rolling dashpot below the cap"),
    "energy_residual": ("J", "launch energy not found at the end nor in any channel: the integrator's error"),
    "n_flights_long": ("1", "flights (no contact) carrying the ball at least flight_min downhill"),
    "flight_length_mean": ("1", "mean downhill length of those flights, in mean grain spacings"),
    "flight_share": ("1", "share of the downhill path after the sheet covered by those flights"),
    "grains_touched_per_length": ("m-1", "distinct grains touched per metre of downhill path"),
}
LOSSES = ("loss_normal_dashpot", "loss_tangential_dashpot", "loss_sliding", "loss_rolling_friction",
          "loss_rolling_dashpot")


def ledger_balls(n_balls, params):
    """Which balls of a batch keep the energy ledger: all with params.ledger, else balls 0, k, 2k, ...
    for k = params.ledger_every (none for 0). Launch positions are random, so a fixed choice of
    indices is a random sample, and the ledger never changes a trajectory."""
    if params.ledger:
        return np.ones(n_balls, dtype=np.bool_)
    carries = np.zeros(n_balls, dtype=np.bool_)
    if params.ledger_every > 0:
        carries[::params.ledger_every] = True
    return carries


def _ledger(res, s, bed):
    """The ledger's per-ball arrays from the kernel's records (every value a float: NaN marks a ball
    that did not keep the ledger)."""
    out = {name: res[name].astype(np.float64) for name in LEDGER if name in res.dtype.names}
    out["gravity_work_bed"] = s.mass * (s.gx * (res["x"] - res["x_off_sheet"]) + s.gz * (res["z"] - res["z_off_sheet"]))
    out["energy_residual"] = (out["kinetic_start"] + out["elastic_start"] + out["gravity_work"] - out["kinetic_end"]
                              - out["elastic_end"] - sum(out[name] for name in LOSSES))
    path = res["x"] - res["x_off_sheet"]
    spacing = flight_threshold(bed, s.R)
    with np.errstate(invalid="ignore", divide="ignore"):
        out["n_flights_long"] = res["n_flights_long"].astype(np.float64)
        out["flight_length_mean"] = np.where(res["n_flights_long"] > 0, res["flight_long_length"]
                                             / np.maximum(res["n_flights_long"], 1) / spacing, 0.0)
        out["flight_share"] = np.where(path > 0, res["flight_long_length"] / np.where(path > 0, path, 1.0), 0.0)
        out["grains_touched_per_length"] = np.where(path > 0, res["n_grains_touched"] / np.where(path > 0, path, 1.0),
                                                    0.0)
    return out


def _error_reason(code, t, value, partner):
    if code == layout.ERR_NAN:
        return f"non-finite state at t={t:.6g} s"
    if code == layout.ERR_OVERLAP:
        return f"overlap {value:.3g} R with partner {int(partner)} exceeds {OVERLAP_MAX} R at t={t:.6g} s"
    if code == layout.ERR_LIST:
        return "neighbour list capacity exceeded"
    if code == layout.ERR_CONTACTS:
        return f"{layout.MAXC} or more simultaneous contacts at t={t:.6g} s (the kernel holds {layout.MAXC - 1})"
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
    return _launch(_sheet_top(bed), D, V_i, y, params or Params(), theta_deg)


def _sheet_top(bed):
    return max(float(bed.attrs.get("top_height", 0.0)), bed_grid(bed)["top"])


def _launch(top, D, V_i, y, params, theta_deg):
    R = 0.5 * float(D)
    m = params.ball_mass(R)
    k = contact_constants(params, m)[0]
    load = m * params.g * math.cos(math.radians(theta_deg))
    sag = load / k if params.contact_law == "linear" else (load / k) ** (2.0 / 3.0)
    return (np.array([0.0, float(y), top + R - sag]), np.array([float(V_i), 0.0, 0.0]),
            np.array([0.0, float(V_i) / R, 0.0]))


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
    grid, s = setup(bed, D, theta_deg, params, t_max, every, stop_rule, jumps)
    ns = s.n_max // every + 2
    ne, nf = 4096, 4096
    while True:
        samples = np.zeros((ns, 10))
        events = np.zeros((ne, 3))
        flights = np.zeros((nf, 3))
        result = np.zeros(1, dtype=layout.RESULT)
        kernel.run_ball(p0, v0, w0, s, grid["x"], grid["y"], grid["z"], grid["r"], grid["id"], grid["start"],
                        samples, events, flights, result, 0,
                        np.zeros(max(1, bed.sizes["grain"]), dtype=np.bool_) if params.ledger else None)
        out = result[0]
        if not out["overflow"]:
            break
        ne, nf = ne * 8, nf * 8
    R = s.R
    smp = samples[: out["n_samples"]]
    e = events[: out["n_events"]]
    f = flights[: out["n_flights"]]
    status = int(out["status"])
    steps = int(out["steps"])
    names = ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")
    units = ("m",) * 3 + ("m s-1",) * 3 + ("s-1",) * 3
    ds = xr.Dataset(
        {n: ("time", smp[:, 1 + i], {"units": u}) for i, (n, u) in enumerate(zip(names, units))},
        coords={"time": ("time", smp[:, 0], {"units": "s"})},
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
    if out["contacts_at_end"] == 0 and out["x"] - out["takeoff_x"] >= R:
        small = math.nan    # the run ends in a long flight: the bounces never became small
    rest_steps = int(out["rest_steps"])
    ds.attrs.update(
        small_bounce_time=small, status=status, status_name=STATUS_NAMES.get(status, "?"),
        stop_time=(steps - rest_steps) * dt, stop_distance=float(out["x"]),
        error_reason=_error_reason(int(out["error"]), steps * dt, out["error_value"], out["error_partner"])
        if status == records.ERROR else "",
        D=float(D), theta_deg=float(theta_deg), dt=dt, t_c=params.t_c, e_n=params.e_n, mu=params.mu,
        contact_law=params.contact_law, clip_normal=int(bool(params.clip_normal)),
        n_contact_steps=int(out["contact_steps"]), n_free_steps=int(out["free_steps"]),
        n_jumps=int(out["jumps"]), n_jumped_steps=int(out["jumped_steps"]),
        n_list_builds=int(out["list_builds"]), mu_roll=params.mu_roll, roll_lever=params.roll_lever,
    )
    if params.ledger:
        ds.attrs.update({name: float(value[0]) for name, value in _ledger(result, s, bed).items()})
    return ds


def _launch_arrays(bed, D, theta_deg, V_i, ys, params):
    n = ys.size
    top = _sheet_top(bed)   # once: bed_grid's cache key hashes the bed's grains (0.6 s a job, called per ball)
    p0, v0, w0 = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    for b in range(n):
        p0[b], v0[b], w0[b] = _launch(top, D, V_i, ys[b], params, theta_deg)
    return p0, v0, w0


def run_batch(bed, D, theta_deg, V_i, n_balls, seed, params=None, progress=None, chunk=None,
              diagnostics=False, jumps=True):
    """Per-ball records of n_balls launched from the sheet's edge at V_i, at random y drawn from seed.

    seed: int or numpy.random.SeedSequence. Balls are independent (numba prange over balls), so the
    result is bit-identical whatever the chunk size or thread count. progress(n_done, n_total) is
    called after each chunk. The balls of ledger_balls (params.ledger: all; params.ledger_every: a
    sample) carry the energy ledger of LEDGER, NaN at the others. With diagnostics, step counts per
    ball are added (n_contact_steps, ...; and, for the balls keeping the ledger, n_contact_evaluations
    and n_listed_evaluations: contacts and listed grains summed over the force evaluations; two
    counters in the step without the ledger cost more than they tell: benchmarks/README.md, issue 25).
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
    grid, s = setup(bed, D, theta_deg, params, params.t_max, 0, True, jumps)
    p0, v0, w0 = _launch_arrays(bed, D, theta_deg, V_i, ys, params)
    res = np.zeros(n_balls, dtype=layout.RESULT)
    carries = ledger_balls(n_balls, params)
    keep = carries.any()
    if chunk is None:
        chunk = max(1, -(-n_balls // 5))
    done = 0
    while done < n_balls:
        sl = slice(done, min(n_balls, done + chunk))
        kernel.run_many(p0[sl], v0[sl], w0[sl], s, grid["x"], grid["y"], grid["z"], grid["r"], grid["id"],
                        grid["start"], res[sl], int(bed.sizes["grain"]), carries[sl] if keep else None)
        done = sl.stop
        if progress is not None:
            progress(done, n_balls)
    dt = params.time_step
    status = res["status"].astype(np.int8)
    steps = res["steps"]
    stop_time = (steps - res["rest_steps"]) * dt
    stop_distance = res["x"].copy()
    with np.errstate(invalid="ignore", divide="ignore"):
        airborne = np.where(steps > 0, res["air_steps"] / np.maximum(steps, 1), 0.0)
        mean_speed = np.where(stop_time > 0, stop_distance / np.where(stop_time > 0, stop_time, 1.0), 0.0)
    reasons = [_error_reason(int(r["error"]), r["steps"] * dt, r["error_value"], r["error_partner"])
               if r["status"] == records.ERROR else "" for r in res]
    err = status == records.ERROR
    stop_distance[err] = np.nan
    mean_speed[err] = np.nan
    ds = records.ball_dataset(stop_distance, stop_time, status, res["n_collisions"], airborne, mean_speed,
                              attrs=dict(engine="dem3d", D=float(D), theta_deg=float(theta_deg),
                                         V_i=float(V_i), dt=dt, t_c=params.t_c),
                              error_reason=reasons)
    ds["y_start"] = ("ball", ys, {"units": "m", "long_name": "lateral launch position"})
    if keep:
        for name, values in _ledger(res, s, bed).items():
            units, long_name = LEDGER[name]
            ds[name] = ("ball", np.where(carries, values, np.nan), {"units": units, "long_name": long_name})
    if diagnostics:
        for name, field in (("n_contact_steps", "contact_steps"), ("n_free_steps", "free_steps"),
                            ("n_jumps", "jumps"), ("n_jumped_steps", "jumped_steps"),
                            ("n_list_builds", "list_builds"), ("n_steps", "steps"),
                            ("n_contact_evaluations", "contacts"), ("n_listed_evaluations", "listed")):
            ds[name] = ("ball", res[field].copy(), {"units": "1"})
    return ds
