"""Make the small committed test inputs of the figure checks: cubes, fits, traces, a bed patch.

Run from the repository root:  python tests/data/make_test_data.py [OUT_DIR]   (default tests/data)

The cubes are synthetic but shaped like the physics: stopping distance = a deterministic slowing-down
length from the paper's phenomenological model (K, V_l, a, V_min of Table I's trend) with 8 %
scatter, plus a peak of order D, plus an exponential trapping length of rate α(θ) = a'(sin θ_T −
sin θ) + exp(−a_B D³ sin²θ) cm⁻¹; balls beyond the plane's end escape (right-censored). The fits are
incline.fit.fit_campaign's, so they follow docs/data_model.md; the bed patch is incline.beds.generate's
and its diagnostics incline.bed_diagnostics.diagnose's. The traces are a toy trajectory (long jumps,
then small bounces and rolling). The energy_ledger cube adds dem3d's energy ledger to a small run-up
campaign: the balls' launch energy plus gravity's work shared among the dissipation channels in
proportions that shift with D and V_i, a small residual, and flight statistics. Seeds are fixed, so
the output is the same on every run for the same library code; after a change in incline.fit, rerun
this and then the baselines command.
"""
import math
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from incline import bed_diagnostics
from incline.beds import generate
from incline.launch import runup_from_speed, speed_from_runup
from incline.records import STATUS_ATTRS

SEED = 20240607
PLANE_LENGTH = 0.30          # m: balls past it escape
CM, MM = 1e-2, 1e-3

# name: engine, bed, D (mm), theta (deg), Xi (cm) or V_i (cm/s), balls per point
CAMPAIGNS = {
    "histograms": dict(engine="dem3d", bed="sand", D=[2.0], theta=[3.5, 5.0], Xi=[0.2], n=300),
    "alpha": dict(engine="dem3d", bed="sand", D=[2.0], theta=[1.5, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0],
                  Xi=[0.2], n=150),
    "alpha_bds2d": dict(engine="bds2d", bed="sand", D=[2.0], theta=[2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0],
                        Xi=[0.2], n=150),
    "median": dict(engine="dem3d", bed="sand", D=[1.6, 3.0, 10.3],
                   theta=[1.0, 1.5, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5], Xi=[0.2], n=100),
    "two_speeds": dict(engine="dem3d", bed="sand", D=[3.0], theta=list(np.round(np.linspace(2.7, 6.0, 10), 2)),
                       Xi=[0.3, 20.0], n=100),
    "runup": dict(engine="dem3d", bed="sand", D=[4.7, 10.3], theta=[2.0],
                  Xi=[0.5, 2.5, 4.5, 6.5, 8.5, 10.5, 12.5, 14.5, 16.5, 18.5], n=100),
    "speeds": dict(engine="dem3d", bed="sand", D=[2.0, 3.0, 4.7, 6.3, 7.1, 10.3], theta=[2.0],
                   V_i=[2.0, 4.0, 7.0, 10.0, 15.0, 20.0, 27.0, 35.0], n=60),
    "md_energy": dict(engine="dem3d", bed="md", D=[5.0], theta=[1.0],
                      V_i=[5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0], n=60,
                      model=dict(K=1.5, V_l=0.07, a=3.0, V_min=0.01), theta_T=3.0),
}


# the energy ledger's cube (make_ledger_cube): a run-up campaign that carries dem3d's ledger
LEDGER_CAMPAIGN = dict(engine="dem3d", bed="sand", D=[2.0, 3.0, 4.7, 6.3, 7.1, 10.3], theta=[2.0],
                       Xi=[0.5, 4.5, 16.5], n=8)
LEDGER_LOSSES = ("loss_normal_dashpot", "loss_tangential_dashpot", "loss_sliding", "loss_rolling_friction",
                 "loss_rolling_dashpot")


# ---------------------------------------------------------------- synthetic physics
def true_theta_T(D_mm, engine):
    return 7.0 - 0.2 * D_mm if engine == "bds2d" else 5.3 - 0.28 * D_mm


def true_alpha(theta, D, theta_T, engine):
    """m-1: the geometric (regime A) trapping rate plus the large-hole (regime B) one."""
    a_prime = 9000.0 if engine == "bds2d" else 15000.0
    linear = a_prime * max(math.sin(math.radians(theta_T)) - math.sin(math.radians(theta)), 0.0)
    holes = 100.0 * math.exp(-1.14e10 * D**3 * math.sin(math.radians(theta)) ** 2)
    return linear + holes


