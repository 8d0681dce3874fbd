"""The calibration stage: a fixed protocol that scores candidate bed and contact parameters, and the
sensitivity map that steps each parameter around the default point with the same machinery.

Modules: candidates (the searched points and how each edits the config), metrics (θ_T, θ_AB, K, the
loss, and the other measured quantities), stage (one point's simulations to a file; the gather to
points.nc, loss.png, best.yaml), sensitivity (the map's points, its paired-bootstrap Jacobian and
summary). Every candidate is simulated and scored by the same protocol, fixed in the config's
`calibration` section before the search runs; docs/calibration.md states it, docs/sensitivity.md the
map. Public here: check (called by common.smk before any job runs).
"""
from . import candidates, gauss_newton, sensitivity


def check(config, validate=None):
    """Raise ConfigError, naming the key, for a calibration or sensitivity section a point cannot run with."""
    candidates.check(config, validate)
    sensitivity.check(config, validate)
    gauss_newton.check(config)
    return config
