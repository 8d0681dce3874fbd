"""Rough beds: a monolayer of fixed spheres glued on a flat base.

Public: make_bed, generate, load, save.
A bed is an xarray.Dataset over `grain` with x, y, z, r in metres (z is the grain centre's height
above the base) and attrs length, width (the strip: x in [0, length), periodic in y with period
width), fraction (the achieved in-plane area fraction), seed and top_height (the height of the
grain tops, where the smooth launch sheet lies; 0 for an empty bed). generate may add a sparse
second layer (grains with z > r resting on three base grains); then attrs second_layer_fraction
holds its projected area share and fraction stays the base layer's. generate may also cut holes in
the base layer (a Boolean model of voids); then attrs holes_per_cm2, hole_radius, hole_radius_spread,
n_holes and grains_removed_fraction describe them and fraction is the holed layer's.
"""

import numpy as np
import xarray as xr

from incline import inputs, output
from incline.constants import HOLES_MAX_PER_CM2


def make_bed(x, y, r, z=None, length=None, width=None, seed=-1):
    """A bed from explicit grains. z defaults to r (grains resting on the base).

    length and width default to the grains' extent; give them explicitly for exact geometries.
    """
    x, y, r = (np.atleast_1d(np.asarray(v, dtype=np.float64)) for v in (x, y, r))
    z = r.copy() if z is None else np.atleast_1d(np.asarray(z, dtype=np.float64))
    if not (x.shape == y.shape == r.shape == z.shape):
        raise ValueError("make_bed: x, y, z and r must have the same length")
    if np.any(r <= 0):
        raise ValueError("make_bed: grain radii must be positive")
    if length is None:
        length = float(np.max(x + r)) if x.size else 1.0
    if width is None:
        width = float(np.ptp(y) + 2 * np.max(r)) if y.size else 1.0
    if length <= 0 or width <= 0:
        raise ValueError("make_bed: length and width must be positive")
    fraction = float(np.sum(np.pi * r**2) / (length * width))
    top = float(np.max(z + r)) if r.size else 0.0
    ds = xr.Dataset(
        {name: ("grain", values, {"units": "m"}) for name, values in
         (("x", x), ("y", np.mod(y, width)), ("z", z), ("r", r))},
        attrs=dict(length=float(length), width=float(width), fraction=fraction,
                   seed=int(seed), top_height=top),
    )
    ds["x"].attrs["long_name"] = "grain centre, downhill"
    ds["y"].attrs["long_name"] = "grain centre, across the slope (periodic)"
    ds["z"].attrs["long_name"] = "grain centre height above the base"
    ds["r"].attrs["long_name"] = "grain radius"
    return ds


# --- generation -------------------------------------------------------------------------------

_MAX_FRACTION = 0.84
# Contacts are relaxed with every radius grown by this share of the mean radius, so a relaxed state
# (no inflated overlap left) keeps real gaps of at least half of it: no overlap even after rounding.
_MARGIN = 1.0e-3
_MAX_STEPS = 100_000
_MAX_SECOND_LAYER = 0.3
# Spawn keys of the seed, one per random stream of a bed (2 and 3 as before the per-grain streams).
_STREAMS = {"second_layer": 2, "holes": 3, "radius": 4, "position": 5, "height": 6}


def _check_positive(name, value):
    value = float(value)
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"generate: {name} = {value!r} must be a positive finite number (m)")
    return value


