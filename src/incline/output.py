"""Every file the pipeline writes appears whole or not at all: written to a temporary file in the
target folder, then renamed onto the target (a rename within one folder is atomic on POSIX).

Public: atomic, write_text, write_netcdf.
A job killed midway leaves only a hidden temporary file, which no rule ever reads.
"""
import contextlib
import os
import tempfile
from pathlib import Path


@contextlib.contextmanager
def atomic(path):
    """A temporary path beside `path`: renamed onto it when the block succeeds, removed when it fails."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


def write_text(path, text):
    with atomic(path) as tmp:
        Path(tmp).write_text(text)


def write_netcdf(ds, path, encoding=None):
    """Write ds as netCDF4: numeric variables zlib-compressed, float coordinates without _FillValue.

    encoding: extra per-variable netCDF encoding (e.g. a _FillValue), merged over those defaults.
    """
    merged = {name: {"zlib": True, "complevel": 4} for name in ds.data_vars if ds[name].dtype.kind in "fiub"}
    merged.update({name: {"_FillValue": None} for name in ds.coords if ds[name].dtype.kind == "f"})
    for name, extra in (encoding or {}).items():
        merged.setdefault(name, {}).update(extra)
    with atomic(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=merged)
