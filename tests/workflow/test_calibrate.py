"""`snakemake calibrate_grid` (wave 2's grid): one job per candidate point, kept out of `rule all`, and a tiny run end to end."""
import math
import shutil
from pathlib import Path

import pytest
import xarray as xr
import yaml

from conftest import copy_workflow, planned, read_config, snakemake, write_config

HERE = Path(__file__).parent


def n_candidates(calibration):
    return sum(len(s.get("roughness", [""])) * math.prod(len(v) for v in s["grid"].values())
               for s in calibration["searches"].values())


def test_dry_run_plans_one_job_per_point(workflow_copy):
    calibration = read_config(workflow_copy)["calibration"]
    jobs = planned(workflow_copy, "calibrate_grid")
    points = {out for rule, out in jobs if rule == "calibration_point"}
    beds = {out for rule, out in jobs if rule == "calibration_bed"}
    assert len(points) == n_candidates(calibration)
    assert all(p.startswith("results/calibration/points/") and p.endswith(".nc") for p in points)
    assert len(beds) == len(calibration["roughness"])
    assert {rule for rule, _ in jobs} == {"calibration_bed", "calibration_point", "calibration_gather", "code_stamp",
                                          "kernels"}
    assert not {rule for rule, _ in planned(workflow_copy)} & {"calibration_point", "calibration_gather"}


def test_a_searched_value_the_schema_forbids_fails_before_any_job(workflow_copy):
    config = read_config(workflow_copy)
    config["calibration"]["searches"]["ball_lever"]["grid"]["beds.sand.contact.e_n"] = [0.6, 1.5]
    write_config(workflow_copy, config)
    result = snakemake(workflow_copy, "-n", "calibrate_grid", check=False)
    assert result.returncode != 0
    assert "calibration point ball_lever__" in result.output and "__e_n_1.5" in result.output
    assert "beds.sand.contact.e_n" in result.output and "1.5" in result.output
    assert not (workflow_copy / "results").exists()


@pytest.mark.slow
def test_tiny_calibration_end_to_end(tmp_path):
    """Two points, a few balls per condition: points.nc, loss.png and best.yaml; a rerun has nothing to do."""
    workdir = copy_workflow(tmp_path / "wf")
    config = yaml.safe_load((HERE / "tiny.yaml").read_text())
    config.update(yaml.safe_load((HERE / "tiny_calibration.yaml").read_text()))
    write_config(workdir, config)
    snakemake(workdir, "--cores", "2", "calibrate_grid")
    out = workdir / "results" / "calibration"
    points = xr.load_dataset(out / "points.nc")
    cal = config["calibration"]
    ((path, values),) = cal["searches"]["rolling"]["grid"].items()
    assert points.sizes["point"] == len(values)
    assert sorted(points[path].values.tolist()) == sorted(values)
    for name in ("loss", "n_missing", "rank", "theta_T", "theta_AB", "K", "term_K", "trapped_fraction"):
        assert name in points, name
    assert points.attrs["config_hash"] and "git_commit" in points.attrs
    assert sorted(points["rank"].values.tolist()) == [1, 2]
    assert (out / "loss.png").stat().st_size > 10_000
    text = (out / "best.yaml").read_text()
    assert text.startswith("# Calibration run ")
    best = yaml.safe_load(text)["beds"][cal["bed"]]
    assert best.pop("contact") == {"mu_roll": points[path].values[points["rank"].values == 1][0]}
    assert best == cal["roughness"]["smooth"]
    assert "Nothing to be done" in snakemake(workdir, "-n", "calibrate_grid").output
