"""Provenance attributes and atomic netCDF output shared by every stage.

Public: config_hash, attrs, write_netcdf.
"""
import hashlib
import json
import os
import subprocess
import tempfile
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


def attrs(config_slice, **extra):
    """The provenance attrs of an output file: config hash, git commit, versions, CF convention."""
    result = {"Conventions": "CF-1.11", "config_hash": config_hash(config_slice), "git_commit": git_commit()}
    for package in PACKAGES:
        try:
            result[f"version_{package}"] = metadata.version(package)
        except metadata.PackageNotFoundError:
            result[f"version_{package}"] = "unknown"
    result.update(extra)
    return result


def write_netcdf(ds, path, encoding=None):
    """Write ds compressed, atomically: a temporary file in the target folder, then rename.

    encoding: extra per-variable netCDF encoding (e.g. a _FillValue), merged over the defaults.

    A job killed midway leaves only the temporary file, which no rule ever reads.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    merged = {name: {"zlib": True, "complevel": 4} for name in ds.data_vars
              if ds[name].dtype.kind in "fiub"}
    merged.update({name: {"_FillValue": None} for name in ds.coords if ds[name].dtype.kind == "f"})
    for name, extra in (encoding or {}).items():
        merged.setdefault(name, {}).update(extra)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=merged)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
