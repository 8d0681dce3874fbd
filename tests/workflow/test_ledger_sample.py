"""Every dem3d batch keeps the energy ledger for a sample of its balls (engines.dem3d.ledger_every), and
the campaign's cube carries it: the tiny run keeps it for balls 0, 2, 4, ..."""
import numpy as np
import pytest
import xarray as xr

from conftest import read_config

pytestmark = pytest.mark.slow
BATCH = "results/sims/dem3d/sand/D2/theta3.5/Xi0.2/batch0.nc"


def test_every_dem3d_batch_and_its_cube_carry_the_ledger_for_the_sample(tiny_finished):
    every = read_config(tiny_finished)["engines"]["dem3d"]["ledger_every"]
    batch = xr.load_dataset(tiny_finished / BATCH).squeeze(("D", "theta", "Xi"))
    kept = np.arange(batch.sizes["ball"]) % every == 0
    for name in ("loss_sliding", "kinetic_start", "energy_residual", "n_flights_long"):
        np.testing.assert_array_equal(np.isfinite(batch[name].values), kept, err_msg=name)
    scale = batch["kinetic_start"] + batch["elastic_start"] + abs(batch["gravity_work"])
    assert (abs(batch["energy_residual"]) < 0.05 * scale).values[kept].all()   # the balance closes
    cube = xr.load_dataset(tiny_finished / "results" / "cubes" / "sweep.nc")
    point = cube["loss_sliding"].sel(D=2e-3, theta=3.5, Xi=2e-3, method="nearest")
    np.testing.assert_array_equal(np.isfinite(point.values[: kept.size]), kept)
