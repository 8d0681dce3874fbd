"""Paper units to SI, in one place: a config key (or wildcard) names its unit, si() drops it.

Public: si.

The config, the paths and the figures speak the paper's units (mm, cm, cm/s, degree), with the unit
in the key's name (D_mm, Xi_cm, v_stop_cm_s, theta_deg); the library speaks SI, except that angles
stay in degrees (DESIGN §4). So {"D_mm": "2", "theta_deg": 3.5} becomes {"D": 0.002, "theta": 3.5}.
"""

# How many of each unit make the SI one (a division, so that 0.3 cm is 0.3/100 m to the last bit, as
# everywhere else). Longest first, so that v_stop_cm_s is read as cm/s and not as seconds.
PER_SI = {"cm_s": 100, "m_s2": 1, "kg_m3": 1, "mm": 1000, "cm": 100, "deg": 1, "s": 1, "m": 1}


def si(settings):
    """settings with every unit-suffixed key renamed without its unit and its number scaled to SI.

    Keys without a unit suffix, and values that are not numbers (such as L0_mm: auto), pass unchanged.
    Numbers may be given as text (a wildcard's "3.5").
    """
    result, source = {}, {}
    for key, value in settings.items():
        name, per = _split(key)
        if name in result:
            raise ValueError(f"{source[name]!r} and {key!r} both give {name!r}")
        result[name], source[name] = (_scaled(value, per) if per is not None else value), key
    return result


def _split(key):
    for unit, per in PER_SI.items():
        if key.endswith(f"_{unit}") and len(key) > len(unit) + 1:
            return key[: -len(unit) - 1], per
    return key, None


def _scaled(value, per):
    if isinstance(value, bool):
        return value
    try:
        return float(value) / per
    except (TypeError, ValueError):
        return value