def generate(length, width, r_min, r_max, fraction, seed, height_jitter=0.0, second_layer_fraction=0.0,
             holes_per_cm2=0.0, hole_radius=0.0, hole_radius_spread=0.0):
    """A random, non-overlapping, non-crystalline monolayer of grains at the target area fraction.

    The strip is x in [0, length] (open: every grain lies inside it) by y in [0, width) (periodic).
    Radii are uniform in [r_min, r_max]; the grain count follows from the target fraction and the
    radii drawn, and the last radius is adjusted so that the fraction hits the target (a
    monodisperse bed instead takes the nearest whole number of grains). Random positions are
    relaxed as soft disks at fixed fraction (FIRE with a cell list) until no two grains overlap,
    periodic images included. Grains rest on the base (z = r), each lowered by a uniform draw from
    [0, height_jitter]. Grains are ordered by x. Same arguments, same bed, bit for bit.
    Every grain's radius, start position and sinking come from its own marks (_draw_grains), so a step
    of r_min, r_max or height_jitter keeps the draw: only the relaxation re-places the grains.

    second_layer_fraction > 0 adds sparse grains on top (see _second_layer): their projected area
    is that share of the strip, each resting on three base grains. The base layer is the one drawn
    without them, and attrs `fraction` stays the base layer's; attrs `second_layer_fraction` holds
    the achieved share. At 0 (the default) the bed is exactly the monolayer.

    holes_per_cm2 > 0 cuts holes in the relaxed base layer, before any second layer is added: every
    grain whose centre lies strictly inside one of a set of random disks is removed. The disks are a
    Boolean (Poisson disk) model of voids (Chiu, Stoyan, Kendall & Mecke, Stochastic Geometry and its
    Applications, 3rd ed., ch. 3): centres Poisson at holes_per_cm2 per cm² over x in
    [-width/2, length + width/2) (so that the strip's ends are covered like its middle) by y in [0, width)
    (periodic), radii `hole_radius` (m), or uniform in hole_radius ± hole_radius_spread. They are a
    thinning of one master process (_draw_holes): a higher density keeps every hole of a lower one. A point of
    the strip is then covered with probability 1 - exp(-n π <a²>), and this is the expected share of
    grains removed. It models the paper's "occasional big defect on the surface" that traps small
    balls in regime B (Henrique et al., PRE 57, 4743, Conclusion). The holes have their own random
    stream, so the packing is the one drawn without them; at 0 (the default) nothing is drawn and the
    bed is bit for bit the one without holes. attrs record holes_per_cm2, hole_radius (m),
    hole_radius_spread (m), n_holes (disks drawn over the extended window) and
    grains_removed_fraction (removed share of the relaxed base layer's grains).
    """
    length = _check_positive("length", length)
    width = _check_positive("width", width)
    r_min = _check_positive("r_min", r_min)
    r_max = _check_positive("r_max", r_max)
    if r_min > r_max:
        raise ValueError(f"generate: r_min = {r_min!r} exceeds r_max = {r_max!r} (need r_min <= r_max)")
    if width < 4 * r_max:
        raise ValueError(f"generate: width = {width!r} m is narrower than two of the largest grains"
                         f" (need width >= 4 r_max = {4 * r_max!r} m)")
    if length < 4 * r_max:
        raise ValueError(f"generate: length = {length!r} m is shorter than two of the largest grains"
                         f" (need length >= 4 r_max = {4 * r_max!r} m)")
    fraction = float(fraction)
    if not (0 < fraction <= _MAX_FRACTION):
        raise ValueError(f"generate: fraction = {fraction!r} is outside (0, {_MAX_FRACTION}]"
                         " (random disk packings jam near 0.84)")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"generate: seed = {seed!r} must be a non-negative integer")
    height_jitter = float(height_jitter)
    if not (0 <= height_jitter <= r_min):
        raise ValueError(f"generate: height_jitter = {height_jitter!r} m is outside [0, r_min = {r_min!r}]"
                         " (a grain's centre stays at or above the base)")
    second_layer_fraction = float(second_layer_fraction)
    if not (0 <= second_layer_fraction <= _MAX_SECOND_LAYER):
        raise ValueError(f"generate: second_layer_fraction = {second_layer_fraction!r} is outside"
                         f" [0, {_MAX_SECOND_LAYER}] (a sparse second layer)")
    holes = _check_holes(holes_per_cm2, hole_radius, hole_radius_spread, width)

    x, y, z, r = _draw_grains(int(seed), length, width, r_min, r_max, fraction, height_jitter)
    if r.size == 0:
        raise ValueError(f"generate: fraction = {fraction!r} gives no grain on a {length} m x {width} m strip")

    from incline._beds_kernel import _relax  # here: a job that only reads a bed need not load numba

    # Relax in units of the mean radius, with grains in x order so that neighbours sit close in memory.
    order = np.argsort(x, kind="stable")
    x, y, r, z = x[order], y[order], r[order], z[order]
    scale = float(np.mean(r))
    xs, ys = x / scale, y / scale
    status, steps, worst = _relax(xs, ys, r / scale + _MARGIN / 2, length / scale, width / scale,
                                  _MARGIN / 2, _MAX_STEPS)
    if status != 0:
        why = "stalled (jammed)" if status == 2 else "ran out of steps"
        raise RuntimeError(f"generate: relaxation {why} after {steps} steps with an overlap of"
                           f" {worst * scale:.3g} m left, at fraction = {fraction}: random disk packings"
                           " jam near 0.84 (0.83 relaxes; 0.84 often does not): lower the fraction")
    x, y = xs * scale, np.mod(ys * scale, width)
    order = np.argsort(x, kind="stable")
    hole_attrs = {}
    if holes is not None:
        centres, radii = _draw_holes(int(seed), length, width, *holes)
        keep = np.empty(x.size, bool)
        keep[order] = ~_in_holes(x[order], y[order], centres, radii, width)
        hole_attrs = dict(holes_per_cm2=holes[0], hole_radius=holes[1], hole_radius_spread=holes[2],
                          n_holes=int(radii.size), grains_removed_fraction=float(1 - np.mean(keep)))
        x, y, z, r = x[keep], y[keep], z[keep], r[keep]
        order = np.argsort(x, kind="stable")
    mono = make_bed(x[order], y[order], r[order], z=z[order], length=length, width=width,
                    seed=int(seed)).assign_attrs(**hole_attrs)
    if second_layer_fraction == 0:
        return mono

    # Its own stream, so that the base layer is the same with or without a second layer.
    rng2 = _stream(seed, "second_layer")
    top = _second_layer(rng2, x, y, z, r, length, width, r_min, r_max, second_layer_fraction)
    x, y, z, r = (np.concatenate([a, b]) for a, b in zip((x, y, z, r), top, strict=True))
    order = np.argsort(x, kind="stable")
    bed = make_bed(x[order], y[order], r[order], z=z[order], length=length, width=width, seed=int(seed))
    return bed.assign_attrs(fraction=mono.attrs["fraction"], **hole_attrs,
                            second_layer_fraction=float(np.sum(np.pi * top[3]**2) / (length * width)))


