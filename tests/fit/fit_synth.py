"""Synthetic campaign cubes for the fit tests: known laws, drawn per ball, padded like a real cube."""
import numpy as np
import xarray as xr

from incline.launch import speed_from_runup
from incline.records import ESCAPED, STATUS_ATTRS, TRAPPED


def make_cube(Ds, thetas, Xis, n_balls, sampler, L_plane=0.5, seed=0, airborne=0.1):
    """A cube over (D, theta, Xi, ball) whose trapped distances come from sampler(D, θ, Xi, V_i, n, rng).

    Balls beyond L_plane escape (status 1, right-censored at L_plane). n_balls may be an int or a
    callable (D, θ, Xi) -> int; shorter points are NaN-padded like a real cube.
    """
    rng = np.random.default_rng(seed)
    Ds, thetas, Xis = (np.asarray(v, dtype=np.float64) for v in (Ds, thetas, Xis))
    count = n_balls if callable(n_balls) else (lambda D, t, x: n_balls)
    sizes = np.array([[[count(D, t, x) for x in Xis] for t in thetas] for D in Ds], dtype=np.int64)
    nb = int(sizes.max())
    shape = (Ds.size, thetas.size, Xis.size, nb)
    L = np.full(shape, np.nan)
    status = np.full(shape, np.nan)
    air = np.full(shape, np.nan)
    V = np.empty(shape[:3])
    for i, D in enumerate(Ds):
        for t, th in enumerate(thetas):
            for x, Xi in enumerate(Xis):
                n = sizes[i, t, x]
                V[i, t, x] = speed_from_runup(Xi, th)
                dist = np.asarray(sampler(D, th, Xi, V[i, t, x], n, rng), dtype=np.float64)
                esc = dist > L_plane
                L[i, t, x, :n] = np.where(esc, L_plane, dist)
                status[i, t, x, :n] = np.where(esc, ESCAPED, TRAPPED)
                air[i, t, x, :n] = np.clip(airborne + 0.02 * rng.standard_normal(n), 0, 1)
    dims = ("D", "theta", "Xi", "ball")
    speed = np.full(shape, 0.05)
    cube = xr.Dataset(
        {
            "stop_distance": (dims, L, {"units": "m"}),
            "stop_time": (dims, L / 0.05, {"units": "s"}),
            "status": (dims, status, {k: v for k, v in STATUS_ATTRS.items()}),
            "n_collisions": (dims, np.where(np.isfinite(L), 10.0, np.nan), {"units": "1"}),
            "airborne_fraction": (dims, air, {"units": "1"}),
            "mean_speed": (dims, np.where(np.isfinite(L), speed, np.nan), {"units": "m s-1"}),
            "n_balls": (dims[:3], sizes.astype(np.int32), {"units": "1"}),
            "V_i": (dims[:3], V, {"units": "m s-1"}),
        },
        coords={"D": ("D", Ds, {"units": "m"}), "theta": ("theta", thetas, {"units": "degree"}),
                "Xi": ("Xi", Xis, {"units": "m"}), "ball": np.arange(nb)},
        attrs={"campaign": "synthetic", "engine": "none", "bed": "none", "git_commit": "test"},
    )
    return cube
