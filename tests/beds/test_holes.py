"""Holes in a bed: a Boolean model of voids (Poisson disks; base grains with centres inside removed).

The exact geometry of the cut (periodic in y), its statistics against the model's coverage
1 - exp(-n π a²), a hole-free bed left bit for bit as it was, the settings' checks, and the void
radii the bed diagnostics then see.
"""
import hashlib

import numpy as np
import pytest
from scipy import integrate

from incline import bed_diagnostics, beds, config

SAND = dict(r_min=0.20e-3, r_max=0.25e-3, fraction=0.80)


def inside_any(x, y, centres, radii, width):
    """Strictly inside a disk, by explicit images of every disk at y - width, y, y + width."""
    hit = np.zeros(x.size, bool)
    for (cx, cy), a in zip(centres, radii, strict=True):
        for shift in (-width, 0.0, width):
            hit |= (x - cx)**2 + (y - cy - shift)**2 < a**2
    return hit


def grains(bed):
    return np.column_stack([bed[v].values for v in "xyzr"])


def test_points_inside_known_holes_are_found_across_the_periodic_edge():
    """On a grid of points, exactly those strictly inside a disk are flagged, for disks in the middle,
    across y = 0 and across y = width (nearest image), and past the strip's x ends."""
    width = 4e-3
    gx, gy = np.meshgrid(np.linspace(0, 20e-3, 401), np.linspace(0, width, 80, endpoint=False), indexing="ij")
    x, y = gx.ravel(), gy.ravel()
    centres = np.array([[5.0e-3, 2.0e-3], [10.0e-3, 0.3e-3], [15.0e-3, 3.9e-3], [-0.5e-3, 1e-3],
                        [20.4e-3, 3e-3]])
    radii = np.array([1.0e-3, 0.8e-3, 1.2e-3, 0.9e-3, 0.7e-3])
    order = np.argsort(x, kind="stable")
    found = np.empty(x.size, bool)
    found[order] = beds._in_holes(x[order], y[order], centres, radii, width)
    np.testing.assert_array_equal(found, inside_any(x, y, centres, radii, width))
    # the wrap is exercised: points near y = width cut by the disk centred at y = 0.3 mm, and back
    assert np.any(found & (np.abs(x - 10e-3) < 0.2e-3) & (y > width - 0.4e-3))
    assert np.any(found & (np.abs(x - 15e-3) < 0.2e-3) & (y < 0.9e-3))


@pytest.fixture(scope="module")
def pair():
    """One 3 cm x 0.6 cm sand bed without and with holes (10 per cm², radius 0.6 mm: ~20 holes)."""
    kw = dict(seed=4, **SAND)
    return (beds.generate(0.03, 0.006, **kw),
            beds.generate(0.03, 0.006, holes_per_cm2=10.0, hole_radius=0.6e-3, **kw))


def test_holes_remove_exactly_the_grains_inside_them(pair):
    """With holes, the bed is the hole-free packing less exactly the grains whose centres lie strictly
    inside one of the drawn disks (nearest image across y): every other grain stays, bit for bit."""
    plain, holed = pair
    centres, radii = beds._draw_holes(4, 0.03, 0.006, 10.0, 0.6e-3, 0.0)
    cut = inside_any(plain.x.values, plain.y.values, centres, radii, plain.width)
    np.testing.assert_array_equal(grains(holed), grains(plain)[~cut])
    assert holed.n_holes == radii.size and holed.attrs["grains_removed_fraction"] == pytest.approx(
        np.mean(cut), abs=1e-15)
    assert (holed.holes_per_cm2, holed.hole_radius, holed.hole_radius_spread) == (10.0, 0.6e-3, 0.0)
    assert holed.fraction == pytest.approx(np.sum(np.pi * holed.r.values**2) / (0.03 * 0.006), rel=1e-12)
    # some hole reaches across y = 0 or y = width and cuts grains on the far side
    x, y = plain.x.values, plain.y.values
    far = [np.count_nonzero(inside_any(x, y, [c], [a], plain.width) & (np.abs(y - c[1]) > plain.width / 2))
           for c, a in zip(centres, radii, strict=True)]
    assert sum(far) > 0


def test_hole_radii_spread_uniformly():
    """hole_radius_spread s draws radii uniform in [a - s, a + s]: mean a within 4 standard errors."""
    _, radii = beds._draw_holes(9, 0.5, 0.02, 20.0, 0.6e-3, 0.2e-3)
    assert radii.min() >= 0.4e-3 and radii.max() <= 0.8e-3
    assert np.mean(radii) == pytest.approx(0.6e-3, abs=4 * 0.2e-3 / np.sqrt(3 * radii.size))


