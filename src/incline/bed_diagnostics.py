"""What a bed looks like: packing fraction, g(r), hexatic order ψ6, empty circles and roughness.

Public: diagnose.
Works on a bed Dataset (incline.beds): periodic in y with period `width`, open in x on [0, length].
Neighbours for ψ6 and the probe points for empty circles both come from one Delaunay triangulation of
the grain centres, made periodic in y by copying a band of grains across each edge.
"""
import numpy as np
import xarray as xr
from scipy.spatial import Delaunay, cKDTree


def diagnose(bed, n_bins=60, r_range=None, n_transects=64, contact_gap=0.05):
    """Diagnostics of a bed as an xarray.Dataset (SI units, a `units` attr on every variable).

    The in-plane measures are of the base layer (grains with z <= r); grains of a second layer
    only enter attrs n_second_layer, second_layer_fraction, max_overlap_3d and the top heights.

    - `fraction`: the achieved in-plane area fraction, sum(π r²) / (length width).
    - `g_r` on `r_bin` (bin centres, m): radial distribution of centres up to `r_range` (default five
      mean diameters, at most width/2), counted around grains at least `r_range` from the open x ends
      (so no shell is cut by them) and normalised by the mean density of the strip.
    - `psi6_local` on `grain`: |ψ6| of each grain over its Delaunay neighbours, with
      `psi6_orientation` (degree, arg ψ6 / 6); `psi6_global` = |⟨ψ6⟩| over all grains.
    - `empty_circle_radius` on `circle`: at each Delaunay circumcentre at least one mean diameter from
      the x ends, the radius of the largest circle centred there that touches no grain (distance to
      the nearest grain surface; non-positive values, circumcentres covered by a grain, are dropped);
      `empty_circle_count` on `circle_bin` is their histogram.
    - `void_radius` on `void`: one radius per void, the largest of its empty circles. Adjacent Delaunay
      triangles whose empty circles hold each other's centre (the larger one holds the smaller one's)
      are one void: maximal-ball clustering (Silin & Patzek, Physica A 371, 336 (2006); Dong & Blunt,
      PRE 80, 036307 (2009)), so a hole of radius a spanned by many triangles counts once, at about
      a - r. A void belongs to the strip if its largest circle's centre does (y in [0, width), x at
      least one mean diameter from the ends); `void_count` on `void_bin` is their histogram.
    - roughness along the slope: `transect_gap` on `gap`, the lengths of the uncovered stretches along
      `n_transects` lines of constant y, and `line_coverage`, the covered share of those lines (the
      1D coverage a ball rolling straight downhill meets).
    attrs: n_grains, psi6_local_mean, psi6_ordered_share (share of grains with |ψ6| > 0.9, locally
    hexagonal), mean Delaunay neighbours, mean near-contacts (pairs with a gap below
    `contact_gap` mean diameters), max_overlap (m; largest r_i + r_j - d over pairs and periodic
    images, negative when every pair has a gap), min_gap, max_wall_overlap (m), radius mean and
    coefficient of variation, top-height mean and standard deviation (m), and the same summary of the
    other variables; max_overlap_3d (m) is the largest overlap of spheres over all grains.
    """
    every = {name: np.asarray(bed[name].values, dtype=np.float64) for name in ("x", "y", "z", "r")}
    length, width = float(bed.attrs["length"]), float(bed.attrs["width"])
    if n_bins < 1 or int(n_bins) != n_bins:
        raise ValueError(f"diagnose: n_bins = {n_bins!r} must be a positive integer")
    if n_transects < 1 or int(n_transects) != n_transects:
        raise ValueError(f"diagnose: n_transects = {n_transects!r} must be a positive integer")
    # The base layer rests on (or is sunk into) the base; grains higher up form the second layer.
    base = every["z"] <= every["r"] * (1 + 1e-12)
    x, y, z, r = (every[name][base] for name in ("x", "y", "z", "r"))
    if x.size < 3:
        raise ValueError(f"diagnose: the bed has {x.size} base grains; diagnostics need at least 3")
    n = x.size
    diameter = 2 * float(np.mean(r))
    if r_range is None:
        r_range = 5 * diameter
    r_range = float(min(r_range, width / 2))
    if not r_range > 0:
        raise ValueError(f"diagnose: r_range = {r_range!r} must be positive (m)")
    points = np.column_stack([x, np.mod(y, width)])
    tree = cKDTree(points, boxsize=[0.0, width])

    fraction = float(np.sum(np.pi * r**2) / (length * width))
    r_edges, g_r = _radial_distribution(tree, points, length, width, r_range, int(n_bins))
    overlap = _pair_overlaps(tree, r)
    neighbours, triangulation = _delaunay(points, width)
    psi6, orientation, mean_neighbours = _psi6(points, neighbours, width)
    centre, clearance = _clearances(r, tree, triangulation, length, width, diameter)
    circles = clearance[(centre[:, 1] >= 0) & (centre[:, 1] < width) & (clearance > 0)]
    voids = _voids(triangulation[0], centre, clearance, width)
    gaps, coverage = _transects(x, np.mod(y, width), r, length, width, int(n_transects))

    c_edges = np.linspace(0.0, max(float(circles.max()) if circles.size else diameter, 1e-12),
                          int(n_bins) + 1)
    counts, _ = np.histogram(circles, bins=c_edges)
    v_edges = np.linspace(0.0, max(float(voids.max()) if voids.size else diameter, 1e-12), int(n_bins) + 1)
    void_counts, _ = np.histogram(voids, bins=v_edges)
    contacts = 2.0 * np.count_nonzero(overlap > -contact_gap * diameter) / n
    wall = float(np.max(np.maximum(r - x, x + r - length)))
    psi6_global = float(np.abs(np.mean(psi6 * np.exp(6j * np.deg2rad(orientation)))))
    top = every["z"] + every["r"]
    psi6_all = np.full(base.size, np.nan)
    psi6_all[base] = psi6
    orientation_all = np.full(base.size, np.nan)
    orientation_all[base] = orientation
    upper = ~base
    overlap_3d = _overlaps_3d(every, width)

    ds = xr.Dataset(
        {
            "fraction": ((), fraction, {"units": "1", "long_name": "in-plane area fraction"}),
            "g_r": ("r_bin", g_r, {"units": "1", "long_name": "radial distribution of grain centres"}),
            "psi6_local": ("grain", psi6_all,
                           {"units": "1", "long_name": "local hexatic order |psi6| (NaN off the base layer)"}),
            "psi6_orientation": ("grain", orientation_all,
                                 {"units": "degree", "long_name": "local hexatic orientation, arg(psi6)/6"}),
            "psi6_global": ((), psi6_global, {"units": "1", "long_name": "global hexatic order |<psi6>|"}),
            "empty_circle_radius": ("circle", circles,
                                    {"units": "m", "long_name": "largest empty circle at a Delaunay circumcentre"}),
            "empty_circle_count": ("circle_bin", counts.astype(np.int64),
                                   {"units": "1", "long_name": "histogram of empty_circle_radius"}),
            "void_radius": ("void", voids, {"units": "m", "long_name": "largest empty circle of a void"}),
            "void_count": ("void_bin", void_counts.astype(np.int64),
                           {"units": "1", "long_name": "histogram of void_radius"}),
            "transect_gap": ("gap", gaps, {"units": "m", "long_name": "uncovered stretch along a line of constant y"}),
            "line_coverage": ((), coverage, {"units": "1", "long_name": "covered share of lines of constant y"}),
        },
        coords={
            "r_bin": ("r_bin", 0.5 * (r_edges[1:] + r_edges[:-1]),
                      {"units": "m", "long_name": "centre distance (bin centre)"}),
            "circle_bin": ("circle_bin", 0.5 * (c_edges[1:] + c_edges[:-1]),
                           {"units": "m", "long_name": "empty circle radius (bin centre)"}),
            "void_bin": ("void_bin", 0.5 * (v_edges[1:] + v_edges[:-1]),
                         {"units": "m", "long_name": "void radius (bin centre)"}),
        },
        attrs=dict(
            n_grains=int(base.size),
            n_second_layer=int(np.count_nonzero(upper)),
            second_layer_fraction=float(np.sum(np.pi * every["r"][upper]**2) / (length * width)),
            fraction=fraction,
            psi6_global=psi6_global,
            psi6_local_mean=float(np.mean(psi6)),
            psi6_ordered_share=float(np.mean(psi6 > 0.9)),
            mean_delaunay_neighbours=mean_neighbours,
            mean_near_contacts=float(contacts),
            contact_gap=f"{contact_gap} mean diameters",
            max_overlap=float(overlap.max()) if overlap.size else -np.inf,
            min_gap=float(-overlap.max()) if overlap.size else np.inf,
            max_wall_overlap=wall,
            max_overlap_3d=overlap_3d,
            radius_mean=float(np.mean(r)),
            radius_cv=float(np.std(r) / np.mean(r)),
            top_height_mean=float(np.mean(top)),
            top_height_std=float(np.std(top)),
            line_coverage=coverage,
            transect_gap_mean=float(np.mean(gaps)) if gaps.size else 0.0,
            empty_circle_radius_mean=float(np.mean(circles)) if circles.size else 0.0,
            empty_circle_radius_max=float(np.max(circles)) if circles.size else 0.0,
            n_voids=int(voids.size),
            void_radius_mean=float(np.mean(voids)) if voids.size else 0.0,
            void_radius_max=float(np.max(voids)) if voids.size else 0.0,
            g_r_interior=f"reference grains with x in [{r_range:.6g}, {length - r_range:.6g}] m",
            empty_circle_method="distance to the nearest grain surface at Delaunay circumcentres of the centres",
            units_of_attrs="lengths in m, fractions and orders dimensionless",
        ),
    )
    ds["r_bin"].attrs["bin_width"] = float(r_edges[1] - r_edges[0])
    return ds


