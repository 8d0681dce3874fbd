"""One simulation batch, from a point of the grid to a netCDF file.

Public: BatchError, run_to_file.
The point arrives as canonical strings in paper units (D mm, θ degrees, X_i cm), as in the path.
"""
import logging
import time

import numpy as np

from incline import beds, engines, provenance, records
from incline.launch import speed_from_runup
from incline.seeds import batch_seed


class BatchError(RuntimeError):
    """The engine reported a numerical failure; the message names the point and the ball."""


def _progress_logger(log):
    """A progress(n_done, n_total) callback that logs balls done, rate and ETA."""
    start = time.monotonic()

    def report(n_done, n_total):
        elapsed = time.monotonic() - start
        rate = n_done / elapsed if elapsed > 0 else float("nan")
        eta = (n_total - n_done) / rate if rate > 0 else float("nan")
        log.info("balls %d/%d, %.3g balls/s, ETA %.0f s", n_done, n_total, rate, eta)
    return report


def simulate(engine, bed_name, bed, D_mm, theta_deg, Xi_cm, batch, batch_size, settings, global_seed, log):
    """The batch's per-ball records over (D, theta, Xi, ball), in SI; raises BatchError on engine errors."""
    D, theta, Xi = float(D_mm) / 1000, float(theta_deg), float(Xi_cm) / 100
    g = settings.get("g_m_s2", 9.81)
    V_i = speed_from_runup(Xi, theta, g)
    seed = batch_seed(global_seed, engine, bed_name, D_mm, theta_deg, Xi_cm, batch)
    log.info("%s D=%s mm theta=%s deg Xi=%s cm batch %d: V_i = %.4g m/s, %d balls",
             engine, D_mm, theta_deg, Xi_cm, batch, V_i, batch_size)
    balls = engines.run_batch(engine, bed, D, theta, V_i, batch_size, seed, settings,
                              progress=_progress_logger(log))
    failed = np.flatnonzero(balls["status"].values == records.ERROR)
    if failed.size:
        first = int(failed[0])
        reason = str(balls["error_reason"].values[first]) if "error_reason" in balls else "no reason given"
        raise BatchError(f"{engine} D={D_mm} mm theta={theta_deg} deg Xi={Xi_cm} cm batch {batch}: "
                         f"ball {batch * batch_size + first} failed ({failed.size} in all): {reason}")
    balls = balls.drop_vars("error_reason", errors="ignore")
    balls = balls.assign_coords(ball=batch * batch_size + np.arange(batch_size, dtype=np.int32))
    balls = balls.expand_dims(D=[D], theta=[theta], Xi=[Xi])
    balls["V_i"] = (("D", "theta", "Xi"), [[[V_i]]], {"units": "m s-1", "long_name": "launch speed"})
    balls["D"].attrs.update(units="m", long_name="ball diameter")
    balls["theta"].attrs.update(units="degree", long_name="inclination of the plane")
    balls["Xi"].attrs.update(units="m", long_name="run-up on the smooth sheet")
    balls.attrs["seed_entropy"] = str(seed.entropy)
    balls.attrs["seed_spawn_key"] = ",".join(map(str, seed.spawn_key))
    return balls


def run_to_file(engine, bed_name, bed_path, out_path, D_mm, theta_deg, Xi_cm, batch, batch_size, settings,
                global_seed, log_path):
    """Simulate one batch and write it atomically to out_path, logging progress to log_path."""
    log = logging.getLogger(f"incline.batch.{out_path}")
    log.setLevel(logging.INFO)
    handler = logging.FileHandler(log_path, mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(handler)
    try:
        bed = beds.load(bed_path)
        balls = simulate(engine, bed_name, bed, D_mm, theta_deg, Xi_cm, int(batch), int(batch_size), settings,
                         global_seed, log)
        config_slice = {"engine": engine, "settings": settings, "batch_size": batch_size,
                        "seed": global_seed,
                        "bed": {"name": bed_name, "config_hash": bed.attrs.get("config_hash", "")}}
        balls.attrs.update(provenance.attrs(config_slice, seed=int(global_seed), engine=engine,
                                            bed=bed_name))
        provenance.write_netcdf(balls, out_path)
        log.info("wrote %s", out_path)
    except Exception:
        log.exception("batch failed")
        raise
    finally:
        log.removeHandler(handler)
        handler.close()
