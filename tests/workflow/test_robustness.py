"""A killed batch never counts as done, and an engine failure fails its job loudly."""
import os
import re
import signal
import subprocess
import sys
import time

import pytest
import xarray as xr

from incline.config import bed_file

from conftest import read_config, snakemake, tiny_copy, write_config

pytestmark = pytest.mark.slow
BATCH = "results/sims/dem3d/sand/D2/theta3.5/Xi0.2/batch0.nc"
LOG = "logs/simulate/dem3d/sand/D2_theta3.5_Xi0.2_b0.log"


@pytest.fixture
def tiny(tmp_path):
    return tiny_copy(tmp_path / "wf")


def test_sigkill_mid_batch_then_rerun_completes(tiny):
    config = read_config(tiny)
    config["batch_size"] = 60
    config["engines"]["dem3d"]["t_max_s"] = 3.0
    write_config(tiny, config)
    snakemake(tiny, "--cores", "1", bed_file(config, "sand"))
    job = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "1", BATCH], cwd=tiny,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and "balls " not in _read(tiny / LOG):
        time.sleep(0.2)
    assert "balls " in _read(tiny / LOG), "the batch never logged progress"
    os.killpg(job.pid, signal.SIGKILL)
    job.wait()
    assert not (tiny / BATCH).exists(), "a killed batch left its output in place"
    # A killed Snakemake cannot release its lock; --unlock is its documented recovery step.
    snakemake(tiny, "--unlock")
    snakemake(tiny, "--cores", "1", BATCH)
    balls = xr.load_dataset(tiny / BATCH)
    assert balls.sizes["ball"] == 60
    assert "Nothing to be done" in snakemake(tiny, "-n", BATCH).output


def test_engine_error_fails_the_job_naming_point_and_ball(tiny):
    config = read_config(tiny)
    config["engines"]["dem3d"]["t_c_s"] = 0.006  # soft: at rest a ball sinks 3.5% of R, an impact overlaps past 5%
    write_config(tiny, config)
    result = snakemake(tiny, "--cores", "1", "results/cubes/sweep.nc", check=False)
    assert result.returncode != 0
    logs = "".join(_read(path) for path in (tiny / "logs" / "simulate").rglob("*.log"))
    assert re.search(r"BatchError: dem3d D=2 mm theta=(3\.5|5) deg Xi=0\.2 cm batch 0: ball \d+ failed", logs), logs[-2000:]
    assert "overlap" in logs  # the engine's reason travels with it
    assert "BatchError" in result.output
    assert not (tiny / "results" / "cubes" / "sweep.nc").exists()
    assert not list((tiny / "results" / "sims").rglob("*.nc"))


def test_long_batches_log_progress_rate_and_eta(tiny):
    snakemake(tiny, "--cores", "1", BATCH)
    log = _read(tiny / LOG)
    assert "balls 3/3" in log and "balls/s" in log and "ETA" in log


def _read(path):
    return path.read_text() if path.exists() else ""
