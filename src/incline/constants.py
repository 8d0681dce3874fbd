"""Physical constants and the paper's fixed material values, defined once for the whole package.

Public: G, STEEL_DENSITY.
"""

G = 9.81                 # gravitational acceleration, m s-2
STEEL_DENSITY = 7850.0   # the balls' density, kg m-3 (steel, paper Sec. II)
