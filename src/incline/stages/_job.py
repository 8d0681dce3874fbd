"""What every stage shares: its entry shape, plain arguments, and one log file per job.

Public: stage, the decorator that turns body(inputs, outputs, params, log) into a stage's run();
use_threads, numba's thread count; paths, a named input as a list of paths.
"""
import contextlib
import functools
import logging
import os
import sys
import time
from pathlib import Path

from incline.inputs import DamagedInput

FORMAT = "%(asctime)s %(name)s %(levelname)s: %(message)s"
LIBRARY = "incline"     # the root logger of every library module (they log to logging.getLogger(__name__))
WARNINGS = "py.warnings"


def stage(body):
    """Make body the stage's run(inputs, outputs, params, log).

    run takes the job's named files and params as mappings (or objects with items(), such as a rule's
    named lists) and its log file as a path (or a one-element list of it). body receives plain dicts
    (files as str or lists of str) and a logger; everything the library logs during the job, and any
    warning, goes to the log file, which is overwritten. A failure is logged with its traceback, then
    raised; except a damaged input (DamagedInput), a person's fault to mend, which is logged as its one
    line and ends the job's process with that line alone on stderr and exit status 1 (SystemExit: a
    stage's run is its job's whole script, and Python prints no traceback for it).
    threads: the job's cores (a rule's `threads`, snakemake.threads), or None for numba's default.
    """
    @functools.wraps(body)
    def run(inputs, outputs, params, log, threads=None):
        if threads is not None:
            use_threads(int(threads))
        inputs, outputs, params = _files(inputs), _files(outputs), dict(params.items())
        try:
            with _job_log(_log_path(log), body.__module__) as logger:
                logger.info("params %r", params)
                result = body(inputs, outputs, params, logger)
                logger.info("wrote %s", ", ".join(_flat(outputs.values())))
                return result
        except DamagedInput as error:
            raise SystemExit(str(error)) from None
    return run


def use_threads(threads):
    """Run numba's parallel loops (the batches' balls) on `threads` threads. numba starts one thread
    per CPU of the host whatever the job was given: two one-thread jobs on two cores ran four busy
    threads, and a one-core Slurm job on a 64-core node would run 64."""
    if "numba" in sys.modules:
        import numba

        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    else:
        os.environ["NUMBA_NUM_THREADS"] = str(threads)


def paths(value):
    """A named input as a list of paths, whether it holds one file or several."""
    return [value] if isinstance(value, str) else list(value)


def _files(named):
    return {key: str(value) if isinstance(value, (str, os.PathLike)) else [str(v) for v in value]
            for key, value in named.items()}


def _flat(values):
    return [v for value in values for v in ([value] if isinstance(value, str) else value)]


def _log_path(log):
    if isinstance(log, (str, os.PathLike)):
        return Path(log)
    paths = list(log)
    if len(paths) != 1:
        raise ValueError(f"a stage writes exactly one log file, got {paths!r}")
    return Path(paths[0])


@contextlib.contextmanager
def _job_log(path, name):
    path.parent.mkdir(parents=True, exist_ok=True)
    handler = logging.FileHandler(path, mode="w")
    handler.setFormatter(logging.Formatter(FORMAT))
    loggers = [logging.getLogger(LIBRARY), logging.getLogger(WARNINGS)]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
    logging.captureWarnings(True)
    log = logging.getLogger(name if name.startswith(f"{LIBRARY}.") else f"{LIBRARY}.stages.{name}")
    start = time.monotonic()
    try:
        yield log
        log.info("done in %.2f s", time.monotonic() - start)
    except DamagedInput as error:
        # a person's fault to mend, stated in one line: the traceback would only bury it
        log.info("failed after %.2f s on a damaged input", time.monotonic() - start)
        log.error("%s", error)
        raise
    except BaseException:
        log.exception("failed after %.2f s", time.monotonic() - start)
        raise
    finally:
        logging.captureWarnings(False)
        for logger, level in zip(loggers, levels, strict=True):
            logger.removeHandler(handler)
            logger.setLevel(level)
        handler.close()
