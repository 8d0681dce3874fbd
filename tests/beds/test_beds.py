"""Bed generation: fraction, no overlap (periodic images included), no crystalline order, seeds, files."""
import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy import stats
from scipy.spatial import cKDTree

from incline import beds

SAND = dict(r_min=0.20e-3, r_max=0.25e-3, fraction=0.80)


@pytest.fixture(scope="module")
def sand_patch():
    """A 5 cm x 1 cm patch of the sand bed (about 2 500 grains)."""
    return beds.generate(0.05, 0.01, seed=7, **SAND)


@pytest.fixture(scope="module")
def sand_strip():
    """A 20 cm x 1 cm strip of the sand bed (about 10 000 grains), for the order statistics."""
    return beds.generate(0.20, 0.01, seed=11, **SAND)


def worst_overlap(bed):
    """Largest r_i + r_j - d over all pairs, periodic images in y found by explicit copies (not boxsize)."""
    x, y, r, w = bed.x.values, bed.y.values, bed.r.values, bed.width
    copies = np.concatenate([np.column_stack([x, y + shift]) for shift in (-w, 0.0, w)])
    radius = np.tile(r, 3)
    tree = cKDTree(copies)
    pairs = tree.query_pairs(2 * r.max(), output_type="ndarray")
    pairs = pairs[(pairs[:, 0] // r.size == 1) | (pairs[:, 1] // r.size == 1)]   # one end in the strip
    d = np.linalg.norm(copies[pairs[:, 0]] - copies[pairs[:, 1]], axis=1)
    return float(np.max(radius[pairs[:, 0]] + radius[pairs[:, 1]] - d)) if pairs.size else -np.inf


def psi6_six_nearest(bed):
    """|<psi6>| with each grain's six nearest centres as its neighbours (independent of bed_diagnostics)."""
    points = np.column_stack([bed.x.values, bed.y.values])
    tree = cKDTree(points, boxsize=[0.0, bed.width])
    _, index = tree.query(points, k=7)
    d = points[index[:, 1:]] - points[:, None, :]
    d[..., 1] -= bed.width * np.round(d[..., 1] / bed.width)
    local = np.mean(np.exp(6j * np.arctan2(d[..., 1], d[..., 0])), axis=1)
    return float(np.abs(np.mean(local))), float(np.mean(np.abs(local)))


def test_fraction_hits_target(sand_patch):
    """The in-plane area fraction sum(pi r^2) / (L W) is the target within 0.005 (here it is exact)."""
    achieved = np.sum(np.pi * sand_patch.r.values**2) / (sand_patch.length * sand_patch.width)
    assert achieved == pytest.approx(0.80, abs=0.005)
    assert sand_patch.fraction == pytest.approx(achieved, rel=1e-12)
    assert sand_patch.sizes["grain"] == pytest.approx(0.05 * 0.01 * 0.8 / (np.pi * 0.050833e-6), rel=0.03)


def test_no_overlap_including_periodic_images(sand_patch):
    """No two grains overlap by more than 1e-9 m, across the y boundary too, and every grain lies in [0, L]."""
    assert worst_overlap(sand_patch) <= 1e-9
    x, r = sand_patch.x.values, sand_patch.r.values
    assert np.all(x - r >= -1e-9) and np.all(x + r <= sand_patch.length + 1e-9)
    assert np.all((sand_patch.y.values >= 0) & (sand_patch.y.values < sand_patch.width))


def test_overlap_check_can_fail():
    """The overlap check sees a pair that overlaps only through the periodic y boundary."""
    bed = beds.make_bed([1e-3, 1.3e-3], [0.1e-3, 1.9e-3], [0.2e-3, 0.2e-3], length=3e-3, width=2e-3)
    assert worst_overlap(bed) == pytest.approx(0.4e-3 - np.hypot(0.3e-3, 0.2e-3), rel=1e-9)


def test_sand_is_not_crystalline(sand_strip):
    """The global hexatic order |<psi6>| of a 10 000-grain strip is below 0.2 (six-nearest neighbours)."""
    psi6_global, _ = psi6_six_nearest(sand_strip)
    assert psi6_global < 0.2


def test_grains_fill_the_strip_evenly(sand_strip):
    """The grain count in ten slices along x and four across y is uniform within 10 % (no pile-up)."""
    counts_x, _ = np.histogram(sand_strip.x.values, bins=10, range=(0, sand_strip.length))
    counts_y, _ = np.histogram(sand_strip.y.values, bins=4, range=(0, sand_strip.width))
    assert np.all(np.abs(counts_x / counts_x.mean() - 1) < 0.1)
    assert np.all(np.abs(counts_y / counts_y.mean() - 1) < 0.1)


def test_radii_are_uniform_between_the_bounds(sand_strip):
    """Radii lie in [r_min, r_max] and pass a Kolmogorov-Smirnov test for uniformity (p > 0.001)."""
    r = sand_strip.r.values
    assert r.min() >= SAND["r_min"] and r.max() <= SAND["r_max"]
    assert stats.kstest(r, stats.uniform(SAND["r_min"], SAND["r_max"] - SAND["r_min"]).cdf).pvalue > 1e-3


def test_grains_rest_on_the_base_without_jitter(sand_patch):
    """With no height jitter every grain touches the base: z = r exactly, and the tops are at 2 r_max at most."""
    np.testing.assert_array_equal(sand_patch.z.values, sand_patch.r.values)
    assert sand_patch.top_height <= 2 * SAND["r_max"]


def test_height_jitter_lowers_grains_uniformly():
    """z = r - u with u uniform in [0, jitter]: u stays in range, its mean is jitter/2 within 5 %, and the
    in-plane layout is the one of the unjittered bed (same seed)."""
    jitter = 0.1e-3
    bed = beds.generate(0.05, 0.01, seed=7, height_jitter=jitter, **SAND)
    drop = bed.r.values - bed.z.values
    assert drop.min() >= 0 and drop.max() <= jitter
    assert np.mean(drop) == pytest.approx(jitter / 2, rel=0.05)
    assert stats.kstest(drop, stats.uniform(0, jitter).cdf).pvalue > 1e-3


def test_same_seed_same_bed_and_file(tmp_path, sand_patch):
    """The same arguments give identical arrays and a byte-identical file; another seed gives another bed."""
    again = beds.generate(0.05, 0.01, seed=7, **SAND)
    for name in ("x", "y", "z", "r"):
        np.testing.assert_array_equal(again[name].values, sand_patch[name].values)
    beds.save(sand_patch, tmp_path / "a.nc")
    beds.save(again, tmp_path / "b.nc")
    assert (tmp_path / "a.nc").read_bytes() == (tmp_path / "b.nc").read_bytes()
    other = beds.generate(0.05, 0.01, seed=8, **SAND)
    assert other.sizes["grain"] != sand_patch.sizes["grain"] or not np.array_equal(other.x, sand_patch.x)


def test_seed_is_stable_across_processes(sand_patch):
    """A fresh interpreter draws the same bed (no dependence on process state or hash randomisation)."""
    code = ("from incline import beds; b = beds.generate(0.05, 0.01, 0.20e-3, 0.25e-3, 0.80, 7);"
            "print(repr(float(b.x.values.sum())), repr(float(b.y.values[123])))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONHASHSEED": "123"}).stdout.split()
    assert float(out[0]) == float(sand_patch.x.values.sum())
    assert float(out[1]) == float(sand_patch.y.values[123])


# sha256 over the grains' x, y, z, r (float64): the beds that 9b4f872's relaxation drew, which the cell list
# allocated once per relaxation (8eba313) draws again. A strip 1.2 mm wide has one cell across (no wrap-around
# in the pair loop), one 4 mm wide several (the wrap-around's cells).
PINNED = {0.0012: "dedcc8b8e1ce5a889bdefc3fdad2d60342aa4158e13c051490fa676e80d94e58",
          0.004: "066ca0a08950f95c226b09caef58cff90b9d9b0ce36fc47e1e0c184e2ffeabc2"}


@pytest.mark.parametrize("width", sorted(PINNED))
def test_a_bed_keeps_its_bytes_across_versions(width):
    """Every result on a bed follows from its bytes: a change to the generator that should keep them must."""
    bed = beds.generate(0.02, width, seed=5, **SAND)
    digest = hashlib.sha256()
    for name in ("x", "y", "z", "r"):
        digest.update(np.ascontiguousarray(bed[name].values, dtype=np.float64).tobytes())
    assert digest.hexdigest() == PINNED[width]


def test_monodisperse_md_bed():
    """1 mm grains (r_min = r_max): equal radii, fraction within 0.005, no overlap, |<psi6>| < 0.2."""
    bed = beds.generate(0.20, 0.02, 0.5e-3, 0.5e-3, 0.80, seed=3)
    assert np.all(bed.r.values == 0.5e-3)
    assert bed.fraction == pytest.approx(0.80, abs=0.005)
    assert worst_overlap(bed) <= 1e-9
    psi6_global, _ = psi6_six_nearest(bed)
    assert psi6_global < 0.2


def test_denser_bed_relaxes():
    """A bed at 0.82, closer to jamming, still relaxes to no overlap at its target fraction."""
    bed = beds.generate(0.03, 0.01, seed=5, r_min=0.20e-3, r_max=0.25e-3, fraction=0.82)
    assert bed.fraction == pytest.approx(0.82, abs=0.005)
    assert worst_overlap(bed) <= 1e-9


def test_small_fraction_and_remainder_spread():
    """A sparse bed keeps every radius in range even when the last grain's share is below r_min's area."""
    for seed in range(20):
        bed = beds.generate(0.01, 0.004, seed=seed, r_min=0.20e-3, r_max=0.25e-3, fraction=0.3)
        assert bed.fraction == pytest.approx(0.3, rel=1e-9)
        assert bed.r.values.min() >= 0.20e-3 * (1 - 1e-12) and bed.r.values.max() <= 0.25e-3 * (1 + 1e-12)


@pytest.mark.parametrize("key, value, word", [
    ("length", 0.0, "length"), ("length", -1.0, "length"), ("width", np.nan, "width"),
    ("r_min", 0.0, "r_min"), ("r_max", -1e-4, "r_max"), ("r_min", 0.3e-3, "r_min"),
    ("fraction", 0.0, "fraction"), ("fraction", 0.85, "fraction"), ("fraction", 1.2, "fraction"),
    ("seed", -1, "seed"), ("seed", 1.5, "seed"), ("height_jitter", -1e-5, "height_jitter"),
    ("height_jitter", 0.3e-3, "height_jitter"), ("width", 0.5e-3, "width"), ("length", 0.5e-3, "length"),
])
def test_bad_arguments_are_named(key, value, word):
    """Every invalid argument raises ValueError whose message names it."""
    kwargs = dict(length=0.01, width=0.004, r_min=0.2e-3, r_max=0.25e-3, fraction=0.8, seed=1)
    kwargs[key] = value
    with pytest.raises(ValueError, match=word):
        beds.generate(**kwargs)


def test_save_load_round_trip(tmp_path, sand_patch):
    """save then load gives the same Dataset (values, units, attrs) and leaves no temporary file."""
    path = tmp_path / "sub" / "sand.nc"
    beds.save(sand_patch, path)
    back = beds.load(path)
    assert back.identical(sand_patch)
    assert back.x.attrs["units"] == "m"
    assert os.listdir(path.parent) == ["sand.nc"]


def test_save_replaces_atomically(tmp_path, sand_patch):
    """Saving over an existing bed replaces it whole; a failed save leaves the old file and no debris."""
    path = tmp_path / "bed.nc"
    small = beds.make_bed([1e-3], [1e-3], [0.2e-3], length=2e-3, width=2e-3)
    beds.save(small, path)
    beds.save(sand_patch, path)
    assert beds.load(path).sizes["grain"] == sand_patch.sizes["grain"]
    broken = sand_patch.assign_attrs(bad=object())
    with pytest.raises(TypeError):
        beds.save(broken, path)
    assert os.listdir(tmp_path) == ["bed.nc"]
    assert beds.load(path).sizes["grain"] == sand_patch.sizes["grain"]


def test_load_missing_file_names_the_path(tmp_path):
    missing = tmp_path / "nowhere.nc"
    with pytest.raises(FileNotFoundError, match="nowhere.nc"):
        beds.load(missing)


@pytest.mark.slow
def test_default_sand_bed_acceptance():
    """The default sand bed (0.5 m x 2 cm, ~50 000 grains) in under 30 s on one core and 1 GB peak memory,
    fraction within 0.005, no overlap beyond 1e-9 m, |<psi6>| < 0.2 (timed in a fresh process, numba
    cache warm; the machine may be shared, so the time is an upper bound of the real cost)."""
    code = (
        "import resource, time\n"
        "from incline import beds\n"
        "beds.generate(0.01, 0.004, 0.20e-3, 0.25e-3, 0.80, 0)  # load the compiled kernels\n"
        "t = time.perf_counter()\n"
        "bed = beds.generate(0.5, 0.02, 0.20e-3, 0.25e-3, 0.80, 0)\n"
        "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
        "beds.save(bed, __import__('sys').argv[1])\n"
    )
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "sand.nc")
        out = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True, check=True,
                             env={**os.environ, "NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"})
        seconds, maxrss_kb = out.stdout.split()
        bed = beds.load(path)
    assert float(seconds) < 30
    assert int(maxrss_kb) * 1024 < 1e9
    assert 45_000 < bed.sizes["grain"] < 55_000
    assert bed.fraction == pytest.approx(0.80, abs=0.005)
    assert worst_overlap(bed) <= 1e-9
    assert psi6_six_nearest(bed)[0] < 0.2


