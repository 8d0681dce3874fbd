"""The two engines behind one interface: config settings (paper units) → engine Params → a batch.

Public: params, run_batch, trace, warm_up.
Settings are the config's `engines.<name>` slice, as plain builtins; this is the one place that
knows how config keys map onto each engine's SI Params. An engine's module (and its numba kernels)
is executed only when a job first uses it, so a dem3d batch never loads bds2d.
"""
import importlib.util
import sys

import numpy as np

from incline import constants


def _lazy(name):
    """The module `name`, executed on its first attribute access (importlib.util.LazyLoader)."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    spec.loader = importlib.util.LazyLoader(spec.loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    parent, _, child = name.rpartition(".")
    setattr(sys.modules[parent], child, module)
    return module


bds2d = _lazy("incline.bds2d")
dem3d = _lazy("incline.dem3d")


def params(engine, settings):
    """The engine's Params from its config slice."""
    if engine == "dem3d":
        return dem3d.Params(
            e_n=settings["e_n"], mu=settings["mu"], t_c=settings["t_c_s"],
            dt=settings["t_c_s"] * settings["dt_per_t_c"], g=settings.get("g_m_s2", constants.G),
            density=settings.get("density_kg_m3", constants.STEEL_DENSITY), v_stop=settings["v_stop_cm_s"] / 100,
            t_rest=settings["t_rest_s"], t_hold=settings.get("t_hold_s", dem3d.Params.t_hold),
            t_max=settings["t_max_s"],
            contact_law=settings["contact_law"], clip_normal=settings["clip_normal_force"],
            mu_roll=settings.get("mu_roll", dem3d.Params.mu_roll),
            roll_lever=settings.get("roll_lever", dem3d.Params.roll_lever),
            roll_damping=settings.get("roll_damping", dem3d.Params.roll_damping),
            roll_spring=settings.get("roll_spring", dem3d.Params.roll_spring),
            roll_stiffness=settings.get("roll_stiffness", dem3d.Params.roll_stiffness),
            ledger=bool(settings.get("ledger", dem3d.Params.ledger)),
            ledger_every=int(settings.get("ledger_every", dem3d.Params.ledger_every)),
        )
    if engine == "bds2d":
        return bds2d.Params(e_n=settings["e_n"], mu=settings["mu"], g=settings.get("g_m_s2", constants.G),
                            line_per_ball=settings.get("line_per_ball", True))
    raise ValueError(f"unknown engine {engine!r}")


def line_of_bed(bed):
    """The 2D model's random line with the bed's grain radii, coverage and length."""
    r = bed["r"].values
    return bds2d.Line(r_min=float(np.min(r)), r_max=float(np.max(r)),
                      fraction=float(bed.attrs["fraction"]), length=float(bed.attrs["length"]))


def run_batch(engine, bed, D, theta_deg, V_i, n_balls, seed, settings, progress=None):
    """Per-ball records of one batch (SI), from either engine."""
    p = params(engine, settings)
    if engine == "dem3d":
        return dem3d.run_batch(bed, D, theta_deg, V_i, n_balls, seed, p, progress=progress)
    return bds2d.run_batch(line_of_bed(bed), D, theta_deg, V_i, n_balls, seed, p, progress=progress)


def trace(engine, bed, D, theta_deg, V_i, settings, t_max, sample_dt):
    """One trajectory (SI) launched from the sheet's edge at V_i in the middle of the strip, sampled every
    sample_dt for at most t_max; Figs. 10-12 read it."""
    if engine != "dem3d":
        raise ValueError(f"engine {engine!r} has no sampled trajectories: a trace set needs engine dem3d")
    p = params(engine, settings)
    pos, vel, omega = dem3d.launch_state(bed, D, V_i, bed.attrs["width"] / 2, p, theta_deg)
    return dem3d.trace(bed, D, theta_deg, pos, vel, omega, p, t_max=t_max, sample_dt=sample_dt)


# Settings of the warm-up's balls: numba compiles a kernel per argument types, never per value, so any
# settings compile what every job calls
_WARM_UP_SETTINGS = {
    "dem3d": dict(e_n=0.6, mu=0.13, t_c_s=1e-4, dt_per_t_c=0.02, contact_law="linear", clip_normal_force=False,
                  v_stop_cm_s=0.1, t_rest_s=0.01, t_max_s=0.05),
    "bds2d": dict(e_n=0.6, mu=0.13),
}


def warm_up(engine):
    """Compile, or load from numba's cache, every kernel a job of `engine` calls (dem3d: a batch of two
    balls without the energy ledger, one with it kept by one ball, and a trace), over three grains;
    returns the variants run. Run once before the jobs, it spares jobs that start together each
    compiling the same kernel (~30 CPU-s apiece on an empty cache)."""
    from incline import beds

    settings = _WARM_UP_SETTINGS[engine]
    bed = beds.make_bed(x=[0.002, 0.004, 0.006], y=[0.001, 0.002, 0.003], r=[2.25e-4] * 3, length=0.008,
                        width=0.004)
    seed = np.random.SeedSequence(0)
    if engine == "bds2d":
        run_batch(engine, bed, 2e-3, 3.5, 0.02, 1, seed, settings)
        return ["batch"]
    for every in (0, 2):
        run_batch(engine, bed, 2e-3, 3.5, 0.02, 2, seed, {**settings, "ledger_every": every})
    trace(engine, bed, 2e-3, 3.5, 0.02, settings, t_max=0.01, sample_dt=1e-3)
    return ["batch", "batch with the ledger's sample", "trace"]
