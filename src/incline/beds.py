"""Rough beds: a monolayer of fixed spheres glued on a flat base.

Public: make_bed, generate, load, save.
A bed is an xarray.Dataset over `grain` with x, y, z, r in metres (z is the grain centre's height
above the base) and attrs length, width (the strip: x in [0, length), periodic in y with period
width), fraction (the achieved in-plane area fraction), seed and top_height (the height of the
grain tops, where the smooth launch sheet lies; 0 for an empty bed).
"""
import numpy as np
import xarray as xr


def make_bed(x, y, r, z=None, length=None, width=None, seed=-1):
    """A bed from explicit grains. z defaults to r (grains resting on the base).

    length and width default to the grains' extent; give them explicitly for exact geometries.
    """
    x, y, r = (np.atleast_1d(np.asarray(v, dtype=np.float64)) for v in (x, y, r))
    z = r.copy() if z is None else np.atleast_1d(np.asarray(z, dtype=np.float64))
    if not (x.shape == y.shape == r.shape == z.shape):
        raise ValueError("make_bed: x, y, z and r must have the same length")
    if np.any(r <= 0):
        raise ValueError("make_bed: grain radii must be positive")
    if length is None:
        length = float(np.max(x + r)) if x.size else 1.0
    if width is None:
        width = float(np.ptp(y) + 2 * np.max(r)) if y.size else 1.0
    if length <= 0 or width <= 0:
        raise ValueError("make_bed: length and width must be positive")
    fraction = float(np.sum(np.pi * r**2) / (length * width))
    top = float(np.max(z + r)) if r.size else 0.0
    ds = xr.Dataset(
        {name: ("grain", values, {"units": "m"}) for name, values in
         (("x", x), ("y", np.mod(y, width)), ("z", z), ("r", r))},
        attrs=dict(length=float(length), width=float(width), fraction=fraction,
                   seed=int(seed), top_height=top),
    )
    ds["x"].attrs["long_name"] = "grain centre, downhill"
    ds["y"].attrs["long_name"] = "grain centre, across the slope (periodic)"
    ds["z"].attrs["long_name"] = "grain centre height above the base"
    ds["r"].attrs["long_name"] = "grain radius"
    return ds
