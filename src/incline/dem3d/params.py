"""The physical and numerical settings of a dem3d run (SI), checked on construction."""
import math
from dataclasses import dataclass

import numpy as np

from incline import constants

ROLL_LEVERS = ("ball", "reduced")
ROLL_SPRINGS = ("ai2011", "epsd2")
CONTACT_LAWS = ("linear", "hertz")


@dataclass(frozen=True)
class Params:
    e_n: float = 0.6             # normal restitution of a ball-grain impact
    mu: float = 0.13             # Coulomb friction coefficient
    t_c: float = 5.0e-5          # contact duration, s; the overlap at 0.5 m/s is v t_c/π ≈ 8 µm (< 1% of R = 1 mm)
    dt: float | None = None      # time step, s; None → t_c/50; at most t_c/20
    g: float = constants.G       # gravity, m s-2
    density: float = constants.STEEL_DENSITY   # ball density, kg m-3
    v_stop: float = 1.0e-3       # a ball slower than this, m/s, ...
    t_rest: float = 0.05         # ... for this long, s, is trapped
    t_hold: float = 0.0          # with mu_roll > 0: so slow and held by unmobilised springs this long, s,
                                 # is trapped too (0 = off); see api.setup
    t_max: float = 20.0          # simulated time before a timeout, s
    plane_length: float | None = None   # escape beyond this x, m; None → the bed's length
    contact_law: str = "linear"  # "linear" spring-dashpot or "hertz" (F ∝ δ^3/2, dashpot ∝ δ^1/4 δ̇)
    clip_normal: bool = False    # clip F_n at zero (no attraction): raises the effective e, see contact.py
    tangential_damping: bool = True    # tangential dashpot with the normal damping ratio (η_t = 2/7 η)
    hertz_v_ref: float = 0.1     # hertz only: the impact speed, m/s, whose contact lasts t_c
    mu_roll: float = 0.0         # rolling resistance coefficient (EPSD): torque cap μ_r · lever · F_n; 0 = off
    roll_lever: str = "ball"     # lever arm: "ball" (R) or "reduced" (R r/(R + r), LIGGGHTS epsd2)
    roll_damping: float = 0.3    # damping ratio of the rolling spring below its cap (Ai et al. 2011)
    roll_spring: str = "ai2011"  # rolling stiffness k_r: "ai2011" (2.25 μ_r² lever² k_n, with the dashpot above)
                                 # or "epsd2" (LIGGGHTS: k_t lever², no dashpot); see contact.rolling_constants
    roll_stiffness: float = 1.0  # a factor on the convention's k_r (as LIGGGHTS epsd3's coefficient)
    ledger: bool = False         # integrate the per-ball energy ledger and flight statistics (dem3d/ledger.py)
                                 # for every ball: +25–45% per contact step (benchmarks/README.md, issue 25)
    ledger_every: int = 0        # and, in a batch, for balls 0, k, 2k, ... (k = ledger_every; 0 = none): a
                                 # sample that costs 1/k of that (api.ledger_balls)

    def __post_init__(self):
        def need(ok, field, what):
            if not ok:
                raise ValueError(f"dem3d.Params.{field}={getattr(self, field)!r}: {what}")

        def real(field):
            value = getattr(self, field)
            return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)

        for field in ("e_n", "mu", "t_c", "g", "density", "v_stop", "t_rest", "t_max", "hertz_v_ref",
                      "mu_roll", "roll_damping", "t_hold", "roll_stiffness"):
            need(real(field), field, "must be a finite number")
        need(0.0 < self.e_n <= 1.0, "e_n", "restitution must lie in (0, 1]")
        need(self.mu >= 0.0, "mu", "friction coefficient must be >= 0")
        need(self.t_c > 0.0, "t_c", "contact time must be > 0")
        need(self.g >= 0.0, "g", "gravity must be >= 0")
        need(self.density > 0.0, "density", "must be > 0")
        need(self.v_stop > 0.0, "v_stop", "must be > 0")
        need(self.t_rest > 0.0, "t_rest", "must be > 0")
        need(self.t_max > 0.0, "t_max", "must be > 0")
        need(self.t_hold >= 0.0, "t_hold", "must be >= 0 (0 = off)")
        need(self.hertz_v_ref > 0.0, "hertz_v_ref", "must be > 0")
        need(0.0 <= self.mu_roll <= 1.0, "mu_roll", "rolling resistance coefficient must lie in [0, 1]")
        need(self.roll_lever in ROLL_LEVERS, "roll_lever", f"must be one of {', '.join(ROLL_LEVERS)}")
        need(0.0 <= self.roll_damping <= 1.0, "roll_damping", "damping ratio must lie in [0, 1]")
        need(self.roll_spring in ROLL_SPRINGS, "roll_spring", f"must be one of {', '.join(ROLL_SPRINGS)}")
        need(self.roll_stiffness > 0.0, "roll_stiffness", "must be > 0")
        if self.dt is not None:
            need(real("dt") and self.dt > 0.0, "dt", "must be a positive number or None")
            need(self.dt <= self.t_c / 20.0 * (1.0 + 1e-9), "dt",
                 f"must be <= t_c/20 = {self.t_c / 20.0:.6g} s (benchmarks/dem3d_convergence.py)")
        if self.plane_length is not None:
            need(real("plane_length") and self.plane_length > 0.0, "plane_length", "must be > 0 or None")
        need(self.contact_law in CONTACT_LAWS, "contact_law", f"must be one of {', '.join(CONTACT_LAWS)}")
        need(isinstance(self.clip_normal, (bool, np.bool_)), "clip_normal", "must be a bool")
        need(isinstance(self.tangential_damping, (bool, np.bool_)), "tangential_damping", "must be a bool")
        need(isinstance(self.ledger, (bool, np.bool_)), "ledger", "must be a bool")
        need(isinstance(self.ledger_every, (int, np.integer)) and not isinstance(self.ledger_every, bool)
             and self.ledger_every >= 0, "ledger_every", "must be an integer >= 0 (0 = no sample)")

    @property
    def time_step(self):
        """The step actually used, s."""
        return self.t_c / 50.0 if self.dt is None else float(self.dt)

    def ball_mass(self, R):
        return self.density * 4.0 / 3.0 * math.pi * R**3
