"""A damaged input fails its consuming job with one line: the file, what is wrong, the command that
rebuilds it. Running that command, then the workflow, restores the results (same config, same bytes).
A file lacking a variable gets the same kind of line (tests/unit/test_inputs.py)."""
import pytest
import xarray as xr

from incline.config import bed_file

from conftest import planned, read_config, snakemake

pytestmark = pytest.mark.slow
BATCH = "results/sims/dem3d/sand/D2/theta3.5/Xi0.2/batch0.nc"
CUBE = "results/cubes/sweep.nc"


def truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def the_line(output, path):
    """The one output line that names the file and the command that rebuilds it."""
    lines = {line.strip() for line in output.splitlines()
             if path in line and f"snakemake --cores 2 --force {path}" in line}
    assert len(lines) == 1, output[-3000:]
    return lines.pop()


def test_a_truncated_batch_fails_the_cube_naming_it_and_its_rebuild(tree):
    cube = xr.load_dataset(tree / CUBE)
    truncate(tree / BATCH)
    result = snakemake(tree, "--cores", "1", CUBE, check=False)
    assert result.returncode != 0
    line = the_line(result.output, BATCH)
    assert "batch file" in line and "not a readable netCDF4 file" in line and "HDF error" in line, line
    log = (tree / "logs" / "cube" / "sweep.log").read_text()
    assert line in log and "_netCDF4" not in log   # the job's log holds the line, not netCDF4's own traceback
    snakemake(tree, "--cores", "1", "--force", BATCH)
    snakemake(tree, "--cores", "1", CUBE)
    xr.testing.assert_identical(xr.load_dataset(tree / CUBE), cube)


def test_a_truncated_bed_fails_its_batch_naming_it_and_its_rebuild(tree):
    bed = bed_file(read_config(tree), "sand")
    truncate(tree / bed)
    (tree / BATCH).unlink()   # a batch that must be (re)computed, so a job reads the damaged bed
    result = snakemake(tree, "--cores", "1", BATCH, check=False)
    assert result.returncode != 0
    line = the_line(result.output, bed)
    assert "bed file" in line and "not a readable netCDF4 file" in line, line
    snakemake(tree, "--cores", "1", "--force", bed)
    # The rebuilt bed has the bytes the other batches were made from: of the simulations, only the
    # missing batch runs (then what gathers it).
    jobs = planned(tree)
    assert {out for rule, out in jobs if rule in ("bed", "simulate", "trace")} == {BATCH}, jobs

