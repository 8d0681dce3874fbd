"""`snakemake sensitivity`: one job per point, kept out of `rule all`, a bad parameter path failing before any
job, and a tiny map end to end."""
from pathlib import Path

import pytest
import xarray as xr
import yaml

from conftest import copy_workflow, planned, read_config, snakemake, write_config

from incline.calibration import sensitivity as sensitivity_map

HERE = Path(__file__).parent


def test_dry_run_plans_the_map_and_rule_all_does_not(workflow_copy):
    config = read_config(workflow_copy)
    jobs = planned(workflow_copy, "sensitivity")
    points = {out for rule, out in jobs if rule == "sensitivity_point"}
    arms = sum(len(a) for a in sensitivity_map.parameters(config).values())
    assert len(points) == 1 + arms + len(config["sensitivity"].get("draws", []))
    assert "results/sensitivity/points/base.nc" in points and "results/sensitivity/points/holes__up.nc" in points
    assert {rule for rule, _ in jobs} == {"sensitivity_bed", "sensitivity_point", "sensitivity_gather",
                                          "code_stamp", "kernels"}
    assert not {rule for rule, _ in planned(workflow_copy)} & {"sensitivity_point", "sensitivity_gather",
                                                               "sensitivity_bed"}


def test_the_draws_plan_the_default_point_on_other_draws_of_the_bed(workflow_copy):
    """sensitivity.draws: one point per seed, each on a bed that differs from the base's in its seed alone."""
    config = read_config(workflow_copy)
    draws = config["sensitivity"]["draws"]
    assert len(draws) >= 4 and config["beds"]["sand"]["seed"] not in draws
    jobs = planned(workflow_copy, "sensitivity")
    points = {out for rule, out in jobs if rule == "sensitivity_point"}
    assert {f"results/sensitivity/points/draw__seed{s}.nc" for s in draws} <= points
    every = sensitivity_map.points(config)
    for seed in draws:
        overrides = dict(every[f"draw__seed{seed}"].overrides)
        assert overrides.pop("beds.sand.seed") == seed
        assert overrides == dict(every["base"].overrides)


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
    assert "draw__seed3" in jac["point"].values and jac.attrs["draws"] == 2
    assert {"draw_sd", "draw_sd_over_tolerance", "sampling_sd", "bed_sd"} <= set(jac.data_vars)
    assert (out / "heatmap.png").stat().st_size > 10_000
    text = (out / "summary.md").read_text()
    assert "## The spread over the bed's draws" in text
    assert "## Rows the reduced campaign set cannot cover" in text and "traces.*" in text
    assert "Nothing to be done" in snakemake(workdir, "-n", "sensitivity").output


def test_calibrate_plans_the_first_iteration_s_map_then_its_step_and_the_result(workflow_copy):
    """`snakemake -n calibrate`: iteration 0's map of the protocol's parameters (one point per arm), the
    verdict on its point and the step (checkpoints), and the result; later iterations wait on the
    checkpoints. None of it is in `rule all`."""
    config = read_config(workflow_copy)
    protocol = config["calibration"]["gauss_newton"]
    jobs = planned(workflow_copy, "calibrate")
    points = {out for rule, out in jobs if rule == "calibration_map_point"}
    specs = config["sensitivity"]["parameters"]
    sens = {name: specs[name] for name in protocol["parameters"]}
    arms = sum(len(a) for a in sensitivity_map.parameters({**config, "sensitivity": {**config["sensitivity"],
                                                                                  "parameters": sens}}).values())
    assert len(points) == 1 + arms + len(protocol["draws"])
    assert all(p.startswith("results/calibration/gauss_newton/iter0/points/") for p in points)
    assert ("calibration_check", "results/calibration/gauss_newton/iter0/check.yaml") in jobs
    assert ("calibration_step", "results/calibration/gauss_newton/iter0/step.yaml") in jobs
    assert ("calibration_result", "results/calibration/gauss_newton/result.yaml") in jobs
    assert not {rule for rule, _ in planned(workflow_copy)} & {"calibration_map_point", "calibration_step",
                                                               "calibration_check"}


@pytest.mark.slow
def test_tiny_calibration_iterates_to_a_result(tmp_path):
    """Two Gauss–Newton iterations on the tiny map: each iteration's map and step, the check of the last
    proposal, and a result that adopts the best simulated point; a rerun has nothing to do."""
    workdir = copy_workflow(tmp_path / "wf")
    config = yaml.safe_load((HERE / "tiny.yaml").read_text())
    config.update(yaml.safe_load((HERE / "tiny_sensitivity.yaml").read_text()))
    config.update(yaml.safe_load((HERE / "tiny_calibration.yaml").read_text()))
    protocol = yaml.safe_load((HERE / "tiny_gauss_newton.yaml").read_text())
    config["calibration"].update(protocol["calibration"])
    config["sensitivity"]["metrics"] = protocol["sensitivity"]["metrics"]
    write_config(workdir, config)
    snakemake(workdir, "--cores", "2", "calibrate")
    out = workdir / "results" / "calibration" / "gauss_newton"
    result = yaml.safe_load((out / "result.yaml").read_text())
    n = result["steps"]
    assert 1 <= n <= 2 and len(result["path"]) == n + 1
    for k in range(n):
        assert (out / f"iter{k}" / "step.yaml").exists() and (out / f"iter{k}" / "check.yaml").exists()
    assert (out / f"iter{n}" / "check.yaml").exists() and (out / "iter0" / "jacobian.nc").exists()
    if n == 2:   # the second step is taken from the first proposal's map if it was accepted, else from the start's
        step1 = yaml.safe_load((out / "iter1" / "step.yaml").read_text())
        check1 = yaml.safe_load((out / "iter1" / "check.yaml").read_text())
        assert step1["centre"] == (1 if check1["accepted"] else 0)
        assert step1["damping"] == (1.0 if check1["accepted"] else 0.5)
    losses = [v["loss_simulated"] for v in result["path"]]
    assert result["loss_adopted"] == min(losses)
    assert set(result["rows"]) == set(config["sensitivity"]["metrics"])
    assert "Nothing to be done" in snakemake(workdir, "-n", "calibrate").output