def _radial_distribution(tree, points, length, width, r_range, n_bins):
    edges = np.linspace(0.0, r_range, n_bins + 1)
    inside = (points[:, 0] >= r_range) & (points[:, 0] <= length - r_range)
    n_ref = int(np.count_nonzero(inside))
    if n_ref == 0:
        return edges, np.full(n_bins, np.nan)
    reference = cKDTree(points[inside], boxsize=[0.0, width])
    cumulative = reference.count_neighbors(tree, edges).astype(np.float64)
    shells = np.diff(cumulative)            # the zero-distance self pairs cancel here
    density = points.shape[0] / (length * width)
    return edges, shells / (n_ref * density * np.pi * np.diff(edges**2))


def _overlaps_3d(every, width):
    """Largest r_i + r_j - |c_i - c_j| over all grain pairs in 3D, periodic in y."""
    c = np.column_stack([every["x"], np.mod(every["y"], width), every["z"]])
    tree = cKDTree(c, boxsize=[0.0, width, 0.0])
    pairs = tree.query_pairs(2 * float(every["r"].max()), output_type="ndarray")
    if pairs.size == 0:
        return -np.inf
    d = c[pairs[:, 1]] - c[pairs[:, 0]]
    d[:, 1] -= width * np.round(d[:, 1] / width)
    return float(np.max(every["r"][pairs[:, 0]] + every["r"][pairs[:, 1]] - np.linalg.norm(d, axis=1)))


