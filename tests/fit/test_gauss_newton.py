"""The calibration's Gauss–Newton step on a map of a known linear model."""
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from incline.calibration import gauss_newton


def fake_map(J, f0, rows, parameters):
    J = np.asarray(J, dtype=float)
    return xr.Dataset({"change_central": (("row", "parameter"), J),
                       "change_up": (("row", "parameter"), J),
                       "change_down": (("row", "parameter"), -J),
                       "default_value": ("row", np.asarray(f0, dtype=float))},
                      coords={"row": rows, "parameter": parameters})


def test_recovers_the_step_of_a_linear_model():
    """Targets that a step Δ* reaches exactly: the step is Δ* (1e-10) and the predicted loss 0."""
    rng = np.random.default_rng(3)
    rows, parameters = [f"r{i}" for i in range(5)], ["a", "b", "c"]
    J, f0 = rng.normal(size=(5, 3)), rng.normal(size=5) + 5
    truth = np.array([0.7, -1.2, 0.3])
    ds = fake_map(J, f0, rows, parameters)
    sigma = rng.uniform(0.5, 2, 5)
    targets = {r: {"target": f0[i] + J[i] @ truth, "sigma": sigma[i]} for i, r in enumerate(rows)}
    out = gauss_newton.step(ds, targets, parameters, {})
    np.testing.assert_allclose(out["delta"], truth, atol=1e-10)
    assert out["loss_predicted"] == pytest.approx(0.0, abs=1e-18)
    np.testing.assert_allclose([out["predicted"][r] for r in rows], [targets[r]["target"] for r in rows])
    # the covariance is (Jᵀ W J)⁻¹ with W = 1/σ²
    A = J / sigma[:, None]
    np.testing.assert_allclose(out["covariance"], np.linalg.inv(A.T @ A), rtol=1e-10)


def test_the_spread_over_draws_widens_the_parameters_and_the_bands():
    """One parameter, one target with J = 2, σ = 0.5: the targets' variance of the step is (σ/J)² = 1/16;
    a spread of 0.3 over draws adds (0.3/J)² = 0.0225, and a validation row's band adds its own spread."""
    ds = fake_map([[2.0], [1.0]], [1.0, 0.0], ["t", "v"], ["a"])
    targets = {"t": {"target": 2.0, "sigma": 0.5}}
    plain = gauss_newton.step(ds, targets, ["a"], {})
    spread = gauss_newton.step(ds, targets, ["a"], {}, draw_sd={"t": 0.3, "v": 0.4})
    assert plain["covariance"][0, 0] == pytest.approx(1 / 16, rel=1e-12)
    assert spread["covariance_targets"][0, 0] == pytest.approx(1 / 16, rel=1e-12)
    assert spread["covariance"][0, 0] == pytest.approx(1 / 16 + 0.0225, rel=1e-12)
    np.testing.assert_allclose(spread["delta"], plain["delta"])          # the step itself is the targets'
    assert spread["band"]["v"] == pytest.approx(np.sqrt(1 / 16 + 0.0225 + 0.16), rel=1e-12)


def test_map_config_runs_the_draws_in_the_first_map_only():
    config = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
    draws = config["calibration"]["gauss_newton"]["draws"]
    assert gauss_newton.map_config(config, {}, 0)["sensitivity"]["draws"] == draws
    assert "draws" not in gauss_newton.map_config(config, {}, 1)["sensitivity"]


def test_bounds_and_log_rows():
    """A bound the unbounded optimum violates is active at the solution; a log row fits ln f."""
    rows, parameters = ["k", "t"], ["a", "b"]
    J, f0 = [[0.5, 0.0], [0.0, 1.0]], [1.0, 2.0]
    ds = fake_map(J, f0, rows, parameters)
    targets = {"k": {"target": np.e, "sigma": np.e, "log": True}, "t": {"target": -1.0, "sigma": 1.0}}
    out = gauss_newton.step(ds, targets, parameters, {"b": (0.0, None)})
    assert out["delta"][1] == pytest.approx(0.0, abs=1e-12)        # wants -3, bounded at 0
    assert out["delta"][0] == pytest.approx(2.0, rel=1e-10)         # ln f0 + J/f0 Δ = 1: Δ = 1/0.5


def test_a_target_the_map_could_not_measure_is_refused():
    ds = fake_map([[np.nan]], [1.0], ["r"], ["a"])
    ds["change_up"][:] = np.nan
    ds["change_down"][:] = np.nan
    with pytest.raises(ValueError, match="no change"):
        gauss_newton.step(ds, {"r": {"target": 2.0, "sigma": 1.0}}, ["a"], {})


