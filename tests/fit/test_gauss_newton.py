"""The calibration's Gauss–Newton step on a map of a known linear model."""
import numpy as np
import pytest
import xarray as xr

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


def test_the_stage_writes_the_step_its_config_values_and_an_overlay(tmp_path):
    """calibration_step on a map file: the step's config values follow each parameter's kind from the map's
    default point, and the overlay sets them as nested config."""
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
    calibration_step.run({"jacobian": str(tmp_path / "jacobian.nc")}, {"step": str(out)},
                         {"protocol": protocol, "parameters": specs}, tmp_path / "log")
    step = yaml.safe_load(out.read_text())
    assert step["step_in_map_steps"]["mu_roll"]["delta"] == pytest.approx(0.5)
    assert step["step_in_map_steps"]["holes"]["delta"] == pytest.approx(0.5)
    assert step["values"] == pytest.approx({"beds.sand.contact.mu_roll": 0.0425, "beds.sand.holes_per_cm2": 1.0,
                                            "beds.sand.hole_radius_mm": 0.8})
    sand = step["overlay"]["beds"]["sand"]
    assert sand["contact"]["mu_roll"] == pytest.approx(0.0425)
    assert (sand["holes_per_cm2"], sand["hole_radius_mm"]) == pytest.approx((1.0, 0.8))
    assert step["overlay"]["sensitivity"]["output_dir"] == "results/calibration/proposal"
    assert step["loss_predicted"] == pytest.approx(0.0, abs=1e-18)
