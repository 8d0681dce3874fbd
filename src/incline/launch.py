"""The smooth-sheet launch: a ball rolling without slipping for a run-up X_i on a slope θ.

Energy conservation with I = (2/5) m R² gives V_i² = (10/7) g X_i sin θ, and ω = V_i / R.
Xi and V_i may be arrays; theta_deg is one angle.
"""
import math

import numpy as np

from incline.constants import G


def speed_from_runup(Xi, theta_deg, g=G):
    """Launch speed V_i (m/s) after rolling a run-up Xi (m) down the sheet at theta_deg."""
    return np.sqrt(10.0 / 7.0 * g * np.asarray(Xi, dtype=np.float64) * math.sin(math.radians(theta_deg)))


def runup_from_speed(V_i, theta_deg, g=G):
    """Run-up Xi (m) that gives a launch speed V_i (m/s) at theta_deg."""
    return V_i**2 / (10.0 / 7.0 * g * math.sin(math.radians(theta_deg)))
