"""Trajectories and batch records that tests/physics/test_dem3d_rolling.py holds the engine to, bit for bit.

Written by the engine as it stood before rolling resistance (commit 6b10fd5), so that the test shows
that mu_roll = 0 and every later change to the kernel leave today's physics exactly as it was:
    PYTHONPATH=<checkout of 6b10fd5>/src python tests/data/dem3d/make_reference.py
The sand_3mm_hertz case was rewritten once since, by `python tests/data/dem3d/make_reference.py` on the
commit that integrates the Hertz constants with IEEE-exact arithmetic instead of solve_ivp (the dashpot
coefficient moved by ~1e-7 of itself, which this chaotic run turns into micrometres); the other cases'
arrays were left exactly as 6b10fd5 wrote them. On 2026-12-21 every case was rewritten once more, when the
bed generator moved to per-grain streams (issue 24: new beds, so new trajectories): first the engine of that
day was shown to reproduce every array of the file then committed, bit for bit, on beds drawn by the
previous generator; then `python tests/data/dem3d/make_reference.py` wrote the file on the new beds.
tests/physics/test_portable_bytes.py requires the same arrays with the CPU's dispatch narrowed.
"""
from pathlib import Path

import numpy as np

from incline import beds, dem3d

CASES = {  # name: (bed, D m, theta deg, V_i m/s, Params)
    "sand_2mm": ("sand", 2e-3, 3.5, 0.04, {}),
    "sand_10mm": ("sand", 10.3e-3, 2.0, 0.25, {}),
    "md_5mm": ("md", 5e-3, 1.0, 0.3, {}),
    "sand_3mm_hertz": ("sand", 3e-3, 4.0, 0.1, {"contact_law": "hertz"}),
    "sand_3mm_clipped": ("sand", 3e-3, 3.0, 0.1, {"clip_normal": True}),
}


def reference_beds():
    return {"sand": beds.generate(0.08, 0.01, 0.125e-3, 0.325e-3, 0.8, 1, height_jitter=0.125e-3),
            "md": beds.generate(0.08, 0.01, 0.5e-3, 0.5e-3, 0.8, 2, height_jitter=0.2e-3)}


def run_cases():
    """Every case's batch records and trace, as one flat dict of arrays."""
    bed_of = reference_beds()
    out = {}
    for name, (bed, D, theta, V_i, options) in CASES.items():
        params = dem3d.Params(**options)
        batch = dem3d.run_batch(bed_of[bed], D, theta, V_i, 4, 11, params)
        for var in ("stop_distance", "stop_time", "status", "n_collisions", "airborne_fraction"):
            out[f"{name}/{var}"] = batch[var].values
        pos, vel, omega = dem3d.launch_state(bed_of[bed], D, V_i, 0.005, params, theta)
        trace = dem3d.trace(bed_of[bed], D, theta, pos, vel, omega, params, t_max=0.2, sample_dt=1e-3)
        for var in ("x", "z", "vx", "vz", "wy"):
            out[f"{name}/trace_{var}"] = trace[var].values
    return out


if __name__ == "__main__":
    np.savez_compressed(Path(__file__).with_name("reference.npz"), **run_cases())
