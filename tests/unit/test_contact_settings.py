"""Per-bed contact properties: a bed's `contact` overrides the engine's settings for balls on that bed only."""
import pytest

from incline import config as grid
from incline import engines


def configured(**sand_contact):
    return {
        "beds": {"sand": {"length_cm": 50, "contact": sand_contact}, "md": {"length_cm": 50}},
        "engines": {"dem3d": {"e_n": 0.6, "mu": 0.13, "mu_roll": 0.0, "batch_size": 50}},
    }


def test_bed_contact_overrides_the_engine_on_that_bed_only():
    config = configured(mu_roll=0.04, e_n=0.3)
    sand = grid.engine_settings(config, "dem3d", "sand")
    md = grid.engine_settings(config, "dem3d", "md")
    assert (sand["mu_roll"], sand["e_n"], sand["mu"]) == (0.04, 0.3, 0.13)
    assert (md["mu_roll"], md["e_n"], md["mu"]) == (0.0, 0.6, 0.13)
    assert "batch_size" not in sand


def test_bed_geometry_leaves_the_contact_out():
    """A contact edit must not regenerate the bed: the bed rule sees only its geometry."""
    assert "contact" not in grid.bed_geometry(configured(mu_roll=0.04), "sand")


def test_engine_params_take_the_rolling_fields():
    settings = {"e_n": 0.6, "mu": 0.13, "t_c_s": 5e-5, "dt_per_t_c": 0.02, "v_stop_cm_s": 0.1, "t_rest_s": 0.1,
                "t_max_s": 20, "contact_law": "linear", "clip_normal_force": False}
    assert engines.params("dem3d", settings).mu_roll == 0.0
    p = engines.params("dem3d", settings | {"mu_roll": 0.04, "roll_lever": "reduced"})
    assert (p.mu_roll, p.roll_lever) == (0.04, "reduced")


def test_a_contact_key_the_engine_lacks_is_a_config_error():
    """bds2d has no rolling resistance: a bed it runs on may not set mu_roll."""
    import copy
    from pathlib import Path

    import yaml

    config = copy.deepcopy(yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text()))
    bed = next(c["bed"] for c in config["campaigns"].values() if c["engine"] == "bds2d")
    config["beds"][bed]["contact"] = {"mu_roll": 0.04}
    with pytest.raises(grid.ConfigError, match=rf"beds\.{bed}\.contact\.mu_roll"):
        grid.check(config)
