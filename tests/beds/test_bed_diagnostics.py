"""Bed diagnostics on geometries with known answers: lattices, Poisson points, single grains."""
import numpy as np
import pytest

from incline import bed_diagnostics, beds


def triangular_lattice(a, radius, columns, rows):
    """A triangular lattice of spacing a, rows along x, periodic in y (rows even)."""
    j, i = np.meshgrid(np.arange(rows), np.arange(columns), indexing="ij")
    x = (i + 0.5 * (j % 2) + 0.5) * a
    y = (j + 0.5) * a * np.sqrt(3) / 2
    return beds.make_bed(x.ravel(), y.ravel(), np.full(x.size, radius),
                         length=(columns + 1) * a, width=rows * a * np.sqrt(3) / 2)


@pytest.fixture(scope="module")
def lattice():
    return triangular_lattice(a=1e-3, radius=0.45e-3, columns=40, rows=20)


@pytest.fixture(scope="module")
def poisson():
    """Ideal-gas centres: uniform points with tiny radii, so g(r) = 1 at every r."""
    rng = np.random.default_rng(0)
    n = 20_000
    return beds.make_bed(rng.uniform(0, 0.1, n), rng.uniform(0, 0.02, n), np.full(n, 1e-7),
                         length=0.1, width=0.02)


def test_lattice_is_perfectly_hexatic(lattice):
    """In a triangular lattice every interior grain has |psi6| = 1 and six Delaunay neighbours, and the
    global order is near 1 (only the grains at the open x ends fall short)."""
    d = bed_diagnostics.diagnose(lattice)
    interior = (lattice.x.values > 2e-3) & (lattice.x.values < lattice.length - 2e-3)
    np.testing.assert_allclose(d.psi6_local.values[interior], 1.0, atol=1e-9)
    assert float(d.psi6_global) > 0.9
    assert d.attrs["mean_delaunay_neighbours"] == pytest.approx(6, abs=0.3)


def test_lattice_fraction_and_empty_circles(lattice):
    """Fraction = N pi r^2 / (L W); every interior empty circle has radius a/sqrt(3) - r exactly
    (the circumcentre of an equilateral triangle of side a)."""
    d = bed_diagnostics.diagnose(lattice)
    assert float(d.fraction) == pytest.approx(800 * np.pi * 0.45e-3**2 / (lattice.length * lattice.width),
                                              rel=1e-12)
    np.testing.assert_allclose(d.empty_circle_radius.values, 1e-3 / np.sqrt(3) - 0.45e-3, rtol=1e-9)
    assert int(d.empty_circle_count.sum()) == d.sizes["circle"]


def test_lattice_g_r_peaks_at_the_shells(lattice):
    """g(r) of the lattice is zero below the spacing a and peaks in the bin holding a, then sqrt(3) a."""
    d = bed_diagnostics.diagnose(lattice, n_bins=50, r_range=2.5e-3)
    r, g = d.r_bin.values, d.g_r.values
    width = d.r_bin.attrs["bin_width"]
    assert np.all(g[r < 1e-3 - width] == 0)
    assert abs(r[np.argmax(g)] - 1e-3) <= width
    second = (r > 1.3e-3) & (r < 1.9e-3)
    assert abs(r[second][np.argmax(g[second])] - np.sqrt(3) * 1e-3) <= width


def test_ideal_gas_g_r_is_one(poisson):
    """For uniform random centres g(r) = 1: the mean over bins within 2 % and every bin within 15 %
    (the normalisation, the interior restriction in x and the periodic images in y all enter)."""
    d = bed_diagnostics.diagnose(poisson, n_bins=20, r_range=2e-3)
    g = d.g_r.values[2:]           # the first bins hold few pairs
    assert np.mean(g) == pytest.approx(1.0, abs=0.02)
    assert np.all(np.abs(g - 1) < 0.15)


def test_ideal_gas_has_no_global_order(poisson):
    """Random centres: |<psi6>| is of order 1/sqrt(N), far below 0.05."""
    assert float(bed_diagnostics.diagnose(poisson).psi6_global) < 0.05


def test_overlap_across_the_periodic_edge_is_seen():
    """Two grains overlapping by 1e-6 m only through the y boundary: max_overlap reports 1e-6 m."""
    bed = beds.make_bed([1e-3, 1e-3, 3e-3], [0.1e-3, 1.9e-3 + 1e-6, 1e-3], [0.1e-3, 0.1e-3, 0.1e-3],
                        length=4e-3, width=2e-3)
    d = bed_diagnostics.diagnose(bed)
    assert d.attrs["max_overlap"] == pytest.approx(1e-6, rel=1e-6)


def test_transect_of_one_grain():
    """One grain of radius R on the only transect: coverage 2R/L, gaps before and after it."""
    bed = beds.make_bed([3e-3, 8e-3, 8e-3], [1e-3, 0.3e-3, 1.7e-3], [0.5e-3, 0.2e-3, 0.2e-3],
                        length=10e-3, width=2e-3)
    d = bed_diagnostics.diagnose(bed, n_transects=1)
    assert float(d.line_coverage) == pytest.approx(1e-3 / 10e-3, rel=1e-12)
    np.testing.assert_allclose(np.sort(d.transect_gap.values), [2.5e-3, 6.5e-3], rtol=1e-12)


def test_generated_bed_diagnostics():
    """A generated sand patch: fraction within 0.005 of 0.80, no overlap, near contacts between 3 and 6."""
    bed = beds.generate(0.05, 0.01, 0.20e-3, 0.25e-3, 0.80, seed=2)
    d = bed_diagnostics.diagnose(bed)
    assert float(d.fraction) == pytest.approx(0.80, abs=0.005)
    assert d.attrs["max_overlap"] <= 1e-9 and d.attrs["max_wall_overlap"] <= 1e-9
    assert 3 < d.attrs["mean_near_contacts"] < 6
    assert float(d.line_coverage) == pytest.approx(0.80, abs=0.02)
    assert np.all(d.empty_circle_radius.values > 0)


def test_every_variable_has_units(lattice):
    d = bed_diagnostics.diagnose(lattice)
    for name in list(d.data_vars) + list(d.coords):
        assert "units" in d[name].attrs, name


def test_bad_arguments_are_named(lattice):
    with pytest.raises(ValueError, match="n_bins"):
        bed_diagnostics.diagnose(lattice, n_bins=0)
    with pytest.raises(ValueError, match="n_transects"):
        bed_diagnostics.diagnose(lattice, n_transects=0)


def test_diagnostics_read_z_and_r_apart():
    """With a height jitter the top heights are z + r of each grain (z and r not swapped)."""
    bed = beds.make_bed([1e-3, 3e-3, 5e-3], [1e-3, 1e-3, 1e-3], [0.4e-3, 0.4e-3, 0.4e-3],
                        z=[0.4e-3, 0.3e-3, 0.2e-3], length=6e-3, width=2e-3)
    d = bed_diagnostics.diagnose(bed)
    assert d.attrs["top_height_mean"] == pytest.approx(0.7e-3, rel=1e-12)
    assert d.attrs["top_height_std"] == pytest.approx(np.std([0.8e-3, 0.7e-3, 0.6e-3]), rel=1e-9)
