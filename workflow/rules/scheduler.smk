# One pending scheduler wake-up at a time: a workaround for Snakemake 9.27's job-rate-limit timers.
#
# With a job rate limit (`--max-jobs-per-timespan`, on by default at 100/1s), every scheduling pass that
# leaves jobs waiting ends by arming a `threading.Timer` that starts another pass one timespan later, and
# so does the pass each finished job triggers. Each such timer re-arms itself at the end of its own pass,
# so after N finished jobs N chains run side by side, N passes a second, for as long as jobs wait. In the
# paper run that kept Snakemake's own process at 20-26% of a core (599 CPU-s; benchmarks/README.md). The
# timers are also non-daemon threads, so a longer timespan makes every run wait for its last one at exit.
#
# One pending wake-up does the timer's job: a pass looks at every ready job, so a second timer due at the
# same time only repeats it. The rate limit itself is untouched. Where the method is gone (a later
# Snakemake), nothing is patched; tests/unit/test_scheduler_wakeups.py fails under the pinned version if
# the patch stops applying.
import threading

from snakemake.scheduling import job_scheduler

SCHEDULER_WAKEUP_LOCK = threading.Lock()


def single_pending_reevaluation(scheduler, delay):
    """Arm a daemon timer that wakes `scheduler` after `delay` s, unless one is already pending."""
    with SCHEDULER_WAKEUP_LOCK:
        if getattr(scheduler, "_wakeup_pending", False):
            return
        scheduler._wakeup_pending = True

    def wake():
        with SCHEDULER_WAKEUP_LOCK:
            scheduler._wakeup_pending = False
        scheduler._open_jobs.release()

    timer = threading.Timer(delay, wake)
    timer.daemon = True
    timer.start()


if hasattr(job_scheduler.JobScheduler, "_schedule_reevalutation"):
    job_scheduler.JobScheduler._schedule_reevalutation = single_pending_reevaluation
