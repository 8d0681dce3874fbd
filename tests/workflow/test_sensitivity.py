"""`snakemake sensitivity`: one job per point, kept out of `rule all`, a bad parameter path failing before any
job, and a tiny map end to end."""
from pathlib import Path

import pytest
import xarray as xr
import yaml

from conftest import copy_workflow, planned, read_config, snakemake, write_config

HERE = Path(__file__).parent


def test_dry_run_plans_the_map_and_rule_all_does_not(workflow_copy):
    config = read_config(workflow_copy)
    jobs = planned(workflow_copy, "sensitivity")
    points = {out for rule, out in jobs if rule == "sensitivity_point"}
    arms = sum(2 - ("bounds" in p) for p in config["sensitivity"]["parameters"].values())
    assert len(points) == 1 + arms
    assert "results/sensitivity/points/base.nc" in points and "results/sensitivity/points/holes__up.nc" in points
    assert {rule for rule, _ in jobs} == {"sensitivity_bed", "sensitivity_point", "sensitivity_gather",
                                          "code_stamp"}
    assert not {rule for rule, _ in planned(workflow_copy)} & {"sensitivity_point", "sensitivity_gather",
                                                               "sensitivity_bed"}


def test_an_unknown_parameter_path_fails_before_any_job(workflow_copy):
    config = read_config(workflow_copy)
    config["sensitivity"]["parameters"]["mu_roll"].update(paths=["beds.sand.contact.mu_rol"], default=0.04)
    write_config(workflow_copy, config)
    result = snakemake(workflow_copy, "-n", check=False)
    assert result.returncode != 0
    assert "sensitivity point mu_roll__" in result.output and "mu_rol" in result.output
    assert not (workflow_copy / "results").exists()


@pytest.mark.slow
def test_tiny_sensitivity_end_to_end(tmp_path):
    """Two parameters (one one-sided), a few balls: jacobian.nc, heatmap.png, summary.md; a rerun has nothing to do."""
    workdir = copy_workflow(tmp_path / "wf")
    config = yaml.safe_load((HERE / "tiny.yaml").read_text())
    config.update(yaml.safe_load((HERE / "tiny_sensitivity.yaml").read_text()))
    write_config(workdir, config)
    snakemake(workdir, "--cores", "2", "sensitivity")
    out = workdir / "results" / "sensitivity"
    jac = xr.load_dataset(out / "jacobian.nc")
    assert list(jac["parameter"].values) == list(config["sensitivity"]["parameters"])
    assert list(jac["row"].values) == list(config["sensitivity"]["metrics"])
    assert list(jac["one_sided"].values) == ["", "up"]
    for name in ("change_up", "change_down", "change_central", "change_central_ci", "paper", "tolerance",
                 "passes_at_default", "central_over_tolerance", "ci_spans_zero"):
        assert name in jac, name
    assert jac.attrs["Conventions"].startswith("CF") and jac.attrs["git_commit"]
    assert (out / "heatmap.png").stat().st_size > 10_000
    text = (out / "summary.md").read_text()
    assert "## Rows the reduced campaign set cannot cover" in text and "traces.*" in text
    assert "Nothing to be done" in snakemake(workdir, "-n", "sensitivity").output


def test_the_gauss_newton_calibration_plans_the_map_then_its_step(workflow_copy):
    """`snakemake -n calibrate_gauss_newton`: the map's jobs, then the one step that reads its Jacobian."""
    jobs = planned(workflow_copy, "calibrate_gauss_newton")
    assert ("calibrate_gauss_newton", "results/calibration/gauss_newton.yaml") in jobs
    assert ("sensitivity_gather", "results/sensitivity/jacobian.nc") in jobs