def boolean_model_sd(per_m2, a, area, n_grains):
    """Standard deviation of the covered share of a window of `area` in a Boolean model of disks of
    radius a: Var = q²/A ∫ (exp(λ K(h)) - 1) d²h, K the lens area of two disks at distance h, plus the
    binomial p(1 - p)/N of N grains sampling the covered set (an upper bound for a packing)."""
    q = np.exp(-per_m2 * np.pi * a**2)

    def lens(h):
        return 2 * a**2 * np.arccos(h / (2 * a)) - 0.5 * h * np.sqrt(4 * a**2 - h**2)

    integral = integrate.quad(lambda h: (np.exp(per_m2 * lens(h)) - 1) * 2 * np.pi * h, 0, 2 * a)[0]
    return float(np.sqrt(q**2 * integral / area + (1 - q) * q / n_grains))


def test_removed_fraction_follows_the_boolean_model():
    """A 20 cm x 2 cm sand bed with 20 holes per cm² of radius 0.5 mm (about 800 holes) loses the share
    1 - exp(-n π a²) = 14.5% of its grains, within 4 standard deviations of the model's own scatter
    (σ ≈ 0.54 percentage points, from the covariance of the covered set)."""
    n, a = 20.0, 0.5e-3
    bed = beds.generate(0.20, 0.02, seed=1, holes_per_cm2=n, hole_radius=a, **SAND)
    removed = bed.attrs["grains_removed_fraction"]
    n_grains = bed.sizes["grain"] / (1 - removed)
    expected = 1 - np.exp(-n * 1e4 * np.pi * a**2)
    sigma = boolean_model_sd(n * 1e4, a, 0.20 * 0.02, n_grains)
    assert abs(removed - expected) < 4 * sigma
    # the hole count is Poisson over the strip widened by width/2 at each end (the master window)
    mean_holes = n * 1e4 * (0.20 + 0.02) * 0.02
    assert abs(bed.n_holes - mean_holes) < 4 * np.sqrt(mean_holes)


# sha256 of the x, y, z, r bytes of two small beds without holes, as the per-grain streams draw them
# (issue 24: every bed's bytes changed once, with the streams; holes must not change them again)
BEFORE_HOLES = {
    (): "8a03fe893a18588339d6383cbdbaa84b308721a326f0c700f2d5fef1025f0b7c",
    (("height_jitter", 0.05e-3), ("second_layer_fraction", 0.05)):
        "11fca76832cacdbfff99c26aeb9532b7ba9389388f718ade2d19d9612104ecaf",
}


@pytest.mark.parametrize("options", list(BEFORE_HOLES))
def test_no_holes_leave_the_bed_as_it_was(options):
    """holes_per_cm2 = 0 (the default), a radius given or not, draws nothing: the bed's grains are bit for
    bit those written before holes existed, and its attrs name no hole."""
    kw = dict(options)
    bed = beds.generate(0.02, 0.005, seed=3, **SAND, **kw)
    off = beds.generate(0.02, 0.005, seed=3, holes_per_cm2=0.0, hole_radius=0.8e-3, **SAND, **kw)
    assert hashlib.sha256(grains(bed).T.tobytes()).hexdigest() == BEFORE_HOLES[options]
    np.testing.assert_array_equal(grains(off), grains(bed))
    assert off.attrs == bed.attrs and "n_holes" not in bed.attrs


def test_a_second_layer_rests_on_the_holed_base():
    """With holes and a second layer, the base layer is the holed monolayer and no two spheres overlap
    by more than 1e-9 m (the second layer's grains touch their three supports exactly)."""
    kw = dict(seed=4, holes_per_cm2=10.0, hole_radius=0.6e-3, **SAND)
    mono = beds.generate(0.03, 0.006, **kw)
    layered = beds.generate(0.03, 0.006, second_layer_fraction=0.05, **kw)
    base = layered.z.values <= layered.r.values
    np.testing.assert_array_equal(grains(layered)[base], grains(mono))
    assert layered.n_holes == mono.n_holes and layered.fraction == mono.fraction
    assert bed_diagnostics.diagnose(layered).attrs["max_overlap_3d"] <= 1e-9
    assert np.count_nonzero(~base) > 0


