"""The 2D model's public functions: a batch of disks, one disk's trace, and the profile a disk runs on.

Public: run_batch, trace, profile. They check their input, run the numba kernel and return xarray.
"""
import math

import numpy as np
import xarray as xr

from incline import records

from . import kernel
from .envelope import _build_profile
from .line import Line, _realise, ball_seeds
from .params import Params, is_real, need
from .state import ERROR_REASONS, FLIGHT


def _check(line, D, theta_deg, V_i, where):
    if not hasattr(line, "realise"):
        raise ValueError(f"bds2d.{where}: line must be a bds2d.Line or bds2d.RegularLine, got {line!r}")
    need(is_real(D) and D > 0, where, "D", D, "ball diameter must be > 0 (m)")
    R = 0.5 * D
    need(R > line.r_min + line.r_max, where, "D", D,
         f"the disk must be larger than the grains: R = D/2 > r_min + r_max = {line.r_min + line.r_max:g} m")
    need(is_real(theta_deg) and 0.0 <= theta_deg < 80.0, where, "theta_deg", theta_deg, "must lie in [0, 80)")
    need(is_real(V_i) and V_i >= 0.0, where, "V_i", V_i, "must be a finite speed >= 0 (m/s)")


def _fixed(line):
    """A regular line's grains (complete from the start); empty arrays for a random line."""
    if isinstance(line, Line):
        return np.empty(0), np.empty(0)
    x, r = line.realise(None)
    return np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(r, dtype=float)


def _seeds(seed, n_balls, line, params):
    return ball_seeds(seed, n_balls, line.length, shared=not params.line_per_ball)


def _model(line, D, theta_deg, V_i, params):
    # the launch sheet lies at the mean grain-top height h_s = r_min + r_max
    return kernel.Model(float(line.r_min), float(line.r_max), float(line.fraction), float(line.length),
                        0.5 * float(D), float(line.r_min + line.r_max), math.radians(float(theta_deg)),
                        float(V_i), float(params.e_n), float(params.mu), float(params.g),
                        float(params.v_contact), float(params.t_max), int(params.max_events))


