"""Physical constants and the paper's fixed material values, defined once for the whole package.

Public: G, STEEL_DENSITY, HOLES_MAX_PER_CM2, BARRIER_BALLS.
"""

G = 9.81                 # gravitational acceleration, m s-2
STEEL_DENSITY = 7850.0   # the balls' density, kg m-3 (steel, paper Sec. II)
HOLES_MAX_PER_CM2 = 25.0  # the density of the master process whose thinnings a bed's holes are
BARRIER_BALLS = 20        # balls released side by side on the experiment's barrier (paper Sec. II)