def test_parameter_values_follow_each_kind():
    spec = {"m": {"paths": ["x"], "kind": "relative", "step": 0.5, "x0": {"x": 0.04}},
            "s": {"paths": ["lo", "hi"], "signs": [-1, 1], "kind": "absolute", "step": 0.02,
                  "x0": {"lo": 0.2, "hi": 0.25}},
            "h": {"paths": ["n"], "kind": "absolute", "step": 2, "x0": {"n": 0.0}, "set": {"r": 0.8}}}
    out = gauss_newton.parameter_values(spec, ["m", "s", "h"], [1.0, 0.5, 0.25])
    assert out == pytest.approx({"x": 0.06, "lo": 0.19, "hi": 0.26, "n": 0.5, "r": 0.8})


def test_the_stage_writes_the_step_its_config_values_and_a_config_fragment(tmp_path):
    """calibration_step on a map file: the step's config values follow each parameter's kind from the map's
    default point, and the fragment sets them as nested config."""
    import json

    import yaml

    from incline.stages import calibration_step

    rows, parameters = ["t", "k"], ["mu_roll", "holes"]
    ds = fake_map([[1.0, 0.0], [0.0, 0.5]], [4.0, 1.0], rows, parameters)
    ds["paper"] = ("row", [4.5, 1.25])
    ds["tolerance"] = ("row", [0.5, 0.3])
    ds["default_setting"] = ("parameter", [json.dumps({"beds.sand.contact.mu_roll": 0.04}),
                                           json.dumps({"beds.sand.holes_per_cm2": 0.0})])
    ds.to_netcdf(tmp_path / "jacobian.nc")
    specs = {"mu_roll": {"paths": ["beds.sand.contact.mu_roll"], "kind": "relative", "step": 0.125},
             "holes": {"paths": ["beds.sand.holes_per_cm2"], "kind": "absolute", "step": 2,
                       "set": {"beds.sand.hole_radius_mm": 0.8}}}
    protocol = {"targets": {"t": {"target": 4.5, "sigma": 0.5}, "k": {"target": 1.25, "sigma": 0.3}},
                "parameters": {"mu_roll": [-2, 2], "holes": [0, 3]}}
    out = tmp_path / "step.yaml"
    (tmp_path / "check.yaml").write_text(yaml.safe_dump({"centre": 0, "damping": 1.0}))
    calibration_step.run({"jacobian": str(tmp_path / "jacobian.nc"), "check": str(tmp_path / "check.yaml")},
                         {"step": str(out)},
                         {"protocol": protocol, "parameters": specs, "iteration": 0}, tmp_path / "log")
    step = yaml.safe_load(out.read_text())
    assert step["step_in_map_steps"]["mu_roll"]["delta"] == pytest.approx(0.5)
    assert step["step_in_map_steps"]["holes"]["delta"] == pytest.approx(0.5)
    assert step["values"] == pytest.approx({"beds.sand.contact.mu_roll": 0.0425, "beds.sand.holes_per_cm2": 1.0,
                                            "beds.sand.hole_radius_mm": 0.8})
    sand = step["config_fragment"]["beds"]["sand"]
    assert sand["contact"]["mu_roll"] == pytest.approx(0.0425)
    assert (sand["holes_per_cm2"], sand["hole_radius_mm"]) == pytest.approx((1.0, 0.8))
    assert step["loss_predicted"] == pytest.approx(0.0, abs=1e-18)
    assert step["loss_at_point"] == pytest.approx((0.5 / 0.5) ** 2 + (0.25 / 0.3) ** 2)
    assert step["at"] == {"beds.sand.contact.mu_roll": 0.04, "beds.sand.holes_per_cm2": 0.0}
    # Δ = (0.5, 0.5) steps against σ = (0.5, 0.6): within 1σ in both, so nothing left to resolve
    assert step["converged"] is True and step["iteration"] == 0
    # σ in config units: the step's σ (map steps) times the step size of each kind
    sd = step["step_in_map_steps"]
    assert step["sigma_values"]["beds.sand.contact.mu_roll"] == pytest.approx(sd["mu_roll"]["sigma"] * 0.125 * 0.04)
    assert step["sigma_values"]["beds.sand.holes_per_cm2"] == pytest.approx(sd["holes"]["sigma"] * 2)


