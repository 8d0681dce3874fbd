"""The sensitivity map's library: the steps each parameter takes, the checks that name the key, and the
paired (common-random-number) estimator, which recovers a linear model's Jacobian exactly."""
import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from incline import config as grid
from incline.calibration import check, sensitivity, stage

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
PAPER = yaml.safe_load((ROOT / "config" / "paper_values.yaml").read_text())


@pytest.fixture
def config():
    return copy.deepcopy(DEFAULT)


def test_steps_about_the_default_point(config):
    """relative, log and paired absolute steps; a default at its bound gives a one-sided parameter."""
    p = sensitivity.parameters(config)
    e_n = config["beds"]["sand"]["contact"]["e_n"]
    assert dict(p["e_n"]["up"].values)["beds.sand.contact.e_n"] == pytest.approx(e_n * 1.2)
    assert dict(p["e_n"]["down"].values)["beds.sand.contact.e_n"] == pytest.approx(e_n * 0.8)
    assert dict(p["roll_stiffness"]["down"].values)["beds.sand.contact.roll_stiffness"] == pytest.approx(1 / 3)
    t_c = config["engines"]["dem3d"]["t_c_s"]
    assert dict(p["t_c_s"]["down"].values)["beds.sand.contact.t_c_s"] == pytest.approx(t_c / 2)
    up = dict(p["radius_spread"]["up"].values)
    mean = 0.5 * (config["beds"]["sand"]["r_min_mm"] + config["beds"]["sand"]["r_max_mm"])
    assert 0.5 * (up["beds.sand.r_min_mm"] + up["beds.sand.r_max_mm"]) == pytest.approx(mean)
    assert up["beds.sand.r_max_mm"] - up["beds.sand.r_min_mm"] > 0.05
    # an arm is dropped exactly where it would leave the parameter's bounds (holes and jitter ≥ 0)
    jitter = config["beds"]["sand"]["height_jitter_mm"]
    assert set(p["height_jitter"]) == ({"up"} if jitter < 0.05 else {"down", "up"})
    holes = config["beds"]["sand"].get("holes_per_cm2", 0.0)
    assert holes < 2.0 and set(p["holes"]) == {"up"}             # below one step: the down arm leaves bounds
    assert dict(p["holes"]["up"].values) == pytest.approx({"beds.sand.holes_per_cm2": holes + 2.0,
                                                           "beds.sand.hole_radius_mm": 0.8})


def test_an_integer_setting_steps_to_integers_and_a_fractional_step_fails_the_schema(config):
    """A bed's seed as a parameter (config/realisations.yaml): its arms are other draws of the bed, ints the
    bed generator accepts; a step that lands between integers is a float the schema's integer rule rejects
    before any job. A float setting written as an integer (jitter 0) still steps to floats."""
    import jsonschema

    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    config["beds"]["sand"].update(seed=1, height_jitter_mm=0)
    config["sensitivity"]["parameters"] = {
        "seed": {"paths": ["beds.sand.seed"], "kind": "absolute", "step": 1, "bounds": [0, None]},
        "height_jitter": {"paths": ["beds.sand.height_jitter_mm"], "kind": "absolute", "step": 0.05,
                          "bounds": [0, None]}}
    p = sensitivity.parameters(config)
    seeds = [dict(p["seed"][arm].values)["beds.sand.seed"] for arm in ("down", "up")]
    assert seeds == [0, 2] and all(type(s) is int for s in seeds)
    assert dict(p["height_jitter"]["up"].values)["beds.sand.height_jitter_mm"] == pytest.approx(0.05)
    sensitivity.check(config, lambda c: jsonschema.validate(c, schema))
    config["sensitivity"]["parameters"]["seed"].update(kind="relative", step=0.5)   # seed 1 -> 0.5, 1.5
    with pytest.raises(grid.ConfigError, match=r"sensitivity point seed__down .*0\.5 is not of type 'integer'"):
        sensitivity.check(config, lambda c: jsonschema.validate(c, schema))


def test_points_are_candidates_seeded_on_the_condition(config):
    """The base point fills unset stepped paths with their defaults; every point runs the same conditions
    with the same seed, so the balls are common random numbers."""
    points = sensitivity.points(config)
    assert list(points)[0] == "base" and "holes__down" not in points and "holes__up" in points
    base = dict(points["base"].overrides)
    assert base["beds.sand.contact.roll_stiffness"] == 1.0
    assert "beds.sand.contact.e_n" not in base and "beds.sand.holes_per_cm2" not in base   # the config sets them
    params = [sensitivity.point_params(config, c) for c in points.values()]
    assert len({p["seed"] for p in params}) == 1
    assert len({tuple(stage.conditions(p["metrics"])) for p in params}) == 1
    assert params[0]["settings"]["roll_stiffness"] == 1.0


@pytest.mark.parametrize("edit, key", [
    (lambda s: s["parameters"]["e_n"]["paths"].__setitem__(0, "beds.sand.contact.e_nn"), "e_nn"),
    (lambda s: s["parameters"].__setitem__("x", {"paths": ["campaigns.histograms.n_balls"], "kind": "absolute",
                                                  "step": 1}), "sensitivity.parameters.x.paths"),
    (lambda s: s["parameters"]["e_n"].__setitem__("step", 5.0), "e_n"),
    (lambda s: s["parameters"]["roll_stiffness"].__setitem__("step", 0.5),
     "sensitivity.parameters.roll_stiffness.step"),
    (lambda s: s["parameters"]["roll_stiffness"].pop("default"), "sensitivity.parameters.roll_stiffness"),
    (lambda s: s.__setitem__("bed", "nope"), "sensitivity.bed"),
])
def test_bad_sensitivity_names_the_key(config, edit, key):
    edit(config["sensitivity"])
    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    import jsonschema

    def validate(c):
        jsonschema.validate(c, schema)

    with pytest.raises(grid.ConfigError, match=key.replace(".", r"\.")):
        check(config, validate)


