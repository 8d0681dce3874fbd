"""Quick random beds for dem3d's tests and benchmarks, until beds.generate is there to use.

A triangular lattice at the spacing that gives the target area fraction, with random radii in
[r_min, r_max] and random displacements, then pushed apart pair by pair until no disks overlap
(periodic in both directions while relaxing). It is less disordered than a relaxed soft-disk
packing, which is good enough for engine tests; the experiments' beds come from incline.beds.
"""
import math

import numpy as np
from scipy.spatial import cKDTree

from incline import beds


def random_bed(length, width, r_min, r_max, fraction=0.8, seed=0, height_jitter=0.0, iterations=400):
    rng = np.random.default_rng(seed)
    mean_r2 = (r_max**3 - r_min**3) / (3 * (r_max - r_min)) if r_max > r_min else r_min**2
    a = math.sqrt(math.pi * mean_r2 / (fraction * math.sqrt(3) / 2))
    nrow = max(1, int(round(width / (a * math.sqrt(3) / 2))))
    ncol = max(1, int(round(length / a)))
    i, j = np.meshgrid(np.arange(ncol), np.arange(nrow), indexing="ij")
    x = (i + 0.5 * (j % 2)).ravel() * a * length / (ncol * a)
    y = (j.ravel() + 0.5) * width / nrow
    n = x.size
    r = rng.uniform(r_min, r_max, n)
    x = np.mod(x + rng.uniform(-0.5, 0.5, n) * a, length)
    y = np.mod(y + rng.uniform(-0.5, 0.5, n) * a, width)
    box = np.array([length, width])
    for _ in range(iterations):
        pts = np.column_stack([x, y])
        tree = cKDTree(pts, boxsize=box)
        pairs = tree.query_pairs(2 * r_max, output_type="ndarray")
        if pairs.size == 0:
            break
        d = pts[pairs[:, 1]] - pts[pairs[:, 0]]
        d -= box * np.round(d / box)
        dist = np.hypot(d[:, 0], d[:, 1])
        over = r[pairs[:, 0]] + r[pairs[:, 1]] - dist
        hit = over > 0
        if not np.any(hit):
            break
        pairs, d, dist, over = pairs[hit], d[hit], dist[hit], over[hit]
        push = (0.5 * over * 1.01 + 1e-9 * r_max) / np.maximum(dist, 1e-12)
        dx = np.zeros((n, 2))
        np.add.at(dx, pairs[:, 0], -d * push[:, None])
        np.add.at(dx, pairs[:, 1], d * push[:, None])
        x = np.mod(x + dx[:, 0], length)
        y = np.mod(y + dx[:, 1], width)
    z = r - rng.uniform(0.0, height_jitter, n) if height_jitter > 0 else r
    return beds.make_bed(x, y, r, z=z, length=length, width=width, seed=seed)
