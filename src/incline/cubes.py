"""A campaign's cube: its batches gathered into one dense (D, theta, Xi, ball) dataset.

Public: STATUS_FILL, ENCODING, assemble.
Points missing from a non-product grid (a campaign given in V_i at several θ) are all-NaN with
n_balls = 0. Each point keeps its first n_balls balls, so a cube never depends on batch_size.
"""
import numpy as np
import xarray as xr

from incline import records

STATUS_FILL = -1
BATCH_VARIABLES = ("D", "theta", "Xi", "V_i", "status", *records.VARIABLES)   # what a batch file must hold
ENCODING = {"status": {"_FillValue": np.int8(STATUS_FILL)}}   # a cube's netCDF encoding beyond the defaults


def assemble(batches, n_balls, attrs):
    """The cube from batch datasets (each over D, theta, Xi of length 1 and ball)."""
    by_point = {}
    for ds in batches:
        key = (ds.D.item(), ds.theta.item(), ds.Xi.item())
        by_point.setdefault(key, []).append(ds)
    points = {key: xr.concat(parts, dim="ball", data_vars="minimal", coords="minimal", compat="equals").sortby("ball").isel(ball=slice(0, n_balls))
              for key, parts in by_point.items()}
    short = [key for key, ds in points.items() if ds.sizes["ball"] < n_balls]
    if short:
        raise ValueError(f"points {short} have fewer than n_balls = {n_balls} balls in their batches")
    # a variable only some points carry (the energy ledger) is NaN at the others
    extra = {name: ds[name] for ds in points.values() for name in ds.data_vars}
    for key, ds in points.items():
        missing = [name for name in extra if name not in ds]
        if missing:
            points[key] = ds.assign({name: xr.full_like(ds["stop_distance"], np.nan).assign_attrs(extra[name].attrs)
                                     for name in missing})
    cube = xr.combine_by_coords(
        [ds.assign_coords(ball=np.arange(n_balls, dtype=np.int32)) for ds in points.values()],
        combine_attrs="drop", join="outer", data_vars="all", fill_value={"status": np.int8(STATUS_FILL)},
    )
    cube = cube.transpose("D", "theta", "Xi", "ball")
    real = cube["status"] != STATUS_FILL
    cube["n_balls"] = real.sum("ball").astype(np.int32)
    cube["n_balls"].attrs.update(units="1", long_name="number of simulated balls at the point")
    for name in ("D", "theta", "Xi", "V_i", *records.VARIABLES):
        cube[name].attrs.update(batches[0][name].attrs)
    for name in set(extra) - set(records.VARIABLES) - {"status", "V_i"}:
        cube[name].attrs.update(extra[name].attrs)
    cube["status"].attrs.update(records.STATUS_ATTRS)
    cube.attrs.update(attrs)
    return cube