def _reason(status, error):
    return ERROR_REASONS.get(int(error), "") if status in (records.ERROR, records.TIMEOUT) else ""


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
    seeds, offsets = _seeds(seed, n_balls, line, params)
    fx, fr = _fixed(line)
    out = np.zeros(n_balls, dtype=kernel.BALL)
    model = _model(line, D, theta_deg, V_i, params)
    chunk = max(1, int(chunk) if chunk else -(-n_balls // 4) if n_balls else 1)
    done = 0
    while done < n_balls:
        sl = slice(done, min(n_balls, done + chunk))
        kernel._run_many(seeds[sl], offsets[sl], fx, fr, model, out[sl])
        done = sl.stop
        if progress is not None:
            progress(done, n_balls)
    status = out["status"].astype(np.int8)
    stop_time = out["t"].copy()
    stop_distance = out["x"].copy()
    with np.errstate(invalid="ignore", divide="ignore"):
        airborne = np.where(stop_time > 0, out["t_air"] / np.where(stop_time > 0, stop_time, 1.0), 0.0)
        mean_speed = np.where(stop_time > 0, stop_distance / np.where(stop_time > 0, stop_time, 1.0), 0.0)
    err = status == records.ERROR
    stop_distance[err] = np.nan
    mean_speed[err] = np.nan
    reasons = [_reason(s, e) for s, e in zip(status, out["error"], strict=True)]
    ds = records.ball_dataset(stop_distance, stop_time, status, out["n_collisions"], airborne, mean_speed,
                              attrs=dict(engine="bds2d", D=float(D), theta_deg=float(theta_deg),
                                         V_i=float(V_i), e_n=params.e_n, mu=params.mu,
                                         v_contact=params.v_contact,
                                         line_per_ball=int(bool(params.line_per_ball)),
                                         line=repr(line)),
                              error_reason=reasons)
    ds["n_events"] = ("ball", out["n_events"].copy(), {"units": "1", "long_name": "simulated events"})
    ds["dissipated_energy"] = ("ball", out["dissipated"].copy(),
                               {"units": "J kg-1", "long_name": "energy dissipated per unit mass"})
    ds["gravitational_work"] = ("ball", out["work"].copy(),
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
    seeds, offsets = _seeds(seed, int(ball) + 1, line, params)
    fx, fr = _fixed(line)
    n = int(max_records)
    rec = np.zeros(n, dtype=kernel.TRACE)
    out = np.zeros(1, dtype=kernel.BALL)
    st = np.empty(0) if start is None else np.asarray(start, dtype=float).reshape(4)
    kernel._simulate(seeds[ball], offsets[ball], fx, fr, _model(line, D, theta_deg, V_i, params), st, out[0], rec)
    out = out[0]
    rec = rec[:int(out["n_records"])]
    c = rec["collision"]
    ds = xr.Dataset(
        {"x": ("time", rec["x"], {"units": "m", "long_name": "centre, along the line"}),
         "z": ("time", rec["z"], {"units": "m", "long_name": "centre, normal to the line"}),
         "vx": ("time", rec["vx"], {"units": "m s-1"}),
         "vz": ("time", rec["vz"], {"units": "m s-1"}),
         "mode": ("time", rec["mode"].astype(np.int8),
                  {"units": "1", "flag_values": np.array([-1, 0, 1, 2], dtype=np.int8),
                   "flag_meanings": "end flight arc slide", "long_name": "motion after the event"}),
         "collision_time": ("collision", rec["t"][c], {"units": "s"}),
         "collision_x": ("collision", rec["x"][c], {"units": "m"}),
         "collision_grain": ("collision", rec["grain"][c].astype(np.int32),
                             {"units": "1", "long_name": "grain index (-1 base, -2 sheet)"})},
        coords={"time": ("time", rec["t"], {"units": "s"})})
    ds.attrs.update(engine="bds2d", D=float(D), theta_deg=float(theta_deg), V_i=float(V_i),
                    status=int(out["status"]), error_reason=ERROR_REASONS.get(int(out["error"]), ""),
                    stop_distance=float(out["x"]), stop_time=float(out["t"]),
                    n_collisions=int(out["n_collisions"]), n_events=int(out["n_events"]),
                    airborne_time=float(out["t_air"]), dissipated_energy=float(out["dissipated"]),
                    gravitational_work=float(out["work"]), kinetic_energy_0=float(out["ke0"]),
                    kinetic_energy_1=float(out["ke1"]), truncated=int(rec.size >= n),
                    small_bounce_time=_small_bounce_time(ds, 0.5 * D, params.g, theta_deg))
    return ds


def _small_bounce_time(ds, R, g, theta_deg):
    """Start of the last stretch in which no flight rises more than R above its take-off."""
    gc = g * math.cos(math.radians(theta_deg))
    mode = ds["mode"].values
    vz = ds["vz"].values
    t = ds["time"].values
    rise = np.where(mode == FLIGHT, np.maximum(vz, 0.0) ** 2 / (2.0 * gc), 0.0)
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
    seeds, offsets = _seeds(seed, int(ball) + 1, line, params)
    fx, fr = _fixed(line)
    R = 0.5 * D
    if fx.size:
        gx, gr = fx, fr
    else:
        gx, gr, _ = _realise(seeds[ball], float(line.r_min), float(line.r_max), float(line.fraction),
                             float(offsets[ball] + line.length + 0.02))
        keep = gx - gr >= offsets[ball]
        gx, gr = gx[keep] - offsets[ball], gr[keep]
    p = _build_profile(gx, gr, gx.size, R, float(line.r_min + line.r_max), float(line.length),
                       math.radians(theta_deg), True, float(line.r_min), float(line.r_max))
    names = ("kind", "grain", "cx", "cz", "rho", "xa", "xb", "psia", "psib", "top_x")
    ds = xr.Dataset({name: ("piece", p.pieces[name].copy()) for name in names})
    ds["kind"] = ds["kind"].astype(np.int8)
    ds["grain_x"] = ("line_grain", gx, {"units": "m"})
    ds["grain_r"] = ("line_grain", gr, {"units": "m"})
    return ds
