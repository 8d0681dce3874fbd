"""The pipeline's config, read as plain dicts: checks the schema cannot express, and the grid.

Public: ConfigError, check, fmt, campaign_points, trace_points, batch_size, batch_count, bed_geometry,
engine_settings.
Points are tuples of canonical strings (D in mm, θ in degrees, X_i in cm), exactly as they appear
in result paths, so the Snakemake rules and the library agree on every file name.
"""
import math

from incline.launch import runup_from_speed

# the contact properties a bed may set for each engine (beds.<name>.contact)
ENGINE_CONTACT_KEYS = {"dem3d": ("e_n", "mu", "mu_roll", "roll_lever"), "bds2d": ("e_n", "mu")}


class ConfigError(ValueError):
    """A config value the pipeline cannot run with; the message names the key."""


def fmt(value):
    """Canonical text of a grid value in paper units: six significant digits, no trailing zeros."""
    text = format(float(value), ".6g")
    if "e" in text or "inf" in text or "nan" in text:
        raise ConfigError(f"grid value {value!r} cannot be written as a plain decimal")
    return text


def check(config):
    """Raise ConfigError for the first cross-reference or range the schema cannot check."""
    for name, bed in config["beds"].items():
        if bed["r_min_mm"] > bed["r_max_mm"]:
            raise ConfigError(f"beds.{name}: r_min_mm = {bed['r_min_mm']} exceeds r_max_mm = {bed['r_max_mm']}"
                              " (need r_min_mm <= r_max_mm)")
        if bed["width_cm"] * 10 < 4 * bed["r_max_mm"]:
            raise ConfigError(f"beds.{name}.width_cm = {bed['width_cm']} is narrower than two grains")
    for section in ("campaigns", "traces"):
        for name, entry in config[section].items():
            unknown = sorted(set(config["beds"].get(entry["bed"], {}).get("contact", {}))
                             - set(ENGINE_CONTACT_KEYS.get(entry["engine"], ())))
            if unknown:
                raise ConfigError(f"beds.{entry['bed']}.contact.{unknown[0]} is not a contact property of "
                                  f"{entry['engine']} (used by {section}.{name}); it has: "
                                  f"{', '.join(ENGINE_CONTACT_KEYS.get(entry['engine'], ()))}")
            if entry["engine"] not in config["engines"]:
                raise ConfigError(f"{section}.{name}.engine = {entry['engine']!r} is not a configured engine"
                                  f" (have: {', '.join(config['engines'])})")
            if entry["bed"] not in config["beds"]:
                raise ConfigError(f"{section}.{name}.bed = {entry['bed']!r} is not a configured bed"
                                  f" (have: {', '.join(config['beds'])})")
    for name, entry in config["campaigns"].items():
        if "V_i_cm_s" in entry and config["engines"][entry["engine"]].get("g_m_s2", 9.81) <= 0:
            raise ConfigError(f"campaigns.{name}.V_i_cm_s needs gravity to set a run-up: "
                              f"engines.{entry['engine']}.g_m_s2 must be > 0")
        for key, values in entry.items():
            if isinstance(values, list) and len({fmt(v) for v in values}) != len(values):
                raise ConfigError(f"campaigns.{name}.{key}: two values are equal to six significant digits")
    for figure, options in config["figures"].items():
        for key, section in (("campaign", "campaigns"), ("traces", "traces")):
            if key in options and options[key] not in config[section]:
                raise ConfigError(f"figures.{figure}.{key} = {options[key]!r} is not in {section}"
                                  f" (have: {', '.join(config[section]) or 'none'})")
        if not ({"campaign", "traces"} & set(options)):
            raise ConfigError(f"figures.{figure}: needs a 'campaign' or 'traces' key")
    return config


def runups_cm(campaign, theta_deg, g):
    """The campaign's X_i values (cm) at one θ: given directly, or from V_i by V_i² = (10/7) g X_i sin θ."""
    if "Xi_cm" in campaign:
        return [fmt(x) for x in campaign["Xi_cm"]]
    return [fmt(100 * runup_from_speed(v / 100, theta_deg, g)) for v in campaign["V_i_cm_s"]]


def campaign_points(config, name):
    """Every (D, theta, Xi) of a campaign as canonical strings, in grid order."""
    campaign = config["campaigns"][name]
    g = config["engines"][campaign["engine"]].get("g_m_s2", 9.81)
    return [(fmt(D), fmt(theta), Xi)
            for D in campaign["D_mm"]
            for theta in campaign["theta_deg"]
            for Xi in runups_cm(campaign, theta, g)]


def batch_size(config, engine):
    """Balls per batch file of an engine: its own `batch_size` (a cheap engine wants big batches, so the
    number of jobs stays small), else the global one."""
    return config["engines"][engine].get("batch_size", config["batch_size"])


def bed_geometry(config, name):
    """A bed's generator settings: its config slice without its contact properties, so that a contact
    edit reruns the simulations on the bed but not the bed itself."""
    return {key: value for key, value in config["beds"][name].items() if key != "contact"}


def engine_settings(config, engine, bed=None):
    """An engine's physics settings for balls on `bed`: its config slice without the batch size, with
    the bed's own contact properties (`beds.<bed>.contact`) overriding the engine's: the glued sand and
    the MD's plane of 1 mm grains are different materials."""
    settings = {key: value for key, value in config["engines"][engine].items() if key != "batch_size"}
    if bed is not None:
        settings.update(config["beds"][bed].get("contact", {}))
    return settings


def batch_count(n_balls, batch_size):
    """Batches 0..n-1 cover n_balls; the last may hold more balls than needed and is trimmed later."""
    return math.ceil(n_balls / batch_size)


def trace_points(config, name):
    """Every (D, theta, V_i) of a trace set as canonical strings."""
    entry = config["traces"][name]
    return [(fmt(entry["D_mm"]), fmt(entry["theta_deg"]), fmt(v)) for v in entry["V_i_cm_s"]]