def true_model(D_mm):
    """Table I's trend: K falls and V_l grows with D (power laws through its end rows)."""
    return dict(K=4.9 * (D_mm / 2.0) ** -1.39, V_l=0.012 * (D_mm / 2.0) ** 1.74, a=2.0, V_min=0.005)


def slowing_distance(V, p):
    viscous = (min(V, p["V_l"]) - p["V_min"]) / p["a"]
    constant = (V**2 - p["V_l"] ** 2) / (2 * p["K"]) if V > p["V_l"] else 0.0
    return max(viscous, 0.0) + constant


def sample_point(rng, D, theta, Xi, n, spec):
    D_mm = D / MM
    theta_T = spec.get("theta_T", true_theta_T(D_mm, spec["engine"]))
    alpha = true_alpha(theta, D, theta_T, spec["engine"])
    V = speed_from_runup(Xi, theta)
    model = spec.get("model", true_model(D_mm))
    L = (slowing_distance(V, model) * (1 + 0.08 * rng.standard_normal(n))
         + rng.gamma(4.0, D / 4.0, n)
         + (rng.exponential(1.0 / alpha, n) if alpha > 1e-9 else np.full(n, np.inf)))
    L = np.maximum(L, 0.0)
    status = np.where(L > PLANE_LENGTH, 1, 0).astype(np.int8)
    L = np.minimum(L, PLANE_LENGTH)
    speed = 0.5 * V + 0.01 + 0.002 * rng.random(n)
    airborne = np.clip(rng.beta(2, 5, n) + (0.45 if theta > theta_T + 3.0 else 0.0), 0, 1)
    return dict(stop_distance=L, stop_time=L / speed, status=status,
                n_collisions=rng.poisson(L / (0.45 * MM) + 1).astype(np.int32),
                airborne_fraction=airborne, mean_speed=speed), V


def make_cube(name, spec, rng):
    D = np.array(spec["D"]) * MM
    theta = np.array(spec["theta"], dtype=float)
    if "V_i" in spec:   # a campaign given in V_i: X_i from the launch at the campaign's first θ
        Xi = np.array([runup_from_speed(v * CM, theta[0]) for v in spec["V_i"]])
    else:
        Xi = np.array(spec["Xi"]) * CM
    n = spec["n"]
    shape = (D.size, theta.size, Xi.size, n)
    data = {k: np.full(shape, np.nan) for k in
            ("stop_distance", "stop_time", "airborne_fraction", "mean_speed")}
    status = np.full(shape, -1, dtype=np.int8)
    n_collisions = np.full(shape, -1, dtype=np.int32)
    n_balls = np.zeros(shape[:3], dtype=np.int32)
    V_i = np.zeros(shape[:3])
    for i, d in enumerate(D):
        for j, t in enumerate(theta):
            for k, x in enumerate(Xi):
                # one point per campaign is short of balls, so the padding is exercised
                m = n - 7 if (i, j, k) == (0, 0, 0) else n
                balls, V = sample_point(rng, d, t, x, m, spec)
                for key in data:
                    data[key][i, j, k, :m] = balls[key]
                status[i, j, k, :m] = balls["status"]
                n_collisions[i, j, k, :m] = balls["n_collisions"]
                n_balls[i, j, k] = m
                V_i[i, j, k] = V
    dims = ("D", "theta", "Xi", "ball")
    units = dict(stop_distance="m", stop_time="s", airborne_fraction="1", mean_speed="m s-1")
    ds = xr.Dataset({k: (dims, v, {"units": units[k]}) for k, v in data.items()})
    ds["status"] = (dims, status, {k: v for k, v in STATUS_ATTRS.items()})
    ds["n_collisions"] = (dims, n_collisions, {"units": "1"})
    ds["n_balls"] = (dims[:3], n_balls, {"units": "1", "long_name": "real balls at the point"})
    ds["V_i"] = (dims[:3], V_i, {"units": "m s-1", "long_name": "launch speed"})
    ds = ds.assign_coords(D=("D", D, {"units": "m"}), theta=("theta", theta, {"units": "degree"}),
                          Xi=("Xi", Xi, {"units": "m"}), ball=("ball", np.arange(n, dtype=np.int32)))
    ds.attrs.update(campaign=name, engine=spec["engine"], bed=spec["bed"], plane_length=PLANE_LENGTH,
                    Conventions="CF-1.11", source="tests/data/make_test_data.py (synthetic)")
    return ds


