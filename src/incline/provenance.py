"""Provenance attributes shared by every stage's output.

Public: config_hash, git_commit, cpu_model, attrs.
"""
import functools
import hashlib
import json
import platform
import subprocess
from importlib import metadata
from pathlib import Path

PACKAGES = ("incline", "numpy", "numba", "scipy", "xarray", "netCDF4")


def config_hash(config_slice):
    """SHA-256 of the config slice a job used, written as sorted JSON."""
    return hashlib.sha256(json.dumps(config_slice, sort_keys=True, default=float).encode()).hexdigest()


def git_commit():
    """HEAD of the checkout holding this package, or 'unknown' outside a git checkout."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=10, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"


@functools.cache
def cpu_model():
    """The CPU's model name as the kernel reports it (/proc/cpuinfo), else what platform knows."""
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def attrs(config_slice, **extra):
    """The provenance attrs of an output file: config hash, git commit, CPU model, versions, CF convention.

    The data do not depend on the CPU (tests/physics/test_portable_bytes.py); the model is recorded so
    that a difference between two files can be traced to its machine all the same."""
    result = {"Conventions": "CF-1.11", "config_hash": config_hash(config_slice), "git_commit": git_commit(),
              "cpu_model": cpu_model()}
    for package in PACKAGES:
        try:
            result[f"version_{package}"] = metadata.version(package)
        except metadata.PackageNotFoundError:
            result[f"version_{package}"] = "unknown"
    result.update(extra)
    return result

