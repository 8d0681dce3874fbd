"""incline: balls trapped on a rough inclined plane (Henrique et al., PRE 57, 4743, 1998).

Modules: beds (rough surfaces), dem3d and bds2d (the two engines), records (per-ball schema),
launch (smooth-sheet launch), seeds, config, batches, cubes, fit, figures.
SI units everywhere, except angles, which are in degrees.
"""
from incline._kernel_cache import drop_stale as _drop_stale

_drop_stale(__path__[0])
