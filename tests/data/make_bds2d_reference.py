"""Write tests/data/bds2d_reference.nc: bds2d.run_batch and trace records at a few points.

    python tests/data/make_bds2d_reference.py

Run it only when the 2D model's results are meant to change. tests/physics/test_bds2d_reference.py
compares the engine's records with this file bit for bit, so a refactor of the kernel that is meant to
keep results (e.g. splitting _simulate into helpers) is checked to keep them exactly.
"""
from pathlib import Path

from incline import bds2d

OUT = Path(__file__).with_name("bds2d_reference.nc")
SAND = bds2d.Line(r_min=0.20e-3, r_max=0.25e-3, fraction=0.8, length=0.1)
# (name, line, D, theta_deg, V_i, n_balls, seed, params)
POINTS = [
    ("sand_theta3", SAND, 2e-3, 3.0, 0.05, 40, 1, bds2d.Params()),
    ("sand_theta8", SAND, 2e-3, 8.0, 0.05, 40, 2, bds2d.Params()),
    ("sand_theta12", SAND, 2e-3, 12.0, 0.3, 20, 3, bds2d.Params()),
    ("sand_frictionless", SAND, 3e-3, 5.0, 0.1, 30, 4, bds2d.Params(mu=0.0, e_n=0.8)),
    ("shared_line", SAND, 2e-3, 6.0, 0.05, 30, 5, bds2d.Params(line_per_ball=False)),
    ("regular", bds2d.RegularLine(r=0.25e-3, gap=0.1e-3, length=0.03), 2e-3, 4.0, 0.05, 5, 6, bds2d.Params()),
]
VARIABLES = ("stop_distance", "stop_time", "status", "n_collisions", "airborne_fraction", "mean_speed",
             "n_events", "dissipated_energy", "gravitational_work", "line_offset")
TRACE = ("sand_theta8", 3)   # one traced ball: every recorded event must agree too


def records():
    """{name: Dataset} of the batches at POINTS, and the trace, as the engine makes them now."""
    out = {}
    for name, line, D, theta, V_i, n, seed, params in POINTS:
        ds = bds2d.run_batch(line, D, theta, V_i, n, seed, params)
        out[name] = ds[list(VARIABLES)].drop_vars("ball")
    name, ball = TRACE
    _, line, D, theta, V_i, _, seed, params = next(p for p in POINTS if p[0] == name)
    tr = bds2d.trace(line, D, theta, V_i, params, seed=seed, ball=ball)
    out["trace"] = tr.drop_attrs() if hasattr(tr, "drop_attrs") else tr
    return out


def main():
    groups = records()
    mode = "w"
    for name, ds in groups.items():
        ds = ds.copy()
        ds.attrs = {}
        ds.to_netcdf(OUT, mode=mode, group=name)
        mode = "a"
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
