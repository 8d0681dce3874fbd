"""The paper's values (config/paper_values.yaml) and a Table I fit built from them, for the report tests."""
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

PAPER = yaml.safe_load((Path(__file__).parents[2] / "config" / "paper_values.yaml").read_text())
ROWS = PAPER["table1"]["rows"]


def table1_fit(scale=1.0):
    """A fit Dataset over D holding the paper's K and V_l times `scale` (a = 1 s-1, V_min = 0)."""
    D = np.array([r["D_mm"] for r in ROWS]) * 1e-3
    K = np.array([r["K_m_s2"] for r in ROWS]) * scale
    V_l = np.array([r["V_l_cm_s"] for r in ROWS]) * 1e-2 * scale
    data = {"K": K, "V_l": V_l, "a": np.ones(D.size), "V_min": np.zeros(D.size)}
    ds = xr.Dataset(coords={"D": ("D", D, {"units": "m"}), "theta": [2.0], "Xi": [0.01, 0.05, 0.1]})
    for name, v in data.items():
        ds[name] = ("D", v)
        ds[name + "_ci_low"] = ("D", v * 0.9 - 0.001)
        ds[name + "_ci_high"] = ("D", v * 1.1 + 0.001)
    ds["K_linear_from"] = ("D", V_l * 1.1)
    ds["phenom_theta"] = ((), 2.0)
    ds["L_mean"] = (("D", "theta", "Xi"), np.full((D.size, 1, 3), 0.15))
    ds["V_i"] = (("D", "theta", "Xi"), np.tile([0.1, 0.2, 0.3], (D.size, 1, 1)))
    return ds
