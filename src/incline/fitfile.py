"""The fitting stage's file handling: cube → fit file, fit → Table I, fits → scorecard.

Public: fit_settings, fit_to_file, table1_to_files, scorecard_to_files.
"""
import json
import logging
import os
import tempfile
from pathlib import Path

import xarray as xr
import yaml

from incline import fit, provenance, scorecard, tables


def fit_settings(settings):
    """fit.fit_campaign's settings, in SI, from the config's `fit` slice."""
    L0 = settings.get("L0_mm", "auto")
    return {"L0": L0 if L0 == "auto" else L0 / 1000, "n_boot": settings["n_boot"], "seed": settings["seed"],
            "phenom_V_min": settings.get("phenom_V_min", "free")}


def write_text(path, text):
    """Write text atomically (temporary file in the same folder, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as handle:
        handle.write(text)
    os.replace(tmp, path)


def fit_to_file(cube_path, out_path, settings, log_path):
    logging.basicConfig(filename=log_path, filemode="w", level=logging.INFO, format="%(asctime)s %(message)s")
    cube = xr.load_dataset(cube_path)
    result = fit.fit_campaign(cube, fit_settings(settings))
    result.attrs.update(provenance.attrs(settings, campaign=cube.attrs.get("campaign", "")))
    provenance.write_netcdf(result, out_path)
    logging.info("fit %s: %s", cube.attrs.get("campaign", ""), dict(result.sizes))


def table1_to_files(fit_path, paper_path, out_paths):
    paper = yaml.safe_load(Path(paper_path).read_text())
    texts = tables.table1(xr.load_dataset(fit_path), paper["table1"]["rows"])
    for kind in ("csv", "md", "tex"):
        write_text(out_paths[kind], texts[kind])


def scorecard_to_files(fit_paths, trace_paths, paper_path, md_path, json_path, setup=None):
    paper = yaml.safe_load(Path(paper_path).read_text())
    fits = {fig: xr.load_dataset(path) for fig, path in fit_paths.items()}
    traces = [xr.load_dataset(path) for path in trace_paths]
    markdown, record = scorecard.build(fits, traces, paper, setup)
    write_text(md_path, markdown)
    write_text(json_path, json.dumps(record, indent=2, sort_keys=True, default=float) + "\n")
