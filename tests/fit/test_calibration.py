"""The calibration's library: candidates from dotted-path grids, the metrics on records with known answers,
the loss with a missing metric, and the best point as a config fragment."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from incline import config as grid
from incline import fit
from incline.calibration import candidates as cands
from incline.calibration import metrics, stage

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


@pytest.fixture
def config():
    return copy.deepcopy(DEFAULT)


def test_grid_is_the_product_of_roughness_and_values(config):
    """Each search gives |roughness| × Π |values| candidates, in grid order, with distinct names."""
    cal = config["calibration"]
    expected = sum(len(s.get("roughness", [""])) * math.prod(len(v) for v in s["grid"].values())
                   for s in cal["searches"].values())
    points = cands.candidates(config)
    assert len(points) == expected == len({p.name for p in points})
    first = points[0]
    search, spec = next(iter(cal["searches"].items()))
    assert first.search == search and first.roughness == spec["roughness"][0]
    assert dict(first.overrides) == {path: values[0] for path, values in spec["grid"].items()}
    leaves = "__".join(f"{path.rsplit('.', 1)[1]}_{values[0]}" for path, values in spec["grid"].items())
    assert first.name == f"{search}__{spec['roughness'][0]}__{leaves}"


def test_apply_sets_dotted_paths_and_roughness_on_a_copy(config):
    point = next(p for p in cands.candidates(config) if p.roughness == "paper")
    before = copy.deepcopy(config)
    edited = cands.apply(config, point)
    assert config == before                          # the pipeline's config is untouched
    sand = edited["beds"]["sand"]
    assert (sand["r_min_mm"], sand["r_max_mm"], sand["height_jitter_mm"]) == (0.20, 0.25, 0.0)
    assert sand["contact"] == {k.rsplit(".", 1)[1]: v for k, v in point.overrides}   # created on the way
    settings = grid.engine_settings(edited, "dem3d", "sand")
    assert settings["mu_roll"] == dict(point.overrides)["beds.sand.contact.mu_roll"]
    assert cands.get_path(edited, "beds.sand.contact.e_n") == dict(point.overrides)["beds.sand.contact.e_n"]
    assert cands.get_path(edited, "beds.md.contact.e_n") is None


def test_short_names_fall_back_to_the_path_when_leaves_collide(config):
    config["calibration"]["searches"] = {"s": {"grid": {"engines.dem3d.e_n": [0.5], "beds.sand.contact.e_n": [0.4]}}}
    (point,) = cands.candidates(config)
    assert point.name == "s__engines_dem3d_e_n_0.5__beds_sand_contact_e_n_0.4"


def test_bed_files_are_shared_by_geometry_not_by_contact(config):
    """Candidates that differ only in contact properties run on one bed; a roughness variant gets its own."""
    points = cands.candidates(config)
    ids = {cands.bed_id(config, p) for p in points}
    assert len(ids) == len({p.roughness for p in points}) == len(config["calibration"]["roughness"])
    wave1 = [p for p in points if p.roughness == "wave1"]
    assert len({cands.bed_id(config, p) for p in wave1}) == 1
    assert cands.bed_settings(config, wave1[0])["r_max_mm"] == 0.325
    assert "contact" not in cands.bed_settings(config, wave1[0])


@pytest.mark.parametrize("edit, key", [
    (lambda c: c["calibration"]["searches"]["ball_lever"]["grid"].update({"beds.md.mu": [0.2]}),
     "calibration.searches.ball_lever.grid.beds.md.mu"),
    (lambda c: c["calibration"]["searches"]["ball_lever"]["grid"].update({"fit.n_boot": [3]}),
     "calibration.searches.ball_lever.grid.fit.n_boot"),
    (lambda c: c["calibration"]["searches"]["ball_lever"].update(roughness=["wave9"]),
     "calibration.searches.ball_lever.roughness"),
    (lambda c: c["calibration"].update(bed="gravel"), "calibration.bed"),
    (lambda c: c["calibration"]["searches"]["ball_lever"]["grid"].update({"beds.sand.contact.roll_lever": ["a b"]}),
     "calibration.searches.ball_lever.grid.beds.sand.contact.roll_lever"),
    (lambda c: c["calibration"]["searches"]["ball_lever"]["grid"].update({"beds.sand.r_min_mm.x": [1]}),
     "calibration.searches.ball_lever.grid"),
    (lambda c: c["calibration"]["roughness"]["paper"].update(r_min_mm=0.3),   # r_min > r_max in the variant
     "calibration point ball_lever__paper__"),
])
def test_bad_calibration_names_the_key(config, edit, key):
    edit(config)
    with pytest.raises(grid.ConfigError) as error:
        cands.check(config)
    assert key in str(error.value)


def test_every_candidate_goes_through_the_validator(config):
    """A searched value the schema forbids fails in check(), naming the point and the key."""
    seen = []

    def validate(c):
        seen.append(c["beds"]["sand"]["contact"]["mu_roll"])
        if c["beds"]["sand"]["contact"]["mu_roll"] > 0.9:
            raise ValueError("beds.sand.contact.mu_roll: 0.96 is greater than the maximum of 0.9")

    with pytest.raises(grid.ConfigError, match=r"calibration point reduced_lever__paper__roll_lever_reduced__"
                                               r"mu_roll_0\.96__e_n_0\.6 .*maximum of 0\.9"):
        cands.check(config, validate)
    assert len(seen) == len(cands.candidates(config))


def test_config_without_calibration_passes(config):
    del config["calibration"]
    assert cands.check(config) is config


# --- metrics on synthetic statistics with known answers -------------------------------------------------

def test_theta_AB_is_where_L_star_diverges():
    """L* = A/(2.6° − θ) exactly at four angles, in any order, with an angle above (no L*): θ_AB = 2.6°,
    the measure of the scorecard (fit.divergence_angle)."""
    theta = np.array([2.25, 1.5, 2.0, 1.75, 3.0])
    L = np.where(theta < 2.6, 0.02 / (2.6 - theta), np.nan)
    m = metrics.theta_AB(theta, L, 0.9 * L, 1.1 * L)
    assert m.value == pytest.approx(2.6, abs=1e-9) and m.reason == ""
    assert m.value == pytest.approx(fit.divergence_angle(theta, L, 0.9 * L, 1.1 * L).theta_AB, abs=0)


def test_theta_AB_without_a_divergence_is_missing_with_the_reason():
    flat = metrics.theta_AB([2, 2.5, 3], [0.05, 0.04, 0.03], [np.nan] * 3, [np.nan] * 3)
    few = metrics.theta_AB([2, 2.5, 3], [0.05, np.nan, np.nan], [np.nan] * 3, [np.nan] * 3)
    assert np.isnan(flat.value) and "does not fall" in flat.reason
    assert np.isnan(few.value) and "fewer than 3" in few.reason


def test_K_from_two_known_mean_distances():
    """L̃ = j + V²/2K at two speeds gives back K = (V₂² − V₁²)/2(L̃₂ − L̃₁) exactly."""
    K, j = 0.5, 0.02
    V = np.array([0.15, 0.28])
    L = j + V**2 / (2 * K)
    m = metrics.K(V, L, [np.nan, np.nan], [1.0, 1.0], 0.9)
    assert m.value == pytest.approx(K, rel=1e-12)
    m = metrics.K(V, L, [1e-3, 1e-3], [1.0, 1.0], 0.9)
    assert m.value == pytest.approx(K, rel=1e-12) and m.ci[0] < K < m.ci[1]


def test_K_leaves_out_run_ups_with_escaped_balls_and_needs_two():
    V = np.array([0.1, 0.2, 0.3])
    L = 0.01 + V**2 / (2 * 0.4)
    assert metrics.K(V, L, [np.nan] * 3, [1.0, 1.0, 0.5], 0.9).value == pytest.approx(0.4, rel=1e-12)
    missing = metrics.K(V, L, [np.nan] * 3, [1.0, 0.5, 0.5], 0.9)
    assert np.isnan(missing.value) and "fewer than two" in missing.reason
    falling = metrics.K(V, L[::-1], [np.nan] * 3, [1.0] * 3, 0.9)
    assert np.isnan(falling.value) and "does not grow" in falling.reason


def test_theta_T_is_the_zero_of_the_linear_branch():
    """α = b − a′ sin θ exactly (no high branch in range): θ_T = arcsin(b/a′)."""
    theta = np.array([3, 3.5, 4, 4.5])
    a_prime, theta_T = 3000.0, 4.6
    alpha = a_prime * (np.sin(np.radians(theta_T)) - np.sin(np.radians(theta)))
    m = metrics.theta_T(theta, alpha, alpha * 0.05, D=0.002)
    assert m.value == pytest.approx(theta_T, abs=1e-9)


def test_loss_counts_a_fixed_penalty_per_missing_metric():
    targets = DEFAULT["calibration"]["metrics"]
    total, terms, n_missing = metrics.loss({"theta_T": 4.9, "theta_AB": math.nan, "K": 0.75}, targets, 100.0)
    assert terms["theta_T"] == pytest.approx(1.0) and terms["K"] == pytest.approx(1.0)
    assert np.isnan(terms["theta_AB"]) and n_missing == 1 and total == pytest.approx(102.0)


def test_rank_puts_points_missing_a_metric_last():
    """However large a complete point's loss, a point that fails a metric ranks below it."""
    assert metrics.rank([500.0, 100.0, 3.0, 2.0], [0, 1, 0, 2]) == [2, 0, 1, 3]