def _pair_overlaps(tree, r):
    pairs = tree.query_pairs(2 * float(r.max()) * 1.5, output_type="ndarray")
    if pairs.size == 0:
        return np.empty(0)
    d = _separation(tree.data[pairs[:, 0]], tree.data[pairs[:, 1]], tree.boxsize[1])
    return r[pairs[:, 0]] + r[pairs[:, 1]] - np.hypot(d[:, 0], d[:, 1])


def _separation(a, b, width):
    d = b - a
    d[:, 1] -= width * np.round(d[:, 1] / width)
    return d


def _delaunay(points, width):
    """Delaunay triangulation of the centres plus copies of a band across each y edge.

    Returns ((edges, extended, origin), (triangulation, extended)): edges are directed pairs from a
    grain i < n to a point of `extended` (the centres, then the copies), and origin[k] is the grain
    that extended point k copies.
    """
    n = points.shape[0]
    band = min(width / 2, 8 * np.sqrt(width * np.ptp(points[:, 0]) / n))   # eight mean spacings
    low = points[:, 1] < band
    high = points[:, 1] >= width - band
    extended = np.vstack([points, points[low] + [0.0, width], points[high] - [0.0, width]])
    origin = np.concatenate([np.arange(n), np.flatnonzero(low), np.flatnonzero(high)])
    tri = Delaunay(extended)
    s = tri.simplices
    edges = np.concatenate([s[:, [0, 1]], s[:, [1, 2]], s[:, [2, 0]],
                            s[:, [1, 0]], s[:, [2, 1]], s[:, [0, 2]]])
    edges = edges[edges[:, 0] < n]
    # unique rows in lexicographic order, through a sorted 1-D key (np.unique hashes it: ten times slower)
    m = np.int64(extended.shape[0])
    key = np.sort(edges[:, 0].astype(np.int64) * m + edges[:, 1])
    key = key[np.concatenate([[True], key[1:] != key[:-1]])]
    edges = np.stack([key // m, key % m], axis=1)
    return (edges, extended, origin), (tri, extended)


def _psi6(points, neighbours, width):
    edges, extended, origin = neighbours
    n = points.shape[0]
    d = extended[edges[:, 1]] - extended[edges[:, 0]]
    bond = np.exp(6j * np.arctan2(d[:, 1], d[:, 0]))
    count = np.bincount(edges[:, 0], minlength=n)
    total = (np.bincount(edges[:, 0], weights=bond.real, minlength=n)
             + 1j * np.bincount(edges[:, 0], weights=bond.imag, minlength=n))
    psi = total / np.maximum(count, 1)
    return np.abs(psi), np.rad2deg(np.angle(psi)) / 6, float(np.mean(count))


def _clearances(r, tree, triangulation, length, width, diameter):
    """Each Delaunay triangle's circumcentre and the clearance there: the distance to the nearest grain
    surface, -inf for centres within one mean diameter of the x ends. One query serves the empty
    circles (the centres in the strip) and the voids (every centre, its copies across the edge too)."""
    tri, extended = triangulation
    s = tri.simplices
    centre = _circumcentres(*(extended[s[:, k]] for k in range(3)))
    node = (centre[:, 0] >= diameter) & (centre[:, 0] <= length - diameter)
    clearance = np.full(s.shape[0], -np.inf)
    if np.any(node):
        k = min(8, r.size)
        query = np.column_stack([centre[node, 0], np.mod(centre[node, 1], width)])
        distance, index = tree.query(query, k=k)
        distance, index = distance.reshape(len(query), k), index.reshape(len(query), k)
        clearance[node] = np.min(distance - r[index], axis=1)
    return centre, clearance


def _voids(tri, centre, clearance, width):
    """The largest empty circle of each void (maximal-ball clusters of Delaunay triangles; see diagnose)."""
    s = tri.simplices
    node = clearance > 0
    if not np.any(node):
        return np.empty(0)
    # Triangle pairs across each shared edge, both of them open, joined where the bigger circle holds
    # the other centre.
    a = np.repeat(np.arange(s.shape[0]), 3)
    b = tri.neighbors.ravel()
    pair = (b >= 0) & (a < b)
    a, b = a[pair], b[pair]
    pair = node[a] & node[b]
    a, b = a[pair], b[pair]
    joined = np.hypot(*(centre[a] - centre[b]).T) < np.maximum(clearance[a], clearance[b])
    a, b = a[joined], b[joined]
    label = _components(s.shape[0], a, b)
    # Per void, its largest circle: sort by clearance and take the first of each label.
    open_ = np.flatnonzero(node)
    open_ = open_[np.lexsort((-clearance[open_], label[open_]))]
    first = open_[np.concatenate([[True], label[open_][1:] != label[open_][:-1]])]
    # A void across the periodic edge is seen twice (once through the copies): keep the one whose
    # largest circle is centred in the strip.
    first = first[(centre[first, 1] >= 0) & (centre[first, 1] < width)]
    return np.sort(clearance[first])


def _components(n, a, b):
    """Connected-component labels of n nodes joined by the edges (a, b)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    graph = coo_matrix((np.ones(a.size), (a, b)), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def _circumcentres(a, b, c):
    b, c = b - a, c - a
    d = 2 * (b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0])
    b2, c2 = np.sum(b**2, axis=1), np.sum(c**2, axis=1)
    ux = (c[:, 1] * b2 - b[:, 1] * c2) / d
    uy = (b[:, 0] * c2 - c[:, 0] * b2) / d
    return a + np.column_stack([ux, uy])


def _transects(x, y, r, length, width, n_transects):
    """Uncovered stretches of x in [0, length] along lines y = (k + 1/2) width / n_transects."""
    gaps, covered = [], 0.0
    for y0 in (np.arange(n_transects) + 0.5) * width / n_transects:
        dy = y - y0
        dy -= width * np.round(dy / width)
        hit = np.abs(dy) < r
        half = np.sqrt(r[hit]**2 - dy[hit]**2)
        start, end = np.clip(x[hit] - half, 0, length), np.clip(x[hit] + half, 0, length)
        order = np.argsort(start)
        start, end = start[order], end[order]
        reach = np.maximum.accumulate(end) if end.size else end
        # a gap opens wherever the next chord starts beyond everything covered so far
        open_from = np.concatenate([[0.0], reach])
        open_to = np.concatenate([start, [length]])
        gap = open_to - open_from
        gaps.append(gap[gap > 0])
        covered += length - float(np.sum(gap[gap > 0]))
    gaps = np.concatenate(gaps) if gaps else np.empty(0)
    return gaps, covered / (n_transects * length)
