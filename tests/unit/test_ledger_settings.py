"""Which batches keep the energy ledger: every ball at the points of a `ledger: true` campaign, and the
engine's sample (`engines.dem3d.ledger_every`) everywhere else; neither is physics for the traces."""
from pathlib import Path

import yaml

from incline import config as grid

DEFAULT = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())


def test_ledger_points_are_the_points_of_the_campaigns_that_ask():
    """Only energy_ledger asks (`ledger: true`): its points, Fig. 8's at three run-ups, and no other."""
    points = grid.ledger_points(DEFAULT)
    assert points == {("dem3d", "sand", *point) for point in grid.campaign_points(DEFAULT, "energy_ledger")}
    assert ("dem3d", "sand", "2", "2", "0.5") in points and ("dem3d", "sand", "2", "2", "1") not in points


def test_the_sample_is_a_batch_setting_of_dem3d_only():
    assert grid.ledger_every(DEFAULT, "dem3d") == 4 and grid.ledger_every(DEFAULT, "bds2d") == 0
    assert "ledger_every" not in grid.engine_settings(DEFAULT, "dem3d", "sand")
