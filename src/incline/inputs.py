"""Reading a file that another job of the pipeline wrote: one that cannot be read fails in one line.

Public: DamagedInput, load_netcdf.
The line names the file, says what is wrong with it and gives the command that rebuilds it, so a
person can act on it without reading an HDF5 traceback.
"""
import os

import xarray as xr


class DamagedInput(RuntimeError):
    """An input file that exists but is not what its producing job writes."""


def rebuild_command(path):
    """The command that regenerates `path` alone (its other consumers, given the same bytes, stay done)."""
    return f"snakemake --cores 2 --force {path}"


def load_netcdf(path, kind, variables=()):
    """The netCDF4 file at `path`, fully read (closed on return), holding at least `variables`.

    kind names the file for a person ("bed", "batch"). A missing file raises FileNotFoundError
    (Snakemake reports those itself); a truncated, overwritten or foreign one raises DamagedInput.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no {kind} file at {path!r}")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except (OSError, ValueError, RuntimeError, KeyError) as error:
        detail = getattr(error, "strerror", None) or str(error).replace(repr(path), "").strip(": ")
        raise DamagedInput(_line(path, kind, f"is not a readable netCDF4 file ({detail}): truncated or"
                                 " overwritten")) from None
    missing = [name for name in variables if name not in ds.variables]
    if missing:
        raise DamagedInput(_line(path, kind, f"lacks the variable(s) {', '.join(missing)}, which every"
                                 f" {kind} file holds"))
    return ds


def _line(path, kind, what):
    return f"{kind} file {path} {what}; rebuild it with `{rebuild_command(path)}`, then run the workflow again"
