"""Batches grouped into one job are, ball for ball, the batches run one to a job."""
import numpy as np
import pytest
import xarray as xr

from incline import batches, beds
from incline.seeds import batch_seed

SETTINGS = {"dem3d": dict(e_n=0.6, mu=0.13, t_c_s=1e-4, dt_per_t_c=0.02, contact_law="linear",
                          clip_normal_force=False, v_stop_cm_s=0.1, t_rest_s=0.01, t_max_s=0.05),
            "bds2d": dict(e_n=0.6, mu=0.13)}


@pytest.fixture(scope="module")
def bed():
    return beds.generate(length=0.03, width=0.01, r_min=0.0002, r_max=0.00025, fraction=0.6, seed=3)


def seed_of(engine):
    return lambda b: batch_seed(19980501, engine, "sand", "2", "3.5", "0.2", b)


@pytest.mark.parametrize("engine", ["dem3d", "bds2d"])
def test_a_run_of_batches_holds_exactly_the_separate_batches(bed, engine):
    """Batches 1-3 of 4 balls in one run: every variable equal, bit for bit, to batches 1, 2 and 3
    simulated separately, and the balls numbered 4..15."""
    run = batches.simulate_run(engine, bed, 0.002, 3.5, 0.002, 1, 3, 4, SETTINGS[engine], seed_of(engine))
    separate = xr.concat([batches.simulate(engine, bed, 0.002, 3.5, 0.002, b, 4, SETTINGS[engine], seed_of(engine)(b))
                          for b in (1, 2, 3)], dim="ball", data_vars="minimal", coords="minimal")
    np.testing.assert_array_equal(run["ball"].values, np.arange(4, 16))
    assert set(run.data_vars) == set(separate.data_vars)
    xr.testing.assert_identical(run.drop_attrs(), separate.drop_attrs())
    assert run.attrs["batches"] == "1-3" and len(run.attrs["seed_spawn_key"].split(";")) == 3