def make_ledger_cube(rng):
    """The ledger campaign's cube: make_cube's balls, each with a closed energy balance. The dissipated
    energy (launch kinetic energy, spin included, plus gravity's work over L) goes to the channels in
    shares that move from impacts to rolling friction as D grows and V_i falls; 0.3 % is left over as
    the residual (2 % at one point); the faster balls fly more of their path."""
    from incline.constants import STEEL_DENSITY, G

    cube = make_cube("energy_ledger", LEDGER_CAMPAIGN, rng)
    D = cube["D"].values[:, None, None, None]
    theta = np.radians(cube["theta"].values)[None, :, None, None]
    V = cube["V_i"].values[..., None]
    L = cube["stop_distance"].values
    mass = STEEL_DENSITY * np.pi * D**3 / 6
    kinetic = 0.7 * mass * V**2
    gravity = mass * G * np.sin(theta) * L
    kept = np.full(L.shape, 0.997)
    kept[-1, :, 0] = 0.98   # one point whose balance misses by 2 %, so the figure marks its residual
    impacts = np.clip(0.75 + 0.3 * V - 30.0 * D, 0.1, 0.9)
    rolling = 1 - impacts
    shares = {"loss_normal_dashpot": impacts * 0.98, "loss_tangential_dashpot": impacts * 0.012,
              "loss_sliding": impacts * 0.008, "loss_rolling_friction": rolling * 0.6,
              "loss_rolling_dashpot": rolling * 0.4}
    lost = kinetic + gravity
    data = {name: lost * share * kept for name, share in shares.items()}
    data.update(kinetic_start=kinetic * np.ones_like(L), kinetic_end=np.zeros_like(L), gravity_work=gravity,
                elastic_start=np.zeros_like(L), elastic_end=np.zeros_like(L))
    data["energy_residual"] = (data["kinetic_start"] + data["gravity_work"]
                               - sum(data[name] for name in LEDGER_LOSSES))
    flown = np.clip(1.2 * V + 0.05 + 0.01 * rng.standard_normal(L.shape), 0.0, 0.95)
    data["flight_share"] = flown
    data["n_flights_long"] = np.round(flown * L / (2.0 * MM))
    data["grains_touched_per_length"] = (1 - 0.7 * flown) * 2500.0
    units = {name: "J" for name in data} | {"flight_share": "1", "n_flights_long": "1",
                                            "grains_touched_per_length": "m-1"}
    real = np.isfinite(L)
    for name, value in data.items():
        cube[name] = (cube["stop_distance"].dims, np.where(real, value, np.nan), {"units": units[name]})
    return cube


FIT_SETTINGS = {"n_boot": 200, "seed": 7}


def fit_cube(cube):
    from incline.fit import fit_campaign

    return fit_campaign(cube, FIT_SETTINGS)


# ---------------------------------------------------------------- traces (Figs. 10-12)
def make_trace(rng, V0, D=5 * MM, theta=1.0, grain=1 * MM, K=1.0, V_l=0.07, a=4.0, V_min=0.01):
    """Long jumps (Δx ∝ v²) under a constant deceleration above V_l, then small bounces and rolling
    over each grain under a viscous one, until V_min."""
    R = D / 2
    events_t, events_x, seg_v = [0.0], [0.0], []
    t = x = 0.0
    v = V0
    small_bounce_time = np.nan
    while v > V_min:
        if v > V_l:
            dx = max(0.03 * v**2 * (1 + 0.2 * rng.standard_normal()), 0.3 * grain)
            dt = dx / v
            v_next = v - K * dt
        else:
            if not np.isfinite(small_bounce_time):
                small_bounce_time = t
            hops = rng.integers(2, 5)
            pieces = list(np.full(hops, 0.05 * grain * (1 + 0.3 * rng.random()))) + [0.0]
            pieces[-1] = grain - sum(pieces)
            for dx in pieces:
                dt = dx / v
                seg_v.append(v)
                t, x = t + dt, x + dx
                events_t.append(t)
                events_x.append(x)
                v = v * math.exp(-a * dt)
            continue
        seg_v.append(v)
        t, x = t + dt, x + dx
        events_t.append(t)
        events_x.append(x)
        v = v_next
    events_t, events_x, seg_v = np.array(events_t), np.array(events_x), np.array(seg_v)
    t_end = events_t[-1] + 0.05
    time = np.arange(0.0, t_end, 0.002)
    seg = np.clip(np.searchsorted(events_t, time, side="right") - 1, 0, seg_v.size)
    moving = seg < seg_v.size
    vx = np.where(moving, seg_v[np.minimum(seg, seg_v.size - 1)], 0.0)
    xs = np.where(moving, np.interp(time, events_t, events_x), events_x[-1])
    start = events_t[np.minimum(seg, events_t.size - 2)]
    stop = events_t[np.minimum(seg + 1, events_t.size - 1)]
    frac = np.where(moving, (time - start) / np.maximum(stop - start, 1e-12), 0.0)
    flight = stop - start
    height = np.where(moving, 9.81 * flight**2 / 8, 0.0)
    z = R + grain / 2 + 4 * height * frac * (1 - frac)
    vz = np.gradient(z, time)
    zeros = np.zeros_like(time)
    ds = xr.Dataset(
        {"x": ("time", xs, {"units": "m"}), "y": ("time", zeros, {"units": "m"}),
         "z": ("time", z, {"units": "m"}), "vx": ("time", vx, {"units": "m s-1"}),
         "vy": ("time", zeros, {"units": "m s-1"}), "vz": ("time", vz, {"units": "m s-1"}),
         "wx": ("time", zeros, {"units": "s-1"}), "wy": ("time", vx / R, {"units": "s-1"}),
         "wz": ("time", zeros, {"units": "s-1"}),
         "collision_time": ("collision", events_t[1:], {"units": "s"}),
         "collision_x": ("collision", events_x[1:], {"units": "m"}),
         "collision_grain": ("collision", np.arange(events_t.size - 1, dtype=np.int32))},
        coords={"time": ("time", time, {"units": "s"})},
        attrs=dict(engine="dem3d", bed="md", D=D, theta=theta, V_i=V0,
                   small_bounce_time=float(small_bounce_time),
                   source="tests/data/make_test_data.py (synthetic)"))
    return ds