def test_step_bounds_narrow_the_trust_region_to_each_path_s_own_bounds():
    """holes ≥ 0 at 0.794 per cm² (step 2) allows −0.397 steps; a path stepped with sign −1 turns a
    lower bound into an upper one; a relative step's bound is x0 (1 + h d)."""
    specs = {"holes": {"paths": ["n"], "kind": "absolute", "step": 2, "x0": {"n": 0.794}, "bounds": [0, None]},
             "spread": {"paths": ["lo", "hi"], "signs": [-1, 1], "kind": "absolute", "step": 0.02,
                        "x0": {"lo": 0.19, "hi": 0.26}, "bounds": [0.15, None]},
             "mu": {"paths": ["m"], "kind": "relative", "step": 0.125, "x0": {"m": 0.04}, "bounds": [0.03, 0.045]},
             "t": {"paths": ["t"], "kind": "log", "step": 2, "x0": {"t": 1.0}, "bounds": [0, 4]}}
    trust = {"holes": [-3, 3], "spread": [None, 3], "mu": [-2, 2], "t": [-5, 5]}
    out = gauss_newton.step_bounds(trust, specs, list(specs))
    assert out["holes"] == pytest.approx((-0.397, 3.0))
    assert out["spread"] == pytest.approx((-5.5, 2.0))   # r_min 0.19 − 0.02 d, r_max 0.26 + 0.02 d ≥ 0.15
    assert out["mu"] == pytest.approx((-2.0, 1.0))
    assert out["t"] == pytest.approx((-5.0, 2.0))               # a log path's bound 0 is never reached


def test_loss_scores_log_rows_on_ln_and_charges_a_missing_target():
    targets = {"k": {"target": 0.5, "sigma": 1.5, "log": True}, "t": {"target": 4.6, "sigma": 0.3}}
    r = gauss_newton.residuals({"k": 0.75, "t": 4.0}, targets)
    assert r == pytest.approx({"k": 1.0, "t": -2.0})
    assert gauss_newton.loss({"k": 0.75, "t": 4.0}, targets, 100) == pytest.approx(5.0)
    assert gauss_newton.loss({"k": None}, targets, 100) == pytest.approx(200.0)


def test_converged_when_the_step_gains_little_or_stays_within_its_sigma():
    """Judged on the full step, whatever the damping."""
    base = {"loss_before": 10.0, "delta_full": np.array([1.0, 0.1]), "covariance": np.diag([0.25, 0.25]),
            "delta": np.array([0.01, 0.001]), "loss_predicted": 9.9}
    assert not gauss_newton.converged({**base, "loss_predicted_full": 2.0}, 1.0)
    assert gauss_newton.converged({**base, "loss_predicted_full": 9.5}, 1.0)
    assert gauss_newton.converged({**base, "loss_predicted_full": 2.0, "delta_full": np.array([0.4, -0.5])}, 1.0)


def test_map_config_moves_the_point_and_cuts_the_map_to_the_protocol():
    config = {"beds": {"sand": {"holes_per_cm2": 0.0}},
              "calibration": {"gauss_newton": {"targets": {"a": {}}, "band_rows": ["b", "a"],
                                               "parameters": {"holes": [0, 1]}}},
              "sensitivity": {"parameters": {"holes": {"paths": ["beds.sand.holes_per_cm2"]}, "e_n": {}},
                              "metrics": {"a": 1, "b": 2, "c": 3}, "not_covered": {"x": "y"}}}
    out = gauss_newton.map_config(config, {"beds.sand.holes_per_cm2": 0.8})
    assert out["beds"]["sand"]["holes_per_cm2"] == 0.8 and config["beds"]["sand"]["holes_per_cm2"] == 0.0
    assert list(out["sensitivity"]["parameters"]) == ["holes"]
    assert out["sensitivity"]["metrics"] == {"a": 1, "b": 2} and out["sensitivity"]["not_covered"] == {}


def test_map_config_raises_the_named_rows_ball_counts_and_never_lowers_one():
    config = {"calibration": {"gauss_newton": {"targets": {"a": {}}, "band_rows": ["b"], "parameters": {},
                                               "n_balls": {"a": 128, "b": 32}}},
              "sensitivity": {"parameters": {}, "metrics": {"a": {"n_balls": 64}, "b": {"n_balls": 64}}}}
    out = gauss_newton.map_config(config)["sensitivity"]["metrics"]
    assert out["a"]["n_balls"] == 128 and out["b"]["n_balls"] == 64
    assert config["sensitivity"]["metrics"]["a"]["n_balls"] == 64


