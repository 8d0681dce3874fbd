"""README, "When a job fails or a file is damaged": after `kill -9` of a running snakemake and its jobs, a
plain rerun stops on Snakemake's stale lock; after `snakemake --unlock` the rerun finishes with the same
scorecard bytes."""
import os
import signal
import subprocess
import time

import pytest

from conftest import SNAKEMAKE, snakemake

pytestmark = pytest.mark.slow


def test_kill_9_then_unlock_and_rerun_gives_the_same_scorecard(tree, tiny_finished):
    """Kill a run mid-way (a job started), then: the plain rerun refuses the locked folder, --unlock
    frees it, and the rerun rebuilds what was lost, to the finished tree's scorecard byte for byte."""
    for lost in ("scorecard.md", "figures/regime_map.png"):   # two jobs: the run is cheap, and killed mid-way
        (tree / "results" / lost).unlink()
    run = subprocess.Popen(SNAKEMAKE + ["--cores", "2"], cwd=tree, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, start_new_session=True)
    incomplete = tree / ".snakemake" / "incomplete"
    deadline = time.monotonic() + 120
    try:
        while not (incomplete.is_dir() and any(incomplete.iterdir())):   # a job has started
            assert run.poll() is None, "the run ended before it could be killed"
            assert time.monotonic() < deadline, "no job started within 120 s"
            time.sleep(0.05)
    finally:
        os.killpg(run.pid, signal.SIGKILL)   # snakemake and its jobs, as `kill -9` of the group
        run.wait()
    assert any((tree / ".snakemake" / "locks").iterdir())

    stale = snakemake(tree, "--cores", "2", check=False)
    assert stale.returncode != 0 and "cannot be locked" in stale.output, stale.output[-2000:]
    snakemake(tree, "--unlock")
    snakemake(tree, "--cores", "2")
    for name in ("scorecard.md", "scorecard.json"):
        assert (tree / "results" / name).read_bytes() == (tiny_finished / "results" / name).read_bytes(), name
