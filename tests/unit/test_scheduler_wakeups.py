"""workflow/rules/scheduler.smk keeps one scheduler wake-up pending at a time, on a daemon thread.

Snakemake 9.27 arms a new 1-s re-scheduling timer at the end of every pass that leaves jobs waiting, so
after N finished jobs N timer chains run side by side (benchmarks/README.md, "Snakemake's own process").
"""
import re
import runpy
import threading
from pathlib import Path
from types import SimpleNamespace

from snakemake.scheduling.job_scheduler import JobScheduler

RULE_FILE = Path(__file__).resolve().parents[2] / "workflow" / "rules" / "scheduler.smk"
DELAY_S = 0.2


def patched(monkeypatch):
    """Run the rule file as the Snakefile does; the class gets its original method back after the test."""
    monkeypatch.setattr(JobScheduler, "_schedule_reevalutation", JobScheduler._schedule_reevalutation)
    return runpy.run_path(str(RULE_FILE))["single_pending_reevaluation"]


def pending_timers():
    return [t for t in threading.enumerate() if isinstance(t, threading.Timer) and t.is_alive()]


def test_the_snakefile_includes_it_before_any_other_rule_file():
    includes = re.findall(r'^include: "(.+)"$', (RULE_FILE.parents[2] / "Snakefile").read_text(), re.M)
    assert includes[0] == "workflow/rules/scheduler.smk"


def test_the_pinned_snakemake_takes_the_patch(monkeypatch):
    wake_up = patched(monkeypatch)
    assert JobScheduler._schedule_reevalutation is wake_up


def test_many_requests_arm_one_daemon_timer_that_wakes_once(monkeypatch):
    wake_up = patched(monkeypatch)
    scheduler = SimpleNamespace(_open_jobs=threading.Semaphore(0))
    before = set(pending_timers())
    for _ in range(50):
        wake_up(scheduler, DELAY_S)
    armed = [t for t in pending_timers() if t not in before]
    assert len(armed) == 1
    assert armed[0].daemon
    assert scheduler._open_jobs.acquire(timeout=10 * DELAY_S)
    assert not scheduler._open_jobs.acquire(timeout=3 * DELAY_S)


def test_a_request_after_the_wake_up_arms_the_next_one(monkeypatch):
    wake_up = patched(monkeypatch)
    scheduler = SimpleNamespace(_open_jobs=threading.Semaphore(0))
    wake_up(scheduler, DELAY_S)
    assert scheduler._open_jobs.acquire(timeout=10 * DELAY_S)
    wake_up(scheduler, DELAY_S)
    assert scheduler._open_jobs.acquire(timeout=10 * DELAY_S)
