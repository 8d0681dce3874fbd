"""The 2D model's records are bit-identical to the committed reference (tests/data/bds2d_reference.nc).

The reference was written by tests/data/make_bds2d_reference.py before the kernel was split into helpers;
a change that is meant to keep the physics must keep every record exactly, at every point.
"""
import importlib.util
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

DATA = Path(__file__).parents[1] / "data"
spec = importlib.util.spec_from_file_location("make_bds2d_reference", DATA / "make_bds2d_reference.py")
reference = importlib.util.module_from_spec(spec)
spec.loader.exec_module(reference)


@pytest.fixture(scope="module")
def now():
    return reference.records()


@pytest.mark.parametrize("group", [p[0] for p in reference.POINTS] + ["trace"])
def test_records_match_the_reference_bit_for_bit(now, group):
    want = xr.load_dataset(reference.OUT, group=group)
    got = now[group]
    assert sorted(got.data_vars) == sorted(want.data_vars)
    for name in want.data_vars:
        np.testing.assert_array_equal(got[name].values, want[name].values, err_msg=f"{group}.{name}")
    for name in want.coords:
        np.testing.assert_array_equal(got[name].values, want[name].values, err_msg=f"{group}.{name}")