@pytest.fixture(scope="module")
def layered():
    """The sand patch with a sparse second layer covering 5 % of the strip, and its monolayer."""
    return (beds.generate(0.05, 0.01, seed=7, second_layer_fraction=0.05, **SAND),
            beds.generate(0.05, 0.01, seed=7, **SAND))


def test_second_layer_keeps_the_base_layer(layered):
    """Adding a second layer leaves the base layer as drawn (same grains, same fraction attr)."""
    bed, mono = layered
    base = bed.z.values <= bed.r.values
    for name in ("x", "y", "z", "r"):
        np.testing.assert_array_equal(bed[name].values[base], mono[name].values)
    assert bed.fraction == mono.fraction
    assert "second_layer_fraction" not in mono.attrs


def test_second_layer_grains_rest_on_three_grains(layered):
    """Each upper grain touches exactly three base grains (distance r_i + r within 1e-12 m), lies above
    the base-layer contact, inside [0, L], and its projected area adds up to the requested share within
    one grain."""
    bed, _ = layered
    x, y, z, r = (bed[name].values for name in ("x", "y", "z", "r"))
    w = bed.width
    upper = z > r
    assert np.count_nonzero(upper) > 20
    base = ~upper
    for k in np.flatnonzero(upper):
        dy = y[base] - y[k]
        dy -= w * np.round(dy / w)
        gap = np.sqrt((x[base] - x[k])**2 + dy**2 + (z[base] - z[k])**2) - r[base] - r[k]
        assert np.count_nonzero(np.abs(gap) < 1e-12) == 3
        assert gap.min() > -1e-12
    assert np.all(x[upper] - r[upper] >= 0) and np.all(x[upper] + r[upper] <= bed.length)
    share = np.sum(np.pi * r[upper]**2) / (bed.length * w)
    assert bed.second_layer_fraction == pytest.approx(share, rel=1e-12)
    assert 0.05 <= share <= 0.05 + np.pi * SAND["r_max"]**2 / (bed.length * w)