def _check_holes(holes_per_cm2, hole_radius, hole_radius_spread, width):
    """(density per cm², radius m, spread m) of the holes, or None when there are none."""
    density = float(holes_per_cm2)
    if not (np.isfinite(density) and density >= 0):
        raise ValueError(f"generate: holes_per_cm2 = {holes_per_cm2!r} must be a non-negative finite number")
    if density == 0:
        return None
    if density > HOLES_MAX_PER_CM2:
        raise ValueError(f"generate: holes_per_cm2 = {holes_per_cm2!r} exceeds {HOLES_MAX_PER_CM2}, the density"
                         " of the master process whose thinnings the holes are")
    radius = float(hole_radius)
    if not (np.isfinite(radius) and radius > 0):
        raise ValueError(f"generate: hole_radius = {hole_radius!r} must be a positive finite number (m)"
                         f" when holes_per_cm2 = {density!r} > 0")
    spread = float(hole_radius_spread)
    if not (np.isfinite(spread) and 0 <= spread < radius):
        raise ValueError(f"generate: hole_radius_spread = {hole_radius_spread!r} m is outside"
                         f" [0, hole_radius = {radius!r}) (a hole's radius stays positive)")
    if 2 * (radius + spread) >= width:
        raise ValueError(f"generate: hole_radius + hole_radius_spread = {radius + spread!r} m is not below"
                         f" width / 2 = {width / 2!r} m (a hole must not wrap onto itself across y)")
    return density, radius, spread


def _draw_holes(seed, length, width, per_cm2, radius, spread):
    """Centres (k, 2) and radii (k,) of a Boolean model's disks over [-width/2, length + width/2) x [0, width).

    The disks are a thinning of one master process, the same for every density and radius: Poisson
    candidate centres at HOLES_MAX_PER_CM2 over a window fixed by the strip alone, each with two uniform
    marks. A density keeps the candidates whose first mark lies below per_cm2 / HOLES_MAX_PER_CM2 (so a
    higher density keeps every hole of a lower one), and the second mark sets the radius in
    radius ± spread. The window reaches width/2 past both ends, more than any allowed hole radius.
    """
    rng = _stream(seed, "holes")
    reach = width / 2
    k = int(rng.poisson(HOLES_MAX_PER_CM2 * 1e4 * (length + 2 * reach) * width))
    x, y, keep, size = rng.random((4, k))
    kept = keep < per_cm2 / HOLES_MAX_PER_CM2
    centres = np.column_stack([-reach + x[kept] * (length + 2 * reach), y[kept] * width])
    radii = radius + spread * (2 * size[kept] - 1) if spread > 0 else np.full(int(kept.sum()), radius)
    return centres, radii


