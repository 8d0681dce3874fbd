"""The pipeline's config, read as plain dicts: checks the schema cannot express, and the grid.

Public: ConfigError, check, fmt, bed_file, campaign_points, trace_points, ledger_points, ledger_every, batch_size,
batches_per_job, point_batches, batch_count, bed_geometry, engine_settings.
Points are tuples of canonical strings (D in mm, θ in degrees, X_i in cm), exactly as they appear
in result paths, so the Snakemake rules and the library agree on every file name.
"""
import math

from incline import constants
from incline.launch import runup_from_speed
from incline.provenance import config_hash

# the contact properties a bed may set for each engine (beds.<name>.contact)
ENGINE_CONTACT_KEYS = {"dem3d": ("e_n", "mu", "t_c_s", "mu_roll", "roll_lever", "roll_spring", "roll_stiffness"),
                       "bds2d": ("e_n", "mu")}


class ConfigError(ValueError):
    """A config value the pipeline cannot run with; the message names the key."""


def fmt(value):
    """Canonical text of a grid value in paper units: six significant digits, no trailing zeros."""
    text = format(float(value), ".6g")
    if "e" in text or "inf" in text or "nan" in text:
        raise ConfigError(f"grid value {value!r} cannot be written as a plain decimal")
    return text


def check(config):
    """Raise ConfigError for the first value a job would reject that the schema cannot check.

    Everything a bed, batch, trace or figure job raises on its settings is checked here, before any
    job runs; what is left to run time is what only the job can know (a packing that jams, pockets
    too few for a second layer, a contact that overlaps mid-flight)."""
    _check_finite(config, "")
    _check_beds(config)
    _check_references(config)
    _check_grids(config)
    _check_balls(config)
    _check_figures(config)
    return config


