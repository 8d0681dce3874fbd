"""The two engines behind one interface: config settings (paper units) → engine Params → a batch.

Public: params, run_batch, trace.
Settings are the config's `engines.<name>` slice, as plain builtins; this is the one place that
knows how config keys map onto each engine's SI Params.
"""
import numpy as np

from incline import bds2d, dem3d


def params(engine, settings):
    """The engine's Params from its config slice."""
    if engine == "dem3d":
        return dem3d.Params(
            e_n=settings["e_n"], mu=settings["mu"], t_c=settings["t_c_s"],
            dt=settings["t_c_s"] * settings["dt_per_t_c"], g=settings.get("g_m_s2", 9.81),
            density=settings.get("density_kg_m3", 7850.0), v_stop=settings["v_stop_cm_s"] / 100,
            t_rest=settings["t_rest_s"], t_hold=settings.get("t_hold_s", dem3d.Params.t_hold),
            t_max=settings["t_max_s"],
            contact_law=settings["contact_law"], clip_normal=settings["clip_normal_force"],
            mu_roll=settings.get("mu_roll", dem3d.Params.mu_roll),
            roll_lever=settings.get("roll_lever", dem3d.Params.roll_lever),
            roll_damping=settings.get("roll_damping", dem3d.Params.roll_damping),
        )
    if engine == "bds2d":
        return bds2d.Params(e_n=settings["e_n"], mu=settings["mu"], g=settings.get("g_m_s2", 9.81),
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