def _in_holes(x, y, centres, radii, width):
    """Whether each point (x sorted ascending) lies strictly inside a disk, nearest image in y."""
    inside = np.zeros(x.size, bool)
    start = np.searchsorted(x, centres[:, 0] - radii, side="left")
    stop = np.searchsorted(x, centres[:, 0] + radii, side="right")
    for (cx, cy), a, i, j in zip(centres, radii, start, stop, strict=True):
        dx = x[i:j] - cx
        dy = y[i:j] - cy
        dy -= width * np.round(dy / width)
        inside[i:j] |= dx**2 + dy**2 < a**2
    return inside


def _second_layer(rng, x, y, z, r, length, width, r_min, r_max, share):
    """Grains of radius uniform in [r_min, r_max], each resting on three base grains of one Delaunay
    triangle of the base centres: the upper point at distance r_i + r from the three centres, with its
    projection inside the triangle (it stays under gravity normal to the base), clear of the base
    plane and of every other grain. Pockets are visited in random order and filled greedily until the
    grains' projected area reaches `share` of the strip; returns (x, y, z, r) of the new grains.
    """
    # imported here: scipy.spatial takes 0.3 s to load, and the jobs that only read a bed need none of it
    from scipy.spatial import Delaunay, cKDTree

    n = x.size
    band = min(width / 2, 10 * r_max)
    low, high = y < band, y >= width - band
    index = np.concatenate([np.arange(n), np.flatnonzero(low), np.flatnonzero(high)])
    px = x[index]
    py = np.concatenate([y, y[low] + width, y[high] - width])
    tri = Delaunay(np.column_stack([px, py])).simplices
    keep = (np.mean(py[tri], axis=1) >= 0) & (np.mean(py[tri], axis=1) < width)   # each pocket once
    tri = tri[keep]
    tri = tri[rng.permutation(tri.shape[0])]
    radius = rng.uniform(r_min, r_max, tri.shape[0])

    p = [np.column_stack([px[tri[:, k]], py[tri[:, k]], z[index[tri[:, k]]]]) for k in range(3)]
    reach = [r[index[tri[:, k]]] + radius for k in range(3)]
    centre = _rest_on_three(p, reach)
    ok = np.all(np.isfinite(centre), axis=1)
    centre[~ok] = 0.0
    # Barycentric coordinates of the projection: all non-negative when it lies inside the triangle.
    a, b, c = (q[:, :2] for q in p)
    det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    u = ((centre[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (centre[:, 1] - a[:, 1])) / det
    v = ((b[:, 0] - a[:, 0]) * (centre[:, 1] - a[:, 1]) - (centre[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])) / det
    ok &= (u >= 0) & (v >= 0) & (u + v <= 1)
    ok &= centre[:, 2] >= radius                                   # clear of the base plane
    ok &= (centre[:, 0] >= radius) & (centre[:, 0] <= length - radius)
    centre, radius = centre[ok], radius[ok]
    centre[:, 1] = np.mod(centre[:, 1], width)

    base = cKDTree(np.column_stack([x, y]), boxsize=[0.0, width])
    clear = np.ones(radius.size, bool)
    near = base.query_ball_point(centre[:, :2], r=2 * r_max)
    slack = 1e-12                                                  # the three supports touch exactly
    for k, grains in enumerate(near):
        grains = np.asarray(grains, dtype=np.int64)
        d = np.column_stack([x[grains], y[grains], z[grains]]) - centre[k]
        d[:, 1] -= width * np.round(d[:, 1] / width)
        clear[k] = np.all(np.linalg.norm(d, axis=1) >= r[grains] + radius[k] - slack)
    centre, radius = centre[clear], radius[clear]

    # Greedy in the random order: a pocket is taken unless it overlaps one already taken.
    tree = cKDTree(centre[:, :2], boxsize=[0.0, width])
    target = share * length * width
    taken, area = [], 0.0
    blocked = np.zeros(radius.size, bool)
    for k in range(radius.size):
        if area >= target:
            break
        if blocked[k]:
            continue
        taken.append(k)
        area += np.pi * radius[k]**2
        others = np.asarray(tree.query_ball_point(centre[k, :2], r=2 * r_max), dtype=np.int64)
        d = centre[others] - centre[k]
        d[:, 1] -= width * np.round(d[:, 1] / width)
        blocked[others[np.linalg.norm(d, axis=1) < radius[others] + radius[k]]] = True
    if area < target:
        raise ValueError(f"generate: second_layer_fraction = {share!r} is more than this bed's pockets hold"
                         f" (reached {area / (length * width):.3g})")
    taken = np.asarray(taken, dtype=np.int64)
    return centre[taken, 0], centre[taken, 1], centre[taken, 2], radius[taken]


def _rest_on_three(p, reach):
    """The upper point at distances reach[k] from the points p[k] (rows: one triple each); NaN where
    none exists (the pocket is too wide or too narrow for the grain to touch all three)."""
    p1, p2, p3 = p
    s1, s2, s3 = reach
    e21 = p2 - p1
    d = np.linalg.norm(e21, axis=1)
    ex = e21 / d[:, None]
    e31 = p3 - p1
    i = np.sum(ex * e31, axis=1)
    ey = e31 - i[:, None] * ex
    j = np.linalg.norm(ey, axis=1)
    ey /= j[:, None]
    ez = np.cross(ex, ey)
    ez *= np.sign(ez[:, 2])[:, None]                           # the solution above the supports
    a = (s1**2 - s2**2 + d**2) / (2 * d)
    b = (s1**2 - s3**2 + i**2 + j**2 - 2 * i * a) / (2 * j)
    h2 = s1**2 - a**2 - b**2
    with np.errstate(invalid="ignore"):
        h = np.where(h2 >= 0, np.sqrt(h2), np.nan)
    return p1 + a[:, None] * ex + b[:, None] * ey + h[:, None] * ez


def _stream(seed, name):
    """The bed's random stream `name`: its own spawn key of the seed, so each stream is one fixed
    sequence whatever the other parameters are."""
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(_STREAMS[name],)))


