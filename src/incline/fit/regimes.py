"""Regime of a point (D, θ, X_i) from its per-ball data: A trapped, B steady motion, C airborne.

Public: REGIME_A, REGIME_B, REGIME_C, REGIME_NONE, REGIME_ATTRS, classify_regime.
Regime A: most balls are trapped within the plane. Regime C: the balls are mostly airborne and jump
(the mean distance between successive contacts exceeds a ball radius). Regime B: neither: the balls
keep a steady mean speed and few or none are trapped. The jump test matters: a ball rolling over
grains much smaller than itself hops from grain to grain and is "airborne" most of the time too, in
hops far shorter than its radius (the paper's own line between bouncing and rolling, Sec. V).
"""
import warnings

import numpy as np

from ..records import ERROR, TRAPPED

REGIME_A, REGIME_B, REGIME_C, REGIME_NONE = 0, 1, 2, -1
REGIME_ATTRS = {
    "long_name": "dynamical regime of the point",
    "flag_values": np.array([REGIME_A, REGIME_B, REGIME_C], dtype=np.int8),
    "flag_meanings": "A_trapped B_steady C_airborne",
    "units": "1",
}
TRAPPED_A = 0.5    # fraction of (non-error) balls trapped at or above which a point is regime A
AIRBORNE_C = 0.5   # median airborne_fraction at or above which a point can be regime C
JUMP_C = 1.0       # median contact spacing, in ball radii, at or above which a point can be regime C


def classify_regime(status, airborne_fraction, contact_spacing=None, *, trapped_A=TRAPPED_A,
                    airborne_C=AIRBORNE_C, jump_C=JUMP_C):
    """Regime flag (int8) of each point; the last axis of the arrays is `ball`.

    status: decoded status (0 trapped, 1 escaped, 2 timeout, 3 error, NaN padding).
    airborne_fraction: per-ball fraction of time without contact.
    contact_spacing: per-ball stop_distance / n_collisions in ball radii (None: not tested).
    C takes precedence: a point whose median ball spends ≥ airborne_C of its time in the air, in
    jumps whose median spacing is ≥ jump_C radii, is C; otherwise A if at least trapped_A of the
    balls are trapped, else B. Error balls are ignored, and a point with no usable ball is
    REGIME_NONE (-1).
    """
    status = np.asarray(status, dtype=np.float64)
    air = np.asarray(airborne_fraction, dtype=np.float64)
    spacing = np.full_like(air, np.inf) if contact_spacing is None else np.asarray(contact_spacing, float)
    valid = np.isfinite(status) & (status != ERROR)
    n = valid.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN points (no ball) are flagged below
        trapped = (valid & (status == TRAPPED)).sum(axis=-1) / n
        air_med = np.nanmedian(np.where(valid, air, np.nan), axis=-1)
        spacing_med = np.nanmedian(np.where(valid, spacing, np.nan), axis=-1)
    regime = np.where(trapped >= trapped_A, REGIME_A, REGIME_B)
    jumping = np.isfinite(air_med) & (air_med >= airborne_C) & (spacing_med >= jump_C)
    regime = np.where(jumping, REGIME_C, regime)
    return np.where(n > 0, regime, REGIME_NONE).astype(np.int8)