@pytest.mark.parametrize("edit, name", [
    (dict(holes_per_cm2=-1.0, hole_radius=1e-3), "holes_per_cm2"),
    (dict(holes_per_cm2=np.nan, hole_radius=1e-3), "holes_per_cm2"),
    (dict(holes_per_cm2=2.0), "hole_radius"),
    (dict(holes_per_cm2=2.0, hole_radius=1e-3, hole_radius_spread=1e-3), "hole_radius_spread"),
    (dict(holes_per_cm2=2.0, hole_radius=2e-3), "width / 2"),
])
def test_bad_hole_settings_are_named(edit, name):
    with pytest.raises(ValueError, match=name):
        beds.generate(0.01, 0.004, seed=1, **SAND, **edit)


ENTRY = {"length_cm": 3, "width_cm": 1, "r_min_mm": 0.2, "r_max_mm": 0.25, "fraction": 0.8, "seed": 1}


def bed_config(**edit):
    return {"beds": {"sand": {**ENTRY, **edit}}}


def test_the_config_passes_holes_only_to_beds_that_have_them():
    """A bed without holes (keys absent, or holes_per_cm2 = 0 with a radius) has the settings and file
    it had before holes; a bed with holes gets its own file and the keys reach beds.generate."""
    plain = config.bed_file(bed_config(), "sand")
    assert config.bed_file(bed_config(holes_per_cm2=0.0, hole_radius_mm=0.8, hole_radius_spread_mm=0.0),
                           "sand") == plain
    assert config.bed_geometry(bed_config(holes_per_cm2=0, hole_radius_mm=0.8), "sand") == ENTRY
    holed = bed_config(holes_per_cm2=2, hole_radius_mm=0.8)
    assert config.bed_file(holed, "sand") != plain
    assert config.bed_file(bed_config(holes_per_cm2=2, hole_radius_mm=0.8, hole_radius_spread_mm=0.0),
                           "sand") == config.bed_file(holed, "sand")
    assert config.bed_geometry(holed, "sand") == {**ENTRY, "holes_per_cm2": 2, "hole_radius_mm": 0.8}


@pytest.mark.parametrize("edit, key", [
    (dict(holes_per_cm2=2.0), "beds.sand.hole_radius_mm"),
    (dict(holes_per_cm2=2.0, hole_radius_mm=0.5, hole_radius_spread_mm=0.5), "beds.sand.hole_radius_spread_mm"),
    (dict(holes_per_cm2=2.0, hole_radius_mm=4.0, hole_radius_spread_mm=1.0), "beds.sand.hole_radius_mm"),
])
def test_the_config_check_names_the_hole_key(edit, key):
    with pytest.raises(config.ConfigError, match=key):
        config._check_beds(bed_config(**edit))
    config._check_beds(bed_config(holes_per_cm2=2.0, hole_radius_mm=0.8))


def test_a_hole_in_a_lattice_is_one_void_of_known_radius():
    """Cutting the sites within 2.2 a of a site of a triangular lattice (spacing a, grain radius r; the
    site next to y = 0, so the hole wraps across y) leaves an empty disk reaching the √7 a shell: one void
    of radius √7 a - r; every other void is a lattice triangle's, a/√3 - r."""
    a, r, columns, rows = 1e-3, 0.45e-3, 40, 20
    j, i = np.meshgrid(np.arange(rows), np.arange(columns), indexing="ij")
    x = ((i + 0.5 * (j % 2) + 0.5) * a).ravel()
    y = ((j + 0.5) * a * np.sqrt(3) / 2).ravel()
    length, width = (columns + 1) * a, rows * a * np.sqrt(3) / 2
    site = np.argmin((x - length / 2)**2 + y**2)
    keep = ~inside_any(x, y, [(x[site], y[site])], [2.2 * a], width)
    assert np.count_nonzero(~keep) == 19
    bed = beds.make_bed(x[keep], y[keep], np.full(np.count_nonzero(keep), r), length=length, width=width)
    voids = bed_diagnostics.diagnose(bed).void_radius.values
    assert voids[-1] == pytest.approx(np.sqrt(7) * a - r, rel=1e-9)
    np.testing.assert_allclose(voids[:-1], a / np.sqrt(3) - r, rtol=1e-9)