# ---------------------------------------------------------------- a bed patch and its diagnostics
def make_patch(length=8 * MM, width=4 * MM, r_min=0.20 * MM, r_max=0.25 * MM, fraction=0.80):
    """A small sand-like patch from the project's own bed generator."""
    return generate(length, width, r_min, r_max, fraction, seed=SEED)


def diagnose(bed):
    result = bed_diagnostics.diagnose(bed)
    if not isinstance(result, xr.Dataset):
        result = xr.Dataset({k: np.asarray(v) for k, v in dict(result).items()})
    for name in ("psi6_local",):   # netCDF has no complex type: keep the magnitude
        if name in result and np.iscomplexobj(result[name]):
            result[name] = np.abs(result[name])
    return result


# ---------------------------------------------------------------- writing
def write(ds, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    encoding = {}
    for name, var in ds.variables.items():
        if name in ds.coords:
            encoding[name] = {"_FillValue": None}
        elif var.dtype.kind in "fiu":
            # only the per-ball arrays are worth chunking: HDF5 chunks cost ~4 kB per small variable
            encoding[name] = {"zlib": True, "complevel": 4} if var.size > 256 else {}
            if name == "status":
                encoding[name]["_FillValue"] = np.int8(-1)
            elif name == "n_collisions":
                encoding[name]["_FillValue"] = np.int32(-1)
    tmp = path.with_suffix(".nc.tmp")
    ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
    tmp.replace(path)


def main(out=Path("tests/data")):
    out = Path(out)
    for k, (name, spec) in enumerate(CAMPAIGNS.items()):
        rng = np.random.default_rng(np.random.SeedSequence(SEED, spawn_key=(k,)))
        cube = make_cube(name, spec, rng)
        write(cube, out / "cubes" / f"{name}.nc")
        write(fit_cube(xr.open_dataset(out / "cubes" / f"{name}.nc").load()), out / "fits" / f"{name}.nc")
    rng = np.random.default_rng(np.random.SeedSequence(SEED, spawn_key=(200,)))
    write(make_ledger_cube(rng), out / "cubes" / "energy_ledger.nc")
    rng = np.random.default_rng(np.random.SeedSequence(SEED, spawn_key=(100,)))
    for V0 in (0.20, 0.30, 0.40):
        write(make_trace(rng, V0), out / "traces" / f"trace_Vi{V0 * 100:.0f}.nc")
    bed = make_patch()
    write(bed, out / "beds" / "sand_patch.nc")
    write(diagnose(bed), out / "beds" / "sand_patch_diagnostics.nc")
    total = sum(p.stat().st_size for p in out.rglob("*.nc"))
    print(f"wrote {len(list(out.rglob('*.nc')))} files, {total / 1e6:.2f} MB, under {out}")


if __name__ == "__main__":
    main(*sys.argv[1:])
