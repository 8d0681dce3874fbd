"""The 2D model's physical and run parameters, checked on construction.

Public: Params. need and is_real are the checks shared with incline.bds2d.line.
"""
import math
from dataclasses import dataclass

import numpy as np

from incline import constants


def need(ok, owner, field, value, what):
    """Raise ValueError naming bds2d.owner.field unless ok."""
    if not ok:
        raise ValueError(f"bds2d.{owner}.{field}={value!r}: {what}")


def is_real(value):
    """A finite real number (not a bool)."""
    return isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, bool) \
        and math.isfinite(value)


@dataclass(frozen=True)
class Params:
    e_n: float = 0.6            # normal restitution of a disk-grain impact
    mu: float = 0.13            # impulse friction: |Δv_t| <= μ (1 + e_n) |v_n|; 0 disables it
    g: float = constants.G      # gravity, m s-2
    v_contact: float = 1.0e-3   # below this outgoing normal speed, m/s, the disk stays in contact
    t_max: float = 100.0        # simulated time before a timeout, s
    max_events: int = 2_000_000  # events (flights, arcs, turns) before a timeout
    line_per_ball: bool = True  # a fresh line per ball; False: one line per batch, random start offsets

    def __post_init__(self):
        for f in ("e_n", "mu", "g", "v_contact", "t_max"):
            need(is_real(getattr(self, f)), "Params", f, getattr(self, f), "must be a finite number")
        need(0.0 < self.e_n <= 1.0, "Params", "e_n", self.e_n, "restitution must lie in (0, 1]")
        need(self.mu >= 0.0, "Params", "mu", self.mu, "friction coefficient must be >= 0")
        need(self.g > 0.0, "Params", "g", self.g, "gravity must be > 0")
        need(self.v_contact >= 0.0, "Params", "v_contact", self.v_contact, "must be >= 0")
        need(self.t_max > 0.0, "Params", "t_max", self.t_max, "must be > 0")
        need(isinstance(self.max_events, (int, np.integer)) and not isinstance(self.max_events, bool)
             and self.max_events > 0, "Params", "max_events", self.max_events, "must be a positive int")
        need(isinstance(self.line_per_ball, (bool, np.bool_)), "Params", "line_per_ball",
             self.line_per_ball, "must be a bool")