# --- the point file and the best fragment ----------------------------------------------------------------

def test_conditions_shared_by_two_metrics_run_once_with_the_larger_count():
    metric = {"theta_AB": {"D_mm": 10.3, "theta_deg": [1.5, 2, 2.5], "Xi_cm": 4.5, "n_balls": 24},
              "K": {"D_mm": 10.3, "theta_deg": 2, "Xi_cm": [4.5, 16.5], "n_balls": 32}}
    plan = stage.conditions(metric)
    assert plan[("10.3", "2", "4.5")] == 32 and plan[("10.3", "1.5", "4.5")] == 24
    assert len(plan) == 3 + 2 - 1


def test_point_params_hold_every_searched_path(config):
    points = cands.candidates(config)
    params = stage.point_params(config, points[-1])
    assert set(params["parameters"]) == set(cands.parameter_paths(config))
    assert params["settings"]["roll_lever"] == "reduced" and params["roughness"] == "paper"
    assert params["bed_settings"]["r_min_mm"] == 0.20


def _points(losses, n_missing):
    ds = xr.Dataset(coords={"point": [f"p{i}" for i in range(len(losses))]})
    ds["loss"] = ("point", losses)
    ds["n_missing"] = ("point", n_missing)
    ds["theta_T"] = ("point", [4.5] * len(losses), {"units": "degree"})
    ds["roughness_overrides"] = ("point", ['{"r_min_mm": 0.2, "r_max_mm": 0.25}'] * len(losses))
    ds["overrides"] = ("point", [f'[["beds.sand.contact.mu_roll", {0.03 + 0.01 * i}], ["engines.dem3d.e_n", 0.6]]'
                                 for i in range(len(losses))])
    order = metrics.rank(losses, n_missing)
    ds["rank"] = ("point", [order.index(i) + 1 for i in range(len(losses))])
    return ds


def test_best_fragment_is_a_config_fragment_named_by_the_run():
    text = stage.best_fragment(_points([3.0, 1.0, 0.5], [0, 0, 1]), "sand",
                               {"date": "2026-01-01 00:00 UTC", "config_hash": "ab" * 32, "git_commit": "cd" * 20})
    assert text.startswith("# Calibration run 2026-01-01 00:00 UTC: config hash abababababababab, git commit "
                           "cdcdcdcdcdcd")
    assert "best point p1 of 3: loss 1" in text
    fragment = yaml.safe_load(text)
    assert fragment == {"beds": {"sand": {"r_min_mm": 0.2, "r_max_mm": 0.25, "contact": {"mu_roll": 0.04}}},
                        "engines": {"dem3d": {"e_n": 0.6}}}
