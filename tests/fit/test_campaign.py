"""fit_campaign on small synthetic cubes: the Fit schema of docs/data_model.md, with units and reasons."""
import numpy as np
import pytest
import xarray as xr
from fit_synth import make_cube

from incline import fit

PHENOM = {"K": 0.5, "V_l": 0.2, "a": 1.0, "V_min": 0.03}
B, THETA_T = 1211.0, 4.6

SCHEMA = {  # docs/data_model.md "Fit": variable -> dims
    **{v: ("D", "theta", "Xi") for v in (
        "n", "n_trapped", "n_escaped", "V_i", "alpha", "alpha_se", "alpha_ci_low", "alpha_ci_high", "L0",
        "tail_pvalue", "L_star", "L_star_ci_low", "L_star_ci_high", "L_star_alpha", "L_mean", "L_mean_se",
        "regime")},
    **{v: ("D", "Xi") for v in (
        "theta_T", "theta_T_ci_low", "theta_T_ci_high", "branch_theta", "alpha_b", "alpha_a_prime",
        "alpha_a_exp", "L_star_amplitude")},
    **{v: ("D",) for v in (
        "K", "V_l", "a", "V_min", "K_ci_low", "K_ci_high", "V_l_ci_low", "V_l_ci_high", "a_ci_low",
        "a_ci_high", "V_min_ci_low", "V_min_ci_high", "K_linear_from", "V_min_free", "V_min_flag")},
}


def sampler(D, theta, Xi, V, n, rng):
    """At 2° narrow distributions around the model's L̃(V_i); elsewhere exponential tails of α(θ)."""
    if theta == 2.0:
        return fit.model_L(V, **PHENOM) * (1 + 0.03 * rng.standard_normal(n))
    alpha = B * (1 - np.sin(np.radians(theta)) / np.sin(np.radians(THETA_T)))
    return D + rng.exponential(1.0 / alpha, n)


@pytest.fixture(scope="module")
def cube():
    V = np.linspace(0.06, 0.5, 10)
    Xis = V**2 / (10 / 7 * 9.81 * np.sin(np.radians(2.0)))
    return make_cube([0.002, 0.003], [2.0, 2.5, 3.0, 3.5, 4.0], Xis,
                     lambda D, t, x: 150 if x % 2 else 120, sampler, L_plane=0.6)


@pytest.fixture(scope="module")
def fitted(cube):
    return fit.fit_campaign(cube, {"n_boot": 100, "seed": 1})


def test_every_schema_variable_with_units(fitted):
    for name, dims in SCHEMA.items():
        assert name in fitted, name
        assert fitted[name].dims == dims, name
        assert "units" in fitted[name].attrs, name
    assert fitted["regime"].dtype == np.int8
    for c in ("D", "theta", "Xi"):
        assert fitted[c].attrs["units"] in ("m", "degree")


def test_provenance_and_roundtrip(fitted, cube, tmp_path):
    for k, v in cube.attrs.items():
        assert fitted.attrs[k] == v
    fitted.to_netcdf(tmp_path / "fit.nc")
    back = xr.open_dataset(tmp_path / "fit.nc")
    assert float(back["K"][0]) == pytest.approx(float(fitted["K"][0]))


def test_counts_ignore_padding(fitted, cube):
    assert (fitted["n"].values == cube["n_balls"].values).all()
    assert (fitted["n_trapped"] + fitted["n_escaped"] + fitted["n_timeout"] == fitted["n"]).all()


def test_campaign_recovers_the_friction_model(fitted):
    """The per-D fits at 2° find the model's K and V_l (loose: 120–150 balls per point)."""
    assert np.allclose(fitted["K"], PHENOM["K"], rtol=0.15)
    assert np.allclose(fitted["V_l"], PHENOM["V_l"], rtol=0.15)
    assert (fitted["regime"].sel(theta=2.0) == fit.REGIME_A).all()


