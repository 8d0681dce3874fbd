"""The experiment's surface: the beds that stand for it are wider than its barrier of 20 balls, and every
ball of a batch starts on its own part of the whole width (paper Sec. II; docs/physics.md)."""
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import stats

from incline import beds, config, constants, dem3d

ROOT = Path(__file__).resolve().parents[2]


def test_default_beds_are_wider_than_the_experiments_barrier():
    """Every dem3d campaign and trace of the default config runs on a bed wider than 20 of its largest
    ball side by side (the barrier holds twenty, not touching), and the sand and md beds say so."""
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    assert constants.BARRIER_BALLS == 20
    for name in ("sand", "md"):
        assert cfg["beds"][name]["barrier_balls"] == constants.BARRIER_BALLS
    checked = set()
    for section in ("campaigns", "traces"):
        for entry in cfg[section].values():
            if entry["engine"] != "dem3d":
                continue
            D = max(entry["D_mm"]) if isinstance(entry["D_mm"], list) else entry["D_mm"]
            assert 10 * cfg["beds"][entry["bed"]]["width_cm"] > constants.BARRIER_BALLS * D
            checked.add(entry["bed"])
    assert checked == {"sand", "md"}


def test_a_bed_narrower_than_the_barrier_is_refused_naming_its_width():
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["beds"]["sand"]["width_cm"] = 20          # 20 balls of 10.3 mm need more than 20.6 cm
    with pytest.raises(config.ConfigError, match=r"beds\.sand\.width_cm = 20 is narrower than the experiment"):
        config.check(cfg)


def test_balls_are_launched_uniformly_across_the_whole_width():
    """The lateral launch positions of a batch are uniform on [0, width): KS p > 0.001 for 400 balls, and
    they reach both edges (none of them a fixed lane)."""
    bed = beds.generate(0.012, 0.02, 0.20e-3, 0.25e-3, 0.8, seed=3)
    ds = dem3d.run_batch(bed, 2e-3, 3.0, 0.05, 400, 21, dem3d.Params(t_max=1e-3))
    y = ds["y_start"].values / bed.attrs["width"]
    assert stats.kstest(y, "uniform").pvalue > 1e-3
    assert y.min() < 0.01 and y.max() > 0.99 and np.all((y >= 0) & (y < 1))
