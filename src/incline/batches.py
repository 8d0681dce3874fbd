"""Simulation batches: a point of the grid to its per-ball records, labelled and checked.

Public: BatchError, simulate, simulate_run.
A batch is the draw's unit: its balls come from one seed. A job may run several consecutive batches
(simulate_run) into one file, each from its own seed, so how batches are grouped into jobs never
changes a ball.
"""
import logging
import time

import numpy as np
import xarray as xr

from incline import engines, records
from incline.launch import speed_from_runup

log = logging.getLogger(__name__)


class BatchError(RuntimeError):
    """The engine reported a numerical failure; the message names the point and the ball."""


def _progress():
    """A progress(n_done, n_total) callback that logs balls done, rate and ETA."""
    start = time.monotonic()

    def report(n_done, n_total):
        elapsed = time.monotonic() - start
        rate = n_done / elapsed if elapsed > 0 else float("nan")
        eta = (n_total - n_done) / rate if rate > 0 else float("nan")
        log.info("balls %d/%d, %.3g balls/s, ETA %.0f s", n_done, n_total, rate, eta)
    return report


def simulate(engine, bed, D, theta, Xi, batch, batch_size, settings, seed):
    """The batch's per-ball records over (D, theta, Xi, ball), in SI; raises BatchError on engine errors.

    D and Xi in m, theta in degrees; settings: the engine's config slice; seed: the batch's SeedSequence.
    Balls are numbered batch * batch_size + 0, 1, ..., so batches of one point concatenate.
    """
    label = f"{engine} D={D * 1000:.6g} mm theta={theta:.6g} deg Xi={Xi * 100:.6g} cm batch {batch}"
    V_i = speed_from_runup(Xi, theta, engines.params(engine, settings).g)
    log.info("%s: V_i = %.4g m/s, %d balls", label, V_i, batch_size)
    balls = engines.run_batch(engine, bed, D, theta, V_i, batch_size, seed, settings, progress=_progress())
    failed = np.flatnonzero(balls["status"].values == records.ERROR)
    if failed.size:
        first = int(failed[0])
        reason = str(balls["error_reason"].values[first]) if "error_reason" in balls else "no reason given"
        raise BatchError(f"{label}: ball {batch * batch_size + first} failed ({failed.size} in all): {reason}")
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


def simulate_run(engine, bed, D, theta, Xi, first, count, batch_size, settings, seed_of):
    """Batches first, ..., first + count - 1 of a point as one dataset over their balls, batch b drawn
    from seed_of(b): ball for ball the batches that separate simulate() calls give."""
    runs = [simulate(engine, bed, D, theta, Xi, b, batch_size, settings, seed_of(b))
            for b in range(int(first), int(first) + int(count))]
    balls = xr.concat(runs, dim="ball", data_vars="minimal", coords="minimal", compat="equals",
                      combine_attrs="drop_conflicts")
    balls.attrs["seed_spawn_key"] = ";".join(run.attrs["seed_spawn_key"] for run in runs)
    balls.attrs["batches"] = f"{int(first)}-{int(first) + int(count) - 1}"
    return balls
