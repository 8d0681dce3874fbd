"""The calibration's candidate points, and how each one edits the config.

Public: Candidate, candidates, apply, get_path, parameter_paths, bed_id, bed_settings, check_candidate, check.
A dotted path names one config value (`beds.sand.contact.mu_roll`, `engines.dem3d.e_n`). A search of
`calibration.searches` is a factorial grid: every combination of its roughness variants (named
overrides of the calibration bed's geometry) and of its paths' value lists is a candidate. A
candidate's config is the pipeline's config with the roughness variant merged into the bed, then
each path set. Only the calibration bed and the dem3d engine may be edited: nothing else is simulated.
A candidate names the config section it belongs to (`stage`): the sensitivity stage's points are
candidates of its own section, with no roughness variant, run through the same functions.
"""
import copy
import itertools
import re
from dataclasses import dataclass

from incline import config as grid
from incline.provenance import config_hash

ENGINE = "dem3d"
_WORD = re.compile(r"^[A-Za-z0-9_]+$")


@dataclass(frozen=True)
class Candidate:
    name: str            # file stem of results/calibration/points/{name}.nc
    search: str          # the entry of calibration.searches it comes from
    roughness: str       # a key of calibration.roughness, or "" for the bed as configured
    overrides: tuple     # ((dotted path, value), ...) in the search's order
    stage: str = "calibration"   # the config section (bed, seed) it belongs to: calibration or sensitivity


def _text(value):
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (int, float)):
        return grid.fmt(value)
    return str(value)


def _short_names(paths):
    """Each path's last component, or the whole path (dots as '_') where two paths share it."""
    leaves = [p.rsplit(".", 1)[-1] for p in paths]
    return [leaf if leaves.count(leaf) == 1 else p.replace(".", "_") for p, leaf in zip(paths, leaves)]


def _search_candidates(name, search):
    paths = list(search["grid"])
    shorts = _short_names(paths)
    variants = search.get("roughness") or [""]
    out = []
    for variant in variants:
        for values in itertools.product(*(search["grid"][p] for p in paths)):
            label = [name] + ([variant] if variant else [])
            label += [f"{s}_{_text(v)}" for s, v in zip(shorts, values)]
            out.append(Candidate("__".join(label), name, variant, tuple(zip(paths, values))))
    return out


def candidates(config):
    """Every candidate of config["calibration"], search by search, in grid order."""
    searches = config["calibration"]["searches"]
    return [c for name, search in searches.items() for c in _search_candidates(name, search)]


def _walk(config, path, create):
    *parents, leaf = path.split(".")
    node = config
    for i, key in enumerate(parents):
        if not isinstance(node.get(key), dict):
            if not create or key in node:
                raise KeyError(".".join(parents[:i + 1]))
            node[key] = {}
        node = node[key]
    return node, leaf


def get_path(config, path, default=None):
    """The value at a dotted path, or default where the path does not exist."""
    try:
        node, leaf = _walk(config, path, create=False)
    except KeyError:
        return default
    return node.get(leaf, default)


def set_path(config, path, value):
    """Set the value at a dotted path, creating the mappings missing along it."""
    node, leaf = _walk(config, path, create=True)
    node[leaf] = value


def apply(config, candidate):
    """The candidate's config: a deep copy with its roughness variant and overrides applied.

    Mappings missing along a path (e.g. a bed without `contact:`) are created; a typo therefore makes
    a key the schema rejects, which check() reports before any job runs.
    """
    cal = config[candidate.stage]
    out = copy.deepcopy(config)
    if candidate.roughness:
        out["beds"][cal["bed"]].update(copy.deepcopy(cal["roughness"][candidate.roughness]))
    for path, value in candidate.overrides:
        set_path(out, path, value)
    return out


def parameter_paths(config):
    """Every dotted path some search sets, in order of first appearance."""
    paths = []
    for search in config["calibration"]["searches"].values():
        paths += [p for p in search["grid"] if p not in paths]
    return paths


