"""The per-ball record shared by both engines: status flags, variables, units.

Public: TRAPPED, ESCAPED, TIMEOUT, ERROR, STATUS_ATTRS, ball_dataset.
Both engines' run_batch return ball_dataset(...), so the workflow treats them alike.
"""
import numpy as np
import xarray as xr

TRAPPED, ESCAPED, TIMEOUT, ERROR = 0, 1, 2, 3
STATUS_ATTRS = {
    "long_name": "fate of the ball",
    "flag_values": np.array([TRAPPED, ESCAPED, TIMEOUT, ERROR], dtype=np.int8),
    "flag_meanings": "trapped escaped timeout error",
    "units": "1",
}

VARIABLES = {
    "stop_distance": ("m", "distance L from the sheet's edge to the rest (or last) position along x"),
    "stop_time": ("s", "time from leaving the sheet's edge to rest (or to the end of the run)"),
    "n_collisions": ("1", "number of distinct ball-grain contacts"),
    "airborne_fraction": ("1", "fraction of the run's time with no contact"),
    "mean_speed": ("m s-1", "stop_distance / stop_time"),
}


def ball_dataset(stop_distance, stop_time, status, n_collisions, airborne_fraction, mean_speed,
                 attrs=None, error_reason=None):
    """Assemble a per-ball Dataset over `ball` with units and the status flags.

    error_reason: optional sequence of strings, one per ball ("" where there was no error).
    """
    data = {
        "stop_distance": np.asarray(stop_distance, dtype=np.float64),
        "stop_time": np.asarray(stop_time, dtype=np.float64),
        "n_collisions": np.asarray(n_collisions, dtype=np.int32),
        "airborne_fraction": np.asarray(airborne_fraction, dtype=np.float64),
        "mean_speed": np.asarray(mean_speed, dtype=np.float64),
    }
    ds = xr.Dataset({name: ("ball", values) for name, values in data.items()})
    for name, (units, long_name) in VARIABLES.items():
        ds[name].attrs.update(units=units, long_name=long_name)
    ds["status"] = ("ball", np.asarray(status, dtype=np.int8), dict(STATUS_ATTRS))
    if error_reason is not None:
        ds["error_reason"] = ("ball", np.asarray(error_reason, dtype=str))
    ds = ds.assign_coords(ball=np.arange(ds.sizes["ball"], dtype=np.int32))
    ds.attrs.update(attrs or {})
    return ds
