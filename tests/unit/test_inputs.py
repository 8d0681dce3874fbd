"""A pipeline file that cannot be read fails in one line: the file, what is wrong, how to rebuild it."""
import numpy as np
import pytest
import xarray as xr

from incline import inputs


@pytest.fixture
def good(tmp_path):
    path = tmp_path / "batch0.nc"
    xr.Dataset({"status": ("ball", np.zeros(3, np.int8))}).to_netcdf(path, engine="netcdf4")
    return path


def test_a_good_file_reads_whole(good):
    assert inputs.load_netcdf(good, "batch", ("status",))["status"].size == 3


@pytest.mark.parametrize("damage, what", [
    (lambda p: p.write_bytes(p.read_bytes()[: p.stat().st_size // 2]), "not a readable netCDF4 file"),
    (lambda p: p.write_text("not a netCDF file\n"), "not a readable netCDF4 file"),
    (lambda p: xr.Dataset({"other": ("ball", [1.0])}).to_netcdf(p, engine="netcdf4"),
     "lacks the variable(s) status"),
])
def test_a_damaged_file_names_itself_the_fault_and_the_rebuild(good, damage, what):
    damage(good)
    with pytest.raises(inputs.DamagedInput) as error:
        inputs.load_netcdf(good, "batch", ("status",))
    message = str(error.value)
    assert "\n" not in message and error.value.__cause__ is None
    assert f"batch file {good}" in message and what in message
    assert f"snakemake --cores 2 --force {good}" in message


def test_a_missing_file_is_not_called_damaged(tmp_path):
    with pytest.raises(FileNotFoundError):
        inputs.load_netcdf(tmp_path / "nowhere.nc", "bed")