def _check_finite(value, key):
    """NaN or an infinity anywhere: the schema lets NaN through and no engine can use either."""
    if isinstance(value, dict):
        for k, v in value.items():
            _check_finite(v, f"{key}.{k}" if key else str(k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _check_finite(v, f"{key}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"{key} = {value!r} is not a finite number")


# The kernel flags a ball whose overlap with a partner exceeds this share of its radius (dem3d.api).
_MAX_OVERLAP = 0.05
# bds2d runs below this inclination (bds2d._check).
_BDS2D_MAX_THETA = 80.0
# The bed diagnostics (the bed's figure) need at least this many grains.
_MIN_GRAINS = 3


def _check_beds(config):
    """beds.generate's limits (and the diagnostics'), in the config's units and names."""
    for name, bed in config["beds"].items():
        key = f"beds.{name}"
        if bed["r_min_mm"] > bed["r_max_mm"]:
            raise ConfigError(f"{key}: r_min_mm = {bed['r_min_mm']} exceeds r_max_mm = {bed['r_max_mm']}"
                              " (need r_min_mm <= r_max_mm)")
        two_grains_cm = 4 * bed["r_max_mm"] / 10
        if bed["width_cm"] < two_grains_cm:
            raise ConfigError(f"{key}.width_cm = {bed['width_cm']} is narrower than two grains"
                              f" (need width_cm >= 4 r_max_mm = {two_grains_cm:g} cm)")
        if bed["length_cm"] < two_grains_cm:
            raise ConfigError(f"{key}.length_cm = {bed['length_cm']} is shorter than two grains"
                              f" (need length_cm >= 4 r_max_mm = {two_grains_cm:g} cm)")
        jitter = bed.get("height_jitter_mm", 0.0)
        if jitter > bed["r_min_mm"]:
            raise ConfigError(f"{key}.height_jitter_mm = {jitter} exceeds r_min_mm = {bed['r_min_mm']}"
                              " (a grain sinks by up to the jitter; its centre must stay at or above the base)")
        _check_holes(bed, key)
        # Each grain covers at most pi r_max^2 and the radii cover fraction × area exactly (beds._radii),
        # so this many grains at least are drawn (a monodisperse bed rounds: 2.5 rounds up to 3).
        floor = bed["fraction"] * bed["length_cm"] * bed["width_cm"] * 100 / (math.pi * bed["r_max_mm"] ** 2)
        if floor < _MIN_GRAINS:
            raise ConfigError(f"{key}: fraction x length_cm x width_cm holds only {floor:.3g} grains of r_max_mm"
                              f" (need at least {_MIN_GRAINS}: raise fraction, length_cm or width_cm)")


def _check_holes(bed, key):
    """beds.generate's limits on the holes: a radius when there are holes, radii that stay positive and
    below half the width (a hole must not wrap onto itself across the periodic y)."""
    if not bed.get("holes_per_cm2", 0.0):
        return
    if bed["holes_per_cm2"] > constants.HOLES_MAX_PER_CM2:
        raise ConfigError(f"{key}.holes_per_cm2 = {bed['holes_per_cm2']} exceeds {constants.HOLES_MAX_PER_CM2:g},"
                          " the density of the master process whose thinnings the holes are")
    if "hole_radius_mm" not in bed:
        raise ConfigError(f"{key}.hole_radius_mm is needed when holes_per_cm2 = {bed['holes_per_cm2']} > 0")
    radius, spread = bed["hole_radius_mm"], bed.get("hole_radius_spread_mm", 0.0)
    if spread >= radius:
        raise ConfigError(f"{key}.hole_radius_spread_mm = {spread} is not below hole_radius_mm = {radius}"
                          " (a hole's radius must stay positive)")
    if 2 * (radius + spread) / 10 >= bed["width_cm"]:
        raise ConfigError(f"{key}.hole_radius_mm + hole_radius_spread_mm = {radius + spread:g} mm is not below"
                          f" half of width_cm = {bed['width_cm']} (a hole must not wrap onto itself across y)")


def _check_references(config):
    for section in ("campaigns", "traces"):
        for name, entry in config[section].items():
            if entry["engine"] not in config["engines"]:
                raise ConfigError(f"{section}.{name}.engine = {entry['engine']!r} is not a configured engine"
                                  f" (have: {', '.join(config['engines'])})")
            if entry["bed"] not in config["beds"]:
                raise ConfigError(f"{section}.{name}.bed = {entry['bed']!r} is not a configured bed"
                                  f" (have: {', '.join(config['beds'])})")
            unknown = sorted(set(config["beds"][entry["bed"]].get("contact", {}))
                             - set(ENGINE_CONTACT_KEYS.get(entry["engine"], ())))
            if unknown:
                raise ConfigError(f"beds.{entry['bed']}.contact.{unknown[0]} is not a contact property of "
                                  f"{entry['engine']} (used by {section}.{name}); it has: "
                                  f"{', '.join(ENGINE_CONTACT_KEYS.get(entry['engine'], ()))}")


def _check_grids(config):
    """Every grid value has a plain-decimal path name, and no two values of a list share one."""
    for name, entry in config["campaigns"].items():
        if "V_i_cm_s" in entry and config["engines"][entry["engine"]].get("g_m_s2", constants.G) <= 0:
            raise ConfigError(f"campaigns.{name}.V_i_cm_s needs gravity to set a run-up: "
                              f"engines.{entry['engine']}.g_m_s2 must be > 0")
        for key, values in entry.items():
            if isinstance(values, list):
                texts = [_fmt_at(f"campaigns.{name}.{key}", v) for v in values]
                if len(set(texts)) != len(values):
                    raise ConfigError(f"campaigns.{name}.{key}: two values are equal to six significant digits")
        if "V_i_cm_s" in entry:
            g = config["engines"][entry["engine"]].get("g_m_s2", constants.G)
            for theta in entry["theta_deg"]:
                for v in entry["V_i_cm_s"]:
                    _fmt_at(f"campaigns.{name}.V_i_cm_s ({v} cm/s at {theta} deg, as a run-up X_i in cm)",
                            100 * runup_from_speed(v / 100, theta, g))
    for name, entry in config["traces"].items():
        for key in ("D_mm", "theta_deg", "V_i_cm_s"):
            for v in entry[key] if isinstance(entry[key], list) else [entry[key]]:
                _fmt_at(f"traces.{name}.{key}", v)


def _fmt_at(key, value):
    try:
        return fmt(value)
    except ConfigError as error:
        raise ConfigError(f"{key}: {error}") from None


def _balls(config):
    """(key, engine, bed name, D in mm, smallest theta in degrees) of every campaign and trace set."""
    for section in ("campaigns", "traces"):
        for name, entry in config[section].items():
            D = entry["D_mm"] if isinstance(entry["D_mm"], list) else [entry["D_mm"]]
            theta = entry["theta_deg"] if isinstance(entry["theta_deg"], list) else [entry["theta_deg"]]
            yield f"{section}.{name}", entry["engine"], entry["bed"], D, theta


def _check_balls(config):
    """The ball against its bed and its engine's limits."""
    if "bds2d" in config["engines"] and config["engines"]["bds2d"].get("g_m_s2", constants.G) <= 0:
        raise ConfigError(f"engines.bds2d.g_m_s2 = {config['engines']['bds2d']['g_m_s2']}: the 2D model"
                          " needs gravity > 0")
    for key, engine, bed_name, D_list, theta_list in _balls(config):
        bed = config["beds"][bed_name]
        if engine == "dem3d":
            _check_dem3d_ball(engine_settings(config, "dem3d", bed_name), key, bed_name, bed, D_list)
        else:
            _check_bds2d_ball(key, bed_name, bed, D_list, theta_list)


def _check_dem3d_ball(settings, key, bed_name, bed, D_list):
    # The strip is periodic across the slope. A grain touches the ball only within R + r_max of its
    # centre (across the slope), so with width > D + 2 r_max no grain can touch it from both sides
    # at once (as a grain and its periodic image): each ball meets each grain once, and the row of
    # ball images one width apart never overlaps or shares a grain.
    width_mm = 10 * bed["width_cm"]
    barrier = bed.get("barrier_balls", constants.BARRIER_BALLS)
    for D in D_list:
        # The experiment's surface: its barrier holds that many balls side by side, not touching, and
        # each starts on its own part of the surface (docs/physics.md, "The experiment's surface").
        if width_mm <= barrier * D:
            raise ConfigError(f"beds.{bed_name}.width_cm = {bed['width_cm']} is narrower than the experiment's"
                              f" barrier of beds.{bed_name}.barrier_balls = {barrier} balls of {key}.D_mm = {D}"
                              f" (need width_cm > {barrier * D / 10:g})")
        if width_mm <= D + 2 * bed["r_max_mm"]:
            raise ConfigError(f"{key}.D_mm = {D} is too large for beds.{bed_name}.width_cm = {bed['width_cm']}:"
                              " the strip is periodic across the slope, and a ball must not reach a grain and"
                              f" its periodic image (need width > D + 2 r_max = {D + 2 * bed['r_max_mm']:g} mm)")
    if settings["contact_law"] == "linear":
        # At rest on one contact a linear spring sinks m g / k = g t_c^2 / (pi^2 + ln^2 e_n), whatever
        # the mass; past the kernel's overlap limit every ball that comes to rest is an error.
        sag_mm = 1000 * settings.get("g_m_s2", constants.G) * settings["t_c_s"] ** 2 / (
            math.pi ** 2 + math.log(settings["e_n"]) ** 2)
        D = min(D_list)
        if sag_mm >= _MAX_OVERLAP * D / 2:
            source = (f"beds.{bed_name}.contact.t_c_s" if "t_c_s" in bed.get("contact", {})
                      else "engines.dem3d.t_c_s")
            raise ConfigError(f"{source} = {settings['t_c_s']} is too soft for {key}.D_mm = {D}"
                              f" (e_n = {settings['e_n']} on beds.{bed_name}):"
                              f" a ball at rest sinks {sag_mm:.3g} mm, beyond the kernel's overlap limit of"
                              f" {_MAX_OVERLAP:g} R = {_MAX_OVERLAP * D / 2:.3g} mm (shorten t_c_s)")


def _check_bds2d_ball(key, bed_name, bed, D_list, theta_list):
    grains = bed["r_min_mm"] + bed["r_max_mm"]
    for D in D_list:
        if D / 2 <= grains:
            raise ConfigError(f"{key}.D_mm = {D}: the 2D model's disk must be larger than the grains of"
                              f" beds.{bed_name} (need D/2 > r_min_mm + r_max_mm = {grains:g} mm)")
    for theta in theta_list:
        if theta >= _BDS2D_MAX_THETA:
            raise ConfigError(f"{key}.theta_deg = {theta}: the 2D model runs below {_BDS2D_MAX_THETA:g} degrees")


def _check_figures(config):
    for figure, options in config["figures"].items():
        for key, section in (("campaign", "campaigns"), ("traces", "traces")):
            if key in options and options[key] not in config[section]:
                raise ConfigError(f"figures.{figure}.{key} = {options[key]!r} is not in {section}"
                                  f" (have: {', '.join(config[section]) or 'none'})")
        if not ({"campaign", "traces"} & set(options)):
            raise ConfigError(f"figures.{figure}: needs a 'campaign' or 'traces' key")


def runups_cm(campaign, theta_deg, g):
    """The campaign's X_i values (cm) at one θ: given directly, or from V_i by V_i² = (10/7) g X_i sin θ."""
    if "Xi_cm" in campaign:
        return [fmt(x) for x in campaign["Xi_cm"]]
    return [fmt(100 * runup_from_speed(v / 100, theta_deg, g)) for v in campaign["V_i_cm_s"]]


def bed_file(config, name):
    """A bed's file, named by a hash of its generator settings: results/beds/<name>-<key>.nc.

    An edit to the entry names another file, so a bed job that fails on the edit writes (and, failing,
    deletes) that one: the good bed and Snakemake's record of it stay, and undoing the edit plans nothing.
    The key hashes bed_geometry: per-bed contact properties do not shape the grains."""
    entry = {**_BED_DEFAULTS, **bed_geometry(config, name)}   # a default spelled out or left out: one name
    settings = {key: float(value) if isinstance(value, (int, float)) else value   # 50 and 50.0 alike
                for key, value in entry.items()}
    return f"results/beds/{name}-{config_hash(settings)[:BED_KEY_LENGTH]}.nc"


BED_KEY_LENGTH = 10
_BED_DEFAULTS = {"height_jitter_mm": 0.0, "second_layer_fraction": 0.0}   # as in the config schema


def campaign_points(config, name):
    """Every (D, theta, Xi) of a campaign as canonical strings, in grid order."""
    campaign = config["campaigns"][name]
    g = config["engines"][campaign["engine"]].get("g_m_s2", constants.G)
    return [(fmt(D), fmt(theta), Xi)
            for D in campaign["D_mm"]
            for theta in campaign["theta_deg"]
            for Xi in runups_cm(campaign, theta, g)]


def ledger_points(config):
    """{(engine, bed, D, theta, Xi)}: the points whose batches keep the energy ledger for every ball, those
    of a campaign that asks (`ledger: true`). A set built once, so that each simulate job's params look
    their point up instead of expanding every campaign's points again."""
    return {(campaign["engine"], campaign["bed"], *point) for name, campaign in config["campaigns"].items()
            if campaign.get("ledger", False) for point in campaign_points(config, name)}


def ledger_every(config, engine):
    """The energy ledger's sample in every batch of an engine: balls 0, k, 2k, ... keep it (k =
    `ledger_every`; 0, and every engine but dem3d: none). A batch setting, not physics: it changes no
    trajectory, so the traces and the calibration run without it."""
    return config["engines"][engine].get("ledger_every", 0)


def batch_size(config, engine):
    """Balls per batch file of an engine: its own `batch_size` (a cheap engine wants big batches, so the
    number of jobs stays small), else the global one."""
    return config["engines"][engine].get("batch_size", config["batch_size"])


def batches_per_job(config, engine):
    """Consecutive batches one simulation job runs into one file: its own `batches_per_job`, else the
    global one, else 1. Each batch keeps its own seed, so this sets the job count, never a ball."""
    return config["engines"][engine].get("batches_per_job", config.get("batches_per_job", 1))


def point_batches(config):
    """{(engine, bed, D, theta, Xi): batches}: at each simulated point, the most batches a campaign
    holding it needs (the batches are shared; each campaign keeps its first n_balls balls)."""
    out = {}
    for name, campaign in config["campaigns"].items():
        n = batch_count(campaign["n_balls"], batch_size(config, campaign["engine"]))
        for point in campaign_points(config, name):
            key = (campaign["engine"], campaign["bed"], *point)
            out[key] = max(out.get(key, 0), n)
    return out


def bed_geometry(config, name):
    """A bed's generator settings: its config slice without its contact properties, so that a contact
    edit reruns the simulations on the bed but not the bed itself. Without holes (holes_per_cm2 absent
    or 0) the hole keys are left out too, so a bed without holes keeps the settings, and the file, it
    had before holes existed; so is a zero hole_radius_spread_mm (spelled out or left out: one bed)."""
    bed = config["beds"][name]
    skip = {"contact", "barrier_balls"} | (set() if bed.get("holes_per_cm2", 0.0) else set(_HOLE_KEYS))
    if not bed.get("hole_radius_spread_mm", 0.0):
        skip.add("hole_radius_spread_mm")
    return {key: value for key, value in bed.items() if key not in skip}


_HOLE_KEYS = ("holes_per_cm2", "hole_radius_mm", "hole_radius_spread_mm")


def engine_settings(config, engine, bed=None):
    """An engine's physics settings for balls on `bed`: its config slice without the batch layout, with
    the bed's own contact properties (`beds.<bed>.contact`) overriding the engine's: the glued sand and
    the MD's plane of 1 mm grains are different materials."""
    settings = {key: value for key, value in config["engines"][engine].items()
                if key not in ("batch_size", "batches_per_job", "ledger_every")}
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
