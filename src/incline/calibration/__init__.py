"""The calibration stage: a fixed protocol that scores candidate bed and contact parameters.

Modules: candidates (the searched points and how each edits the config), metrics (θ_T, θ_AB, K and
the loss), stage (one point's simulations to a file; the gather to points.nc, loss.png, best.yaml).
Every candidate is simulated and scored by the same protocol, fixed in the config's `calibration`
section before the search runs; docs/calibration.md states it. Public here: check (called by
common.smk before any job runs).
"""
from .candidates import check
