"""The screening table of the candidate mechanisms (issue 19) from the sensitivity map and the screening.

Run:  python benchmarks/screening_table.py results/sensitivity/jacobian.nc results/screening/jacobian.nc
Both come from the sensitivity stage (`snakemake --cores 2 sensitivity`, and the same with
`--configfile config/screening.yaml`): the same conditions, ball counts and seeds (common random
numbers), so each mechanism's strengths compare with one default point. Prints a markdown table: each
row a mechanism at one strength (the config values it sets), each column a scorecard row's value there.
"""
import json
import sys

import numpy as np
import xarray as xr

ROWS = {"table1.K.D2": "K(2)", "table1.K.D3": "K(3)", "table1.K.D4.7": "K(4.7)", "table1.K.D10.3": "K(10.3)",
        "fig02.theta_T.D2": "θ_T(2 mm)", "fig04.theta_AB.D3": "θ_AB(3 mm)", "fig04.theta_AB.D10.3": "θ_AB(10.3 mm)",
        "fig01.alpha.theta5": "α(5°) cm⁻¹", "fig01.peak.theta3.5": "Fig. 1 peak (L/D)"}


def _setting(ds, parameter, arm):
    step = json.loads(str(ds["step"].sel(parameter=parameter).values))
    return ", ".join(f"{path.split('.')[-1]} {value:g}" for path, value in step.get(arm, {}).items())


def main(paths):
    maps = [xr.load_dataset(p) for p in paths]
    base = maps[0]
    cells = ["default"] + [f"{base['default_value'].sel(row=r).item():.3g}" for r in ROWS]
    print("| mechanism, strength | " + " | ".join(ROWS.values()) + " |")
    print("|---" * (len(ROWS) + 1) + "|")
    print("| " + " | ".join(cells) + " |")
    seen = set()
    for ds in maps:
        for parameter in ds["parameter"].values:
            for arm in ("down", "up"):
                point = f"{parameter}__{arm}"
                if point not in ds["point"].values:
                    continue
                label = f"{parameter}: {_setting(ds, parameter, arm)}"
                if label in seen:
                    continue
                seen.add(label)
                values = [ds["value"].sel(point=point, row=r).item() for r in ROWS]
                print(f"| {label} | " + " | ".join("—" if not np.isfinite(v) else f"{v:.3g}" for v in values) + " |")
    print("| paper | " + " | ".join(f"{base['paper'].sel(row=r).item():g}" for r in ROWS) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