def test_campaign_recovers_theta_T(cube):
    """Over the exponential-tail angles (2.5–4°) the 20 per-(D, X_i) fits find θ_T = 4.6° on average
    (within 0.1°, about 3 SE of the mean at ~140 balls per point), and their CIs mostly cover it."""
    ds = fit.fit_campaign(cube.sel(theta=[2.5, 3.0, 3.5, 4.0]), {"n_boot": 100})
    assert np.isfinite(ds["theta_T"]).all()
    assert abs(float(ds["theta_T"].mean()) - THETA_T) < 0.1
    inside = (ds["theta_T_ci_low"] <= THETA_T) & (THETA_T <= ds["theta_T_ci_high"])
    assert inside.mean() > 0.8


def test_single_theta_campaign_gives_reasons(cube):
    ds = fit.fit_campaign(cube.isel(theta=[1], Xi=[0, 1]), {"n_boot": 50})
    assert np.isnan(ds["theta_T"]).all() and "θ value" in ds.attrs["reason_theta_T"]
    assert np.isnan(ds["K"]).all() and "X_i value" in ds.attrs["reason_K"]
    assert np.isfinite(ds["alpha"]).all()


def test_all_escaped_point_has_nan_alpha_with_reason(cube):
    c = cube.isel(theta=[4], Xi=[0]).copy(deep=True)
    c["status"][:] = xr.where(np.isfinite(c["status"]), 1.0, np.nan)
    ds = fit.fit_campaign(c, {"n_boot": 20})
    assert np.isnan(ds["alpha"]).all() and "censored" in ds.attrs["reason_alpha"]
    assert (ds["regime"].values == fit.REGIME_B).all()


def test_unknown_setting_is_an_error(cube):
    with pytest.raises(ValueError, match="L_zero"):
        fit.fit_campaign(cube, {"L_zero": 0.0})


def test_shared_viscous_parameters(cube):
    """phenom_viscous='shared' holds a and V_min of the largest D for every D, as the paper does."""
    ds = fit.fit_campaign(cube, {"n_boot": 50, "phenom_viscous": "shared"})
    assert float(ds["a"][0]) == pytest.approx(float(ds["a"][-1]))
    assert (ds["phenom_viscous_from"] == ds["D"][-1]).all()
    assert np.allclose(ds["K"], PHENOM["K"], rtol=0.15)


SLOW = {"K": 0.5, "V_l": 0.2, "a": 2.0, "V_min": 0.005}   # big-ball values: a slow ball barely moves
OFFSET = 0.01  # m, as far as a slow ball travels before it settles


@pytest.fixture(scope="module")
def offset_cube():
    """At 2°, L̃ of the model plus a constant offset, so that the free viscous line's V_min is negative."""
    V = np.linspace(0.06, 0.5, 10)
    Xis = V**2 / (10 / 7 * 9.81 * np.sin(np.radians(2.0)))
    return make_cube([0.003], [2.0], Xis, lambda D, t, x: 120,
                     lambda D, t, x, V, n, rng: (fit.model_L(V, **SLOW) + OFFSET) * (1 + 0.03 * rng.standard_normal(n)),
                     L_plane=0.6)


def test_negative_V_min_is_flagged(offset_cube, fitted):
    ds = fit.fit_campaign(offset_cube, {"n_boot": 50, "phenom_viscous": "per_D"})
    assert float(ds["V_min"][0]) < 0 and int(ds["V_min_flag"][0]) == 1
    assert ds["V_min_flag"].attrs["flag_meanings"].split()[1] == "negative_offset_of_L_mean"
    assert "not a trapping speed" in ds.attrs["reason_K"]
    assert (fitted["V_min_flag"].values == 0).all() and (fitted["V_min"].values > 0).all()


def test_bounded_V_min_setting(offset_cube):
    ds = fit.fit_campaign(offset_cube, {"n_boot": 50, "phenom_viscous": "per_D", "phenom_V_min": "bounded"})
    assert float(ds["V_min"][0]) == 0.0 and int(ds["V_min_flag"][0]) == 2
    assert float(ds["V_min_free"][0]) < 0 and "held at its bound 0" in ds.attrs["reason_K"]
    with pytest.raises(ValueError, match="phenom_V_min"):
        fit.fit_campaign(offset_cube, {"phenom_V_min": "clipped"})