def _linear_model(n_balls=40, n_rows=3, seed=1):
    """Rows are means over balls of y = J x + e_ball: the ball noise e is the same at every point (CRN)."""
    rng = np.random.default_rng(seed)
    J = rng.normal(size=(n_rows, 2))
    noise = {"c": rng.normal(size=(n_balls, n_rows))}
    x0 = np.array([1.0, 2.0])
    h = np.array([0.1, 0.5])
    xs = {"base": x0, "a__up": x0 + [h[0], 0], "a__down": x0 - [h[0], 0], "b__up": x0 + [0, h[1]]}

    def measure(point, resample):
        e = noise["c"] if resample is None else noise["c"][resample["c"]]
        return J @ xs[point] + e.mean(axis=0)

    arms = {"a": {"up": "a__up", "down": "a__down"}, "b": {"up": "b__up", "down": None}}
    return J, h, measure, arms, {"c": n_balls}


def test_paired_estimator_recovers_a_linear_jacobian_exactly():
    """With the noise common to every arm, the changes per step are exactly J h, and so is every replicate:
    the CIs collapse onto it. A one-sided parameter's change is its forward difference."""
    J, h, measure, arms, sizes = _linear_model()
    est = sensitivity.paired_differences(measure, arms, sizes, n_resample=50, seed=3)
    expected = J * h
    np.testing.assert_allclose(est["central"], expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(est["up"][:, 0], expected[:, 0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(est["down"][:, 0], -expected[:, 0], rtol=1e-12, atol=1e-12)
    assert np.all(np.isnan(est["down"][:, 1]))
    for bound in (0, 1):
        np.testing.assert_allclose(est["central_ci"][..., bound], expected, rtol=1e-10, atol=1e-12)


def test_unpaired_noise_would_not_cancel():
    """The same model with independent draws per arm: the estimator's replicates then scatter (its CI
    has width), which is what CRN removes."""
    J, h, _, arms, sizes = _linear_model()
    rng = np.random.default_rng(5)
    own = {p: rng.normal(size=(40, 3)) for p in ("base", "a__up", "a__down", "b__up")}
    xs = {"base": np.array([1.0, 2.0])}
    xs.update({"a__up": xs["base"] + [h[0], 0], "a__down": xs["base"] - [h[0], 0], "b__up": xs["base"] + [0, h[1]]})

    def measure(point, resample):
        e = own[point] if resample is None else own[point][resample["c"]]
        return J @ xs[point] + e.mean(axis=0)

    est = sensitivity.paired_differences(measure, arms, sizes, n_resample=50, seed=3)
    assert np.all(est["central_ci"][..., 1] - est["central_ci"][..., 0] > 1e-3)


def test_reference_values_are_the_scorecards():
    metrics = DEFAULT["sensitivity"]["metrics"]
    paper, tol, ok = sensitivity.reference("table1.K.D2", metrics["table1.K.D2"], PAPER)
    assert (paper, tol) == (4.9, pytest.approx(0.3 * 4.9)) and ok(4.0) and not ok(3.0)
    paper, tol, ok = sensitivity.reference("fig05.theta_T.Xi0.3", metrics["fig05.theta_T.Xi0.3"], PAPER)
    assert paper == 4.4 and tol == 0.5
    paper, tol, ok = sensitivity.reference("fig01.peak.theta3.5", metrics["fig01.peak.theta3.5"], PAPER)
    assert ok(1.9) and not ok(4.2)
    _, _, ok = sensitivity.reference("fig04.moving.D10.3.theta2.75", metrics["fig04.moving.D10.3.theta2.75"], PAPER)
    assert ok(0.0) and not ok(0.5)


def test_row_values_from_balls_in_scorecard_units():
    """K from two run-ups of fully trapped balls with known mean distances; α in cm⁻¹ on the same path."""
    metric_config = {"table1.K.D2": {"kind": "K", "D_mm": 2, "theta_deg": 2, "Xi_cm": [4.5, 16.5], "n_balls": 4}}
    V = {"4.5": 0.15, "16.5": 0.28}
    L = {"4.5": 0.02, "16.5": 0.05}
    balls = {("2", "2", x): (np.array([L[x] - 0.001, L[x], L[x], L[x] + 0.001]), np.zeros(4, np.int8), V[x])
             for x in ("4.5", "16.5")}
    (K,) = sensitivity.row_values(balls, metric_config, "auto")
    assert K == pytest.approx((0.28**2 - 0.15**2) / (2 * 0.03))


def test_base_sd_is_the_standard_error_of_the_base_point():
    """The base point's rows are a constant plus the mean of n balls' noise: over 400 ball resamples their SD
    is the bootstrap's standard error of that mean, the balls' SD (ddof 0) over sqrt(n), within 10%."""
    J, h, measure, arms, sizes = _linear_model()
    est = sensitivity.paired_differences(measure, arms, sizes, n_resample=400, seed=3)
    n = sizes["c"]
    balls = np.stack([measure("base", {"c": np.full(n, i)}) for i in range(n)])   # row values of ball i alone
    np.testing.assert_allclose(est["base_sd"], balls.std(axis=0) / np.sqrt(n), rtol=0.1)