def test_no_sphere_overlap_with_second_layer(layered):
    """No two spheres of the layered bed overlap by more than 1e-9 m in 3D, periodic images included."""
    from incline import bed_diagnostics
    bed, _ = layered
    d = bed_diagnostics.diagnose(bed)
    assert d.attrs["max_overlap_3d"] <= 1e-9
    assert d.attrs["n_second_layer"] == np.count_nonzero(bed.z.values > bed.r.values)
    assert bed.top_height > 2 * SAND["r_max"]


@pytest.mark.parametrize("value", [-0.01, 0.5])
def test_bad_second_layer_fraction_is_named(value):
    with pytest.raises(ValueError, match="second_layer_fraction"):
        beds.generate(0.01, 0.004, 0.2e-3, 0.25e-3, 0.8, 1, second_layer_fraction=value)


def test_jammed_target_fails_loudly():
    """At 0.84, the random-packing jamming point, a relaxation that stalls raises RuntimeError naming the
    fraction instead of returning overlapping grains; one that succeeds has no overlap."""
    outcomes = []
    for seed in range(4):
        try:
            bed = beds.generate(0.01, 0.005, seed=seed, r_min=0.20e-3, r_max=0.25e-3, fraction=0.84)
        except RuntimeError as error:
            assert "fraction = 0.84" in str(error)
            outcomes.append("jammed")
        else:
            assert worst_overlap(bed) <= 1e-9
            outcomes.append("relaxed")
    assert "jammed" in outcomes
