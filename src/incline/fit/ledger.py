"""Energy lost per length, by channel, from a cube that carries dem3d's energy ledger.

Public: CHANNELS, ball_mass, ledger_rates, ledger_rates_between, K_between, dissipation_of_K.
Every rate is pooled over the trapped balls of a point that kept the ledger: Σ loss / Σ L (J m-1), L
the stop_distance (from the sheet's edge, where the ledger starts), so a ball that stops within a grain
weighs by its short path instead of dividing a small loss by a smaller length. Between two run-ups the
rate is the increment (⟨loss⟩₂ − ⟨loss⟩₁) / (L̃₂ − L̃₁): the dissipation along the stretch a faster ball
adds, the part that K (paper eq. dD, a slope between run-ups) measures. SI throughout; θ in degrees.
"""
import numpy as np
import xarray as xr

from ..constants import STEEL_DENSITY, G
from ..launch import speed_from_runup
from ..records import TRAPPED

# dem3d's dissipation channels (incline.dem3d.api.LOSSES), as the cube names them; not imported from
# there, so a plot of a cube does not load the engine.
CHANNELS = ("loss_normal_dashpot", "loss_tangential_dashpot", "loss_sliding", "loss_rolling_friction",
            "loss_rolling_dashpot")
FLIGHTS = ("n_flights_long", "flight_share", "grains_touched_per_length")


def ball_mass(D):
    """kg: a steel ball of diameter D (m)."""
    return STEEL_DENSITY * np.pi * np.asarray(D, dtype=float) ** 3 / 6.0


def _trapped_sums(cube):
    """Per point: trapped balls, Σ L, Σ of each channel, the residual, and the flights' path-weighted sums,
    over the balls that kept the ledger (a batch may keep it for a sample of its balls only)."""
    trapped = (cube["status"] == TRAPPED) & np.isfinite(cube["stop_distance"])
    if "kinetic_start" in cube:
        trapped = trapped & np.isfinite(cube["kinetic_start"])
    L = cube["stop_distance"].where(trapped)
    sums = {"n_trapped": trapped.sum("ball"), "L": L.sum("ball", min_count=1)}
    for name in CHANNELS + ("energy_residual",):
        sums[name] = cube[name].where(trapped).sum("ball", min_count=1) if name in cube else np.nan * sums["L"]
    # flight_share and grains_touched_per_length are per metre of a ball's path: weight them by it
    for name in FLIGHTS:
        per_ball = cube[name] if name == "n_flights_long" else cube[name] * L
        sums[name] = per_ball.where(trapped).sum("ball", min_count=1) if name in cube else np.nan * sums["L"]
    return xr.Dataset(sums)


def _rates(sums, n, L):
    """The rates of one set of sums (or increments) over Σ L (or its increment) L, n trapped balls."""
    with np.errstate(invalid="ignore", divide="ignore"):
        per_L = L.where(L > 0)
        out = {name: sums[name] / per_L for name in CHANNELS}
        out["total"] = sum(out[name] for name in CHANNELS)
        out["energy_residual"] = sums["energy_residual"] / per_L
        out["flights_per_length"] = sums["n_flights_long"] / per_L
        out["flight_share"] = sums["flight_share"] / per_L
        out["grains_touched_per_length"] = sums["grains_touched_per_length"] / per_L
    ds = xr.Dataset(out)
    for name in CHANNELS + ("total", "energy_residual"):
        ds[name].attrs["units"] = "J m-1"
    ds["flights_per_length"].attrs["units"] = "m-1"
    ds["flight_share"].attrs["units"] = "1"
    ds["grains_touched_per_length"].attrs["units"] = "m-1"
    ds["n_trapped"] = n
    ds["mass"] = xr.DataArray(ball_mass(ds["D"]), coords={"D": ds["D"]}, dims="D", attrs={"units": "kg"})
    return ds


def ledger_rates(cube):
    """Energy lost per metre of path by each channel, their total and the residual (J m-1), the long
    flights per metre, the share of path flown and the grains touched per metre, per (D, theta, Xi)."""
    sums = _trapped_sums(cube)
    n = sums["n_trapped"]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = sums / n.where(n > 0)
    out = _rates(mean, n, mean["L"])
    out["L_mean"] = mean["L"].assign_attrs(units="m")
    return out


def ledger_rates_between(cube, Xi_low, Xi_high):
    """The rates of the stretch between run-ups Xi_low < Xi_high (m, the cube's nearest), per (D, theta):
    increments of the mean losses over the increment of L̃ (NaN where L̃ does not grow)."""
    sums = _trapped_sums(cube.sel(Xi=[Xi_low, Xi_high], method="nearest"))
    n = sums["n_trapped"]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = sums / n.where(n > 0)
    step = mean.isel(Xi=1, drop=True) - mean.isel(Xi=0, drop=True)
    return _rates(step, n.min("Xi"), step["L"])


def K_between(cube, Xi_low, Xi_high):
    """K (m s-2) from two run-ups as the paper reads it off Fig. 7's line: (V₂² − V₁²) / 2 (L̃₂ − L̃₁),
    per (D, theta); V the cube's V_i (else from the run-up), L̃ the mean over the trapped balls that kept
    the ledger (the balls whose losses the rates pool)."""
    pair = cube.sel(Xi=[Xi_low, Xi_high], method="nearest")
    L = ledger_rates(pair)["L_mean"]
    if "V_i" in pair:
        V2 = pair["V_i"] ** 2
    else:
        V2 = xr.apply_ufunc(np.vectorize(speed_from_runup), pair["Xi"], pair["theta"]) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        dL = L.isel(Xi=1, drop=True) - L.isel(Xi=0, drop=True)
        K = (V2.isel(Xi=1, drop=True) - V2.isel(Xi=0, drop=True)) / (2.0 * dL.where(dL > 0))
    return K.assign_attrs(units="m s-2")


def dissipation_of_K(K, theta):
    """J kg-1 m-1 (= m s-2): the energy a rolling ball dissipates per length per mass when its speed
    falls as d(V²)/dx = −2K on a slope θ: (7/5) K (kinetic energy 7/10 m V², spin included) plus the
    work of gravity g sin θ that it also dissipates."""
    return 1.4 * np.asarray(K, dtype=float) + G * np.sin(np.radians(theta))
