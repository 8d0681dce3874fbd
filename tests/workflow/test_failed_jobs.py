"""A failed job never costs good results, and a file rewritten with the same bytes reruns nothing.

The mechanisms (README, "When a job fails"): a bed's file is named by a hash of its config entry, so
a bed job failing on an edit writes and deletes another file than the good bed's; and the profiles
let Snakemake compare checksums of inputs up to 256 MB, so a newer input with the recorded content
does not count as changed.
"""
import copy

import pytest
import xarray as xr

from incline.config import bed_file

from conftest import planned, read_config, snakemake, write_config

pytestmark = pytest.mark.slow


def test_a_failing_bed_edit_then_the_good_config_plans_nothing(tree):
    good = read_config(tree)
    bad = copy.deepcopy(good)
    # A sparse base layer has too few pockets for this second layer: only the bed job can find that out.
    bad["beds"]["sand"].update(fraction=0.3, second_layer_fraction=0.3)
    write_config(tree, bad)
    result = snakemake(tree, "--cores", "2", check=False)
    assert result.returncode != 0
    assert "more than this bed's pockets hold" in result.output, result.output[-3000:]
    write_config(tree, good)
    assert planned(tree) == set()


def test_a_bed_rebuilt_with_the_same_bytes_reruns_none_of_its_consumers(tree):
    bed = bed_file(read_config(tree), "sand")
    before = (tree / bed).read_bytes()
    assert planned(tree, "--force", bed) == {("bed", bed)}
    snakemake(tree, "--cores", "1", "--force", bed)
    assert (tree / bed).read_bytes() == before   # same config and seed: the same file, byte for byte
    assert planned(tree) == set()
    # What does it: checksums. Below the bed's size (as Snakemake's 1 MB default is below a default bed's)
    # the newer bed counts as changed and replans everything on it.
    assert "simulate" in {rule for rule, _ in planned(tree, "--max-checksum-file-size", "1KB")}


def test_a_bed_edit_reruns_everything_on_that_bed(tree):
    config = read_config(tree)
    config["beds"]["sand"]["seed"] += 1
    write_config(tree, config)
    jobs = planned(tree)
    assert ("bed", bed_file(config, "sand")) in jobs
    assert {"bed_figure", "simulate", "cube", "fit"} <= {rule for rule, _ in jobs}
    assert not any("/md/" in out or "bed_md" in out for _, out in jobs)   # the other bed's work stays