def _draw_grains(seed, length, width, r_min, r_max, fraction, height_jitter):
    """(x, y, z, r) of the grains before relaxation, each from per-grain uniforms fixed by the seed.

    Grain i has three marks, the i-th of three streams: u_r sets its radius r_min + u_r (r_max − r_min),
    (u_x, u_y) its start position and u_z its sinking u_z · height_jitter. The count is the number of
    grains, in order, whose disks cover fraction × area (_radii). A step of the radii, the jitter or the
    fraction so keeps every grain's marks; what still changes is the count and the relaxation's result.
    """
    area = length * width * fraction
    cap = int(area / (np.pi * r_min**2)) + 16              # no more grains than this can be needed
    r = _radii(_stream(seed, "radius").random(cap), area, r_min, r_max)
    n = r.size
    u_x, u_y = _stream(seed, "position").random((cap, 2))[:n].T
    u_z = _stream(seed, "height").random(cap)[:n]
    x = r + u_x * (length - 2 * r)
    return x, u_y * width, r - u_z * height_jitter, r


def _radii(u, area, r_min, r_max):
    """Radii r_min + u (r_max − r_min) of the first grains whose disks cover `area`, the total adjusted
    to hit it exactly (a monodisperse bed takes the nearest whole number of grains)."""
    if r_min == r_max:
        return np.full(int(round(area / (np.pi * r_min**2))), r_min)
    r = r_min + u * (r_max - r_min)
    covered = np.cumsum(np.pi * r**2)
    n = int(np.searchsorted(covered, area))   # grains 0..n-1 cover less than area; grain n completes it
    short = (area - (covered[n - 1] if n else 0.0)) / np.pi      # r**2 the last grain must supply
    if short >= r_min**2:
        r = r[:n + 1].copy()
        r[n] = np.sqrt(short)
        return r
    # The remainder is smaller than the smallest grain: spread it over the last grains instead.
    r = r[:n].copy()
    room = r_max**2 - r[::-1]**2
    filled = np.cumsum(room)
    k = int(np.searchsorted(filled, short)) + 1
    grow = room[:k].copy()
    grow[-1] -= filled[k - 1] - short
    r[n - k:] = np.sqrt(r[n - k:]**2 + grow[::-1])
    return r


# --- files ------------------------------------------------------------------------------------

def save(bed, path):
    """Write a bed to netCDF4 (zlib), atomically."""
    encoding = {name: {"zlib": True, "complevel": 4} for name in bed.data_vars}
    with output.atomic(path) as tmp:
        bed.to_netcdf(tmp, format="NETCDF4", engine="netcdf4", encoding=encoding)


def load(path):
    """Read a bed written by save, fully into memory (the file is closed on return)."""
    return inputs.load_netcdf(path, "bed", ("x", "y", "z", "r"))