def test_a_protocol_row_the_map_does_not_have_names_its_key():
    from incline.config import ConfigError

    config = {"calibration": {"gauss_newton": {"targets": {"fig99.x": {}}, "parameters": {}}},
              "sensitivity": {"parameters": {}, "metrics": {"fig02.theta_T.D2": {}}}}
    with pytest.raises(ConfigError, match=r"calibration.gauss_newton.targets: 'fig99.x'"):
        gauss_newton.check(config)
    config["calibration"]["gauss_newton"] = {"targets": {}, "parameters": {"mu_rol": [-1, 1]}}
    with pytest.raises(ConfigError, match=r"calibration.gauss_newton.parameters: 'mu_rol'"):
        gauss_newton.check(config)
    config["calibration"]["gauss_newton"] = {"targets": {}, "parameters": {}, "n_balls": {"fig02.theta_T.D2": 128}}
    with pytest.raises(ConfigError, match=r"calibration.gauss_newton.n_balls: 'fig02.theta_T.D2'"):
        gauss_newton.check(config)


def test_damping_scales_the_bounded_step_and_its_prediction():
    rows, parameters = ["t"], ["a"]
    ds = fake_map([[1.0]], [4.0], rows, parameters)
    targets = {"t": {"target": 5.0, "sigma": 0.5}}
    out = gauss_newton.step(ds, targets, parameters, {}, damping=0.5)
    assert out["delta"][0] == pytest.approx(0.5) and out["delta_full"][0] == pytest.approx(1.0)
    assert out["loss_predicted"] == pytest.approx(1.0) and out["loss_predicted_full"] == pytest.approx(0.0, abs=1e-18)


def test_judge_accepts_a_lower_loss_and_halves_the_damping_on_each_rejection():
    start = gauss_newton.judge(0, 3.5)
    assert (start["centre"], start["centre_loss"], start["damping"]) == (0, 3.5, 1.0)
    worse = gauss_newton.judge(1, 13.5, start)
    assert (worse["accepted"], worse["centre"], worse["centre_loss"], worse["damping"]) == (False, 0, 3.5, 0.5)
    worse = gauss_newton.judge(2, 4.0, worse)
    assert (worse["centre"], worse["damping"]) == (0, 0.25)
    better = gauss_newton.judge(3, 2.0, worse)
    assert (better["accepted"], better["centre"], better["centre_loss"], better["damping"]) == (True, 3, 2.0, 1.0)


def test_the_result_adopts_the_last_centre(tmp_path):
    """Start (loss 9), a rejected proposal (12), its halved step accepted (2): the adopted point is
    iteration 2's, the point of step 1, with the σ and bands of the step taken from it."""
    from incline.stages import calibration_result

    targets = {"t": {"target": 4.6, "sigma": 0.3}}
    verdict = gauss_newton.judge(0, 9.0)
    checks = [verdict]
    for k, loss in ((1, 12.0), (2, 2.0)):
        verdict = gauss_newton.judge(k, loss, verdict)
        checks.append(verdict)
    steps = []
    for k, (centre, at, values) in enumerate([(0, 0.0, 2.0), (0, 0.0, 1.0)]):
        steps.append({"iteration": k, "centre": centre, "damping": checks[k]["damping"], "at": {"x": at},
                      "loss_at_point": 9.0, "loss_predicted": 0.1, "converged": k == 1, "values": {"x": values},
                      "sigma_values": {"x": 0.2 / (k + 1)},
                      "predicted": {"t": {"value": 4.6, "band": 0.1, "paper": 4.6, "tolerance": 0.5}}})
    for c, rows in zip(checks, ({"t": 5.5}, {"t": 5.64}, {"t": 5.02}), strict=True):
        c["rows"] = rows
    files = {}
    for name, docs in (("step", steps), ("check", checks)):
        files[name] = []
        for k, doc in enumerate(docs):
            files[name].append(str(tmp_path / f"{name}{k}.yaml"))
            Path(files[name][-1]).write_text(yaml.safe_dump(doc))
    out = tmp_path / "result.yaml"
    calibration_result.run({"steps": files["step"], "checks": files["check"]}, {"result": str(out)},
                           {"protocol": {"targets": targets}}, tmp_path / "log")
    result = yaml.safe_load(out.read_text())
    assert [v["loss_simulated"] for v in result["path"]] == [9.0, 12.0, 2.0]
    assert [v["accepted"] for v in result["path"]] == [True, False, True]
    assert result["adopted_iteration"] == 2 and result["adopted"] == {"x": 1.0} and result["loss_adopted"] == 2.0
    assert result["converged"] is True and result["steps"] == 2
    assert result["rows"]["t"]["simulated"] == pytest.approx(5.02) and result["rows"]["t"]["role"] == "calibration"