def bed_id(config, candidate):
    """Name of the bed file a candidate runs on: its roughness label and a hash of the geometry, so that
    candidates with the same grains share one bed however their parameters are named."""
    label = candidate.roughness or config[candidate.stage]["bed"]
    return f"{label}_{config_hash(bed_settings(config, candidate))[:10]}"


def bed_settings(config, candidate):
    """The bed generator's settings (config units) for the candidate's grains."""
    return grid.bed_geometry(apply(config, candidate), config[candidate.stage]["bed"])


def _check_paths(cal, where, paths):
    bed = cal["bed"]
    for path in paths:
        if not (path.startswith(f"beds.{bed}.") or path.startswith(f"engines.{ENGINE}.")):
            raise grid.ConfigError(f"{where}.{path}: the calibration simulates only {ENGINE} on bed {bed!r}; "
                                   f"a searched path must start with 'beds.{bed}.' or 'engines.{ENGINE}.'")


def _check_values(where, values):
    for value in values:
        if isinstance(value, str) and not _WORD.match(value):
            raise grid.ConfigError(f"{where}: {value!r} is not a plain word (letters, digits, '_'), "
                                   "which a point's file name needs")
    if len({_text(v) for v in values}) != len(values):
        raise grid.ConfigError(f"{where}: two values are equal to six significant digits")


def _check_metrics(metrics):
    for name, metric in metrics.items():
        for key in ("theta_deg", "Xi_cm"):
            values = metric[key] if isinstance(metric[key], list) else [metric[key]]
            _check_values(f"calibration.metrics.{name}.{key}", values)


def _validation_message(error):
    cause = error if hasattr(error, "json_path") else error.__context__    # jsonschema's, or wrapped by snakemake
    if hasattr(cause, "json_path"):
        return f"{cause.json_path.replace('$.', '', 1)}: {cause.message}"
    return str(error)


def check_candidate(config, candidate, where, label, validate=None):
    """The candidate's config, or ConfigError where it is bad: where names the section entry its paths
    come from, label the point; the message names the key (via the schema's json path)."""
    try:
        edited = apply(config, candidate)
    except KeyError as error:
        raise grid.ConfigError(f"{where}: {error.args[0]!r} is a value, not a mapping a path can go through") from None
    try:
        grid.check(edited)
        if validate is not None:
            validate(edited)
    except Exception as error:  # the validator is the caller's: any failure is a bad candidate
        raise grid.ConfigError(f"{label}: {_validation_message(error)}") from None
    return edited


def check(config, validate=None):
    """Raise ConfigError, naming the key, for a calibration section no candidate can run with.

    validate: optional callable that checks a whole config against the schema (it raises on a bad
    one); every candidate's config is passed through it, so a searched value the schema forbids
    (e_n = 1.5, an unknown key from a typo in a path) fails here, before any job runs.
    A config without a `calibration` section passes.
    """
    cal = config.get("calibration")
    if cal is None:
        return config
    if cal["bed"] not in config["beds"]:
        raise grid.ConfigError(f"calibration.bed = {cal['bed']!r} is not a configured bed"
                               f" (have: {', '.join(config['beds'])})")
    for name, search in cal["searches"].items():
        where = f"calibration.searches.{name}"
        for variant in search.get("roughness", []):
            if variant not in cal.get("roughness", {}):
                raise grid.ConfigError(f"{where}.roughness: {variant!r} is not in calibration.roughness"
                                       f" (have: {', '.join(cal.get('roughness', {})) or 'none'})")
        _check_paths(cal, f"{where}.grid", search["grid"])
        for path, values in search["grid"].items():
            _check_values(f"{where}.grid.{path}", values)
    _check_metrics(cal["metrics"])
    seen = {}
    for candidate in candidates(config):
        if candidate.name in seen:
            raise grid.ConfigError(f"calibration.searches.{candidate.search}: point {candidate.name!r} is also "
                                   f"a point of calibration.searches.{seen[candidate.name]}")
        seen[candidate.name] = candidate.search
        check_candidate(config, candidate, f"calibration.searches.{candidate.search}.grid",
                        f"calibration point {candidate.name} (calibration.searches.{candidate.search})", validate)
    return config