def test_holes_add_a_tail_of_voids_at_the_hole_radius():
    """On a 5 cm x 2 cm sand bed, the packing's own voids stay below a - r_max for holes of a = 0.8 mm;
    with 2 holes per cm², every hole lying clear of the others and of the diagnostics' x margins shows
    as a void of radius at least a - r_max, and no void exceeds a + r_max (the grains left at a hole's rim
    sit at least a from its centre, and the rim's own gaps add less than a grain radius).
    The packing's largest void is itself a draw: over 25 seeds of this strip it was 0.24-0.49 mm on 24 and
    0.59 mm on one (seed 1), before and after the per-grain streams alike; seed 2 is a typical one."""
    a, kw = 0.8e-3, dict(seed=2, **SAND)
    plain = bed_diagnostics.diagnose(beds.generate(0.05, 0.02, **kw))
    holed_bed = beds.generate(0.05, 0.02, holes_per_cm2=2.0, hole_radius=a, **kw)
    holed = bed_diagnostics.diagnose(holed_bed)
    assert plain.attrs["void_radius_max"] < a - SAND["r_max"]
    centres, radii = beds._draw_holes(2, 0.05, 0.02, 2.0, a, 0.0)
    margin = 2 * float(np.mean(holed_bed.r)) + a
    dx = centres[:, None, 0] - centres[None, :, 0]
    dy = centres[:, None, 1] - centres[None, :, 1]
    dy -= 0.02 * np.round(dy / 0.02)
    alone = np.sum(np.hypot(dx, dy) < 2 * a + 2 * SAND["r_max"], axis=1) == 1
    interior = (centres[:, 0] > margin) & (centres[:, 0] < 0.05 - margin)
    big = holed.void_radius.values[holed.void_radius.values >= a - SAND["r_max"]]
    assert np.count_nonzero(alone & interior) >= 3
    assert np.count_nonzero(alone & interior) <= big.size <= np.count_nonzero(centres[:, 0] > 0)
    assert np.all(big <= a + SAND["r_max"])
    assert int(holed.void_count.sum()) == holed.attrs["n_voids"] == holed.sizes["void"]


def test_a_density_step_keeps_every_hole_of_the_lower_density():
    """The holes are a thinning of one master process: at a higher density every hole of the lower one is
    still there, at its place and radius, and every grain the lower density removed is removed again; the
    grains left at the higher density are the lower density's grains less those in the added holes."""
    kw = dict(seed=5, hole_radius=0.8e-3, hole_radius_spread=0.2e-3, **SAND)
    low, high = (beds.generate(0.04, 0.01, holes_per_cm2=n, **kw) for n in (2.0, 6.0))
    c_low, a_low = beds._draw_holes(5, 0.04, 0.01, 2.0, 0.8e-3, 0.2e-3)
    c_high, a_high = beds._draw_holes(5, 0.04, 0.01, 6.0, 0.8e-3, 0.2e-3)
    assert 0 < a_low.size < a_high.size
    kept = {(x, y, a) for (x, y), a in zip(c_high, a_high, strict=True)}
    assert all((x, y, a) in kept for (x, y), a in zip(c_low, a_low, strict=True))
    plain = beds.generate(0.04, 0.01, **{k: v for k, v in kw.items() if not k.startswith("hole")})
    x, y = plain.x.values, plain.y.values
    cut_low = inside_any(x, y, c_low, a_low, 0.01)
    cut_high = inside_any(x, y, c_high, a_high, 0.01)
    assert np.all(cut_high[cut_low]) and cut_high.sum() > cut_low.sum()
    np.testing.assert_array_equal(grains(high), grains(plain)[~cut_high])
    np.testing.assert_array_equal(grains(low), grains(plain)[~cut_low])


def test_a_radius_or_jitter_step_keeps_every_grains_marks():
    """Radii, start positions and sinking come from per-grain uniforms: a step of the radii's range keeps
    every grain's radius mark u = (r - r_min)/(r_max - r_min) and its start, a step of the jitter moves
    each grain's sinking in proportion; only the count (and the last, fitted radius) follow the area."""
    args = (7, 0.03, 0.01)
    x0, y0, z0, r0 = beds._draw_grains(*args, 0.20e-3, 0.25e-3, 0.8, 0.05e-3)
    x1, y1, z1, r1 = beds._draw_grains(*args, 0.18e-3, 0.27e-3, 0.8, 0.10e-3)
    n = min(r0.size, r1.size) - 1          # the last grain of each is fitted to the area
    np.testing.assert_allclose((r0[:n] - 0.20e-3) / 0.05e-3, (r1[:n] - 0.18e-3) / 0.09e-3, rtol=0, atol=1e-9)
    np.testing.assert_allclose(y0[:n], y1[:n], rtol=0, atol=0)
    np.testing.assert_allclose((r0[:n] - z0[:n]) / 0.05e-3, (r1[:n] - z1[:n]) / 0.10e-3, rtol=0, atol=1e-9)
    u0 = (x0[:n] - r0[:n]) / (0.03 - 2 * r0[:n])
    np.testing.assert_allclose(u0, (x1[:n] - r1[:n]) / (0.03 - 2 * r1[:n]), rtol=0, atol=1e-12)
