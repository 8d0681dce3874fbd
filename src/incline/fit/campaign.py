"""Fit a campaign cube: per-point statistics, across-θ transition fits, the friction model per D.

Public: DEFAULTS, fit_campaign.
The output is the "Fit" Dataset of docs/data_model.md, provenance attrs copied from the cube.
"""
import numpy as np
import xarray as xr

from ..records import ERROR, ESCAPED, TIMEOUT, TRAPPED
from .phenomenological import phenomenological
from .regimes import AIRBORNE_C, JUMP_C, REGIME_ATTRS, TRAPPED_A, classify_regime
from .survival import kaplan_meier_median, mean_trapped
from .tails import MIN_EVENTS, exponential_tail
from .transition import L_star_divergence, divergence_angle, transition_angle

DEFAULTS = {
    "L0": "auto",            # tail threshold: a distance in m, or "auto" (KDE peak, see tails.auto_L0)
    "n_boot": 200,           # bootstrap replicates, per point and for the across-θ / across-V CIs
    "seed": 0,               # root of the bootstrap seeds (one SeedSequence child per point)
    "min_events": MIN_EVENTS,  # fewest trapped balls in the tail for an α
    "min_theta": 3,          # fewest θ values for the across-θ fits
    "min_Xi": 3,             # fewest X_i values for the phenomenological fit
    "phenom_theta": 2.0,     # degree: the θ of the friction-model fit when the campaign has several
    "phenom_theta_tol": 0.25,  # degree: how far the nearest θ may be from phenom_theta
    "phenom_viscous": "auto",  # a, V_min: "per_D", "shared" (from the largest D with a physical fit,
                               # the paper's procedure) or "auto" (per D, shared where per D fails)
    "phenom_V_min": "free",  # "free" (a V_min < 0 is flagged) or "bounded" (held at V_min >= 0), see
                             # fit.phenomenological
    "theta_T_ci": "balls",   # "balls" (α bootstrap replicates) or "parametric" (α ± SE)
    "trapped_A": TRAPPED_A,  # regime thresholds, see regimes.classify_regime
    "airborne_C": AIRBORNE_C,
    "jump_C": JUMP_C,
}

_UNITS = {
    "n": ("1", "balls simulated (real, not padding)"),
    "n_trapped": ("1", "balls trapped on the plane"),
    "n_escaped": ("1", "balls that left the plane's end (right-censored)"),
    "n_timeout": ("1", "balls still moving at t_max (right-censored)"),
    "n_error": ("1", "balls whose run failed (left out of every fit)"),
    "V_i": ("m s-1", "launch speed at the sheet's edge"),
    "alpha": ("m-1", "exponential tail rate of L above L0, censored MLE"),
    "alpha_se": ("m-1", "standard error of alpha (Fisher information)"),
    "alpha_ci_low": ("m-1", "alpha, 2.5% bootstrap percentile over balls"),
    "alpha_ci_high": ("m-1", "alpha, 97.5% bootstrap percentile over balls"),
    "alpha_n_tail": ("1", "balls at or beyond L0, censored included"),
    "alpha_n_events": ("1", "trapped balls at or beyond L0"),
    "L0": ("m", "tail threshold"),
    "tail_pvalue": ("1", "likelihood-ratio test of the exponential tail against a Weibull tail"),
    "L_star": ("m", "median stopping distance, Kaplan-Meier"),
    "L_star_ci_low": ("m", "L_star, lower 95% limit (Greenwood band)"),
    "L_star_ci_high": ("m", "L_star, upper 95% limit (Greenwood band)"),
    "L_star_alpha": ("m", "ln 2 / alpha (paper eq. 3)"),
    "L_mean": ("m", "mean stopping distance of the trapped balls"),
    "L_mean_se": ("m", "standard error of L_mean"),
    "L_std": ("m", "standard deviation of the trapped balls' stopping distances"),
    "theta_T": ("degree", "transition angle: zero of alpha = b - a' sin(theta)"),
    "theta_T_ci_low": ("degree", "theta_T, 2.5% bootstrap percentile"),
    "theta_T_ci_high": ("degree", "theta_T, 97.5% bootstrap percentile"),
    "branch_theta": ("degree", "split between the linear and exponential branches of alpha(theta)"),
    "alpha_b": ("m-1", "b of alpha = b - a' sin(theta)"),
    "alpha_a_prime": ("m-1", "a' of alpha = b - a' sin(theta)"),
    "alpha_a_exp": ("m-3", "a of alpha = (1 cm-1) exp(-a D^3 sin^2 theta), high branch"),
    "alpha_n_low": ("1", "angles on the linear branch"),
    "alpha_n_high": ("1", "angles on the exponential branch"),
    "L_star_amplitude": ("m degree", "A of L_star = A / |theta - theta_T| (theta < theta_T)"),
    "L_star_amplitude_ci_low": ("m degree", "L_star_amplitude, lower 95% limit"),
    "L_star_amplitude_ci_high": ("m degree", "L_star_amplitude, upper 95% limit"),
    "L_star_exponent": ("1", "p of a free power law L_star = A / |theta - theta_T|^p"),
    "L_star_exponent_ci_low": ("1", "L_star_exponent, lower 95% limit"),
    "L_star_exponent_ci_high": ("1", "L_star_exponent, upper 95% limit"),
    "theta_AB": ("degree", "A-B transition angle: where L_star = A / (theta_AB - theta) diverges"),
    "theta_AB_ci_low": ("degree", "theta_AB, 95% CI low: delete-one-angle jackknife"),
    "theta_AB_ci_high": ("degree", "theta_AB, 95% CI high: delete-one-angle jackknife"),
    "theta_AB_amplitude": ("m degree", "A of L_star = A / (theta_AB - theta)"),
    "K": ("m s-2", "constant deceleration above V_l"),
    "V_l": ("m s-1", "crossover speed between constant and viscous friction"),
    "a": ("s-1", "viscous friction coefficient below V_l"),
    "V_min": ("m s-1", "trapping speed"),
    "V_min_free": ("m s-1", "V_min of the unconstrained viscous line (NaN where a, V_min were held)"),
    "K_linear_from": ("m s-1", "lowest launch speed of the linear range of L_mean vs V_i^2"),
    "phenom_j": ("m", "intercept j of the linear part of L_mean vs V_i^2"),
    "phenom_theta": ("degree", "theta of the phenomenological fit"),
    "phenom_viscous_from": ("m", "D whose fit gave a and V_min (the D itself unless shared)"),
}
for _p in ("K", "V_l", "a", "V_min"):
    _UNITS[f"{_p}_ci_low"] = (_UNITS[_p][0], f"{_p}, 2.5% bootstrap percentile")
    _UNITS[f"{_p}_ci_high"] = (_UNITS[_p][0], f"{_p}, 97.5% bootstrap percentile")


V_MIN_OK, V_MIN_NEGATIVE, V_MIN_AT_BOUND = 0, 1, 2
V_MIN_FLAG_ATTRS = {
    "long_name": "sign of the fitted V_min",
    "flag_values": np.array([V_MIN_OK, V_MIN_NEGATIVE, V_MIN_AT_BOUND], dtype=np.int8),
    "flag_meanings": "non_negative negative_offset_of_L_mean held_at_zero",
    "units": "1",
}


def _point_seed(seed, key):
    return int(np.random.SeedSequence([int(seed), *key]).generate_state(1)[0])


def _label(**coords):
    parts = []
    for name, value in coords.items():
        parts.append(f"{name}={float(value):.6g}")
    return " ".join(parts)


def fit_campaign(cube, settings=None):
    """The fit Dataset of a campaign cube (dims D, theta, Xi, ball; see docs/data_model.md).

    settings: plain dict, keys (defaults in DEFAULTS):
      L0 ("auto" or m), n_boot (200), seed (0), min_events (5), min_theta (3), min_Xi (3),
      phenom_theta (2.0 degree) and phenom_theta_tol (0.25 degree), phenom_viscous ("auto",
      "per_D" or "shared"), theta_T_ci ("balls" or "parametric"), trapped_A (0.5), airborne_C (0.5),
      jump_C (1.0 ball radius).
    A per-D friction fit is physical when K > 0, a > 0 and V_l is a real root; "auto" refits the
    others with a and V_min of the largest physical D.
    Across-θ fits run per (D, Xi) when the campaign has ≥ min_theta angles; the friction model per D
    when it has ≥ min_Xi run-ups. Their variables are always present, NaN with a reason otherwise.
    Reasons for NaNs are in attrs `reason_<var>`, one line per point.
    """
    s = dict(DEFAULTS)
    unknown = set(settings or {}) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"unknown fit settings: {sorted(unknown)}")
    s.update(settings or {})
    Ds, thetas, Xis = (cube[c].values.astype(np.float64) for c in ("D", "theta", "Xi"))
    nD, nT, nX = Ds.size, thetas.size, Xis.size
    n_boot = int(s["n_boot"])

    status = cube["status"].transpose("D", "theta", "Xi", "ball").values.astype(np.float64)
    status[status < 0] = np.nan  # an undecoded _FillValue (-1) is padding too
    L = cube["stop_distance"].transpose("D", "theta", "Xi", "ball").values.astype(np.float64)
    air = cube["airborne_fraction"].transpose("D", "theta", "Xi", "ball").values.astype(np.float64)
    shape = (nD, nT, nX)
    out = {name: np.full(shape, np.nan) for name in (
        "V_i", "alpha", "alpha_se", "alpha_ci_low", "alpha_ci_high", "L0", "tail_pvalue", "L_star",
        "L_star_ci_low", "L_star_ci_high", "L_star_alpha", "L_mean", "L_mean_se", "L_std")}
    counts = {name: np.zeros(shape, dtype=np.int32) for name in (
        "n", "n_trapped", "n_escaped", "n_timeout", "n_error", "alpha_n_tail", "alpha_n_events")}
    boots = np.full(shape + (n_boot,), np.nan)
    reasons = {"alpha": [], "L_star": [], "L_mean": []}
    if "V_i" in cube:
        out["V_i"] = cube["V_i"].transpose("D", "theta", "Xi").values.astype(np.float64)

    for i in range(nD):
        for t in range(nT):
            for x in range(nX):
                where = _label(D=Ds[i], theta=thetas[t], Xi=Xis[x])
                st = status[i, t, x]
                real = np.isfinite(st)
                usable = real & (st != ERROR)
                counts["n"][i, t, x] = real.sum()
                counts["n_trapped"][i, t, x] = (st == TRAPPED).sum()
                counts["n_escaped"][i, t, x] = (st == ESCAPED).sum()
                counts["n_timeout"][i, t, x] = (st == TIMEOUT).sum()
                counts["n_error"][i, t, x] = (st == ERROR).sum()
                dist = L[i, t, x][usable]
                cens = st[usable] != TRAPPED
                tail = exponential_tail(dist, cens, s["L0"], n_boot, _point_seed(s["seed"], (i, t, x)),
                                        min_events=int(s["min_events"]))
                out["alpha"][i, t, x], out["alpha_se"][i, t, x] = tail.alpha, tail.alpha_se
                out["alpha_ci_low"][i, t, x], out["alpha_ci_high"][i, t, x] = tail.alpha_ci
                out["L0"][i, t, x], out["tail_pvalue"][i, t, x] = tail.L0, tail.pvalue
                counts["alpha_n_tail"][i, t, x], counts["alpha_n_events"][i, t, x] = tail.n_tail, tail.n_events
                if tail.alpha_boot is not None and tail.alpha_boot.size == n_boot:
                    boots[i, t, x] = tail.alpha_boot
                if tail.reason:
                    reasons["alpha"].append(f"{where}: {tail.reason}")
                med = kaplan_meier_median(dist, cens, tail.alpha)
                out["L_star"][i, t, x] = med.L_star
                out["L_star_ci_low"][i, t, x], out["L_star_ci_high"][i, t, x] = med.L_star_ci
                out["L_star_alpha"][i, t, x] = med.L_star_alpha
                if med.reason:
                    reasons["L_star"].append(f"{where}: {med.reason}")
                m, se, sd = mean_trapped(dist, cens)
                out["L_mean"][i, t, x], out["L_mean_se"][i, t, x], out["L_std"][i, t, x] = m, se, sd
                if not np.isfinite(se):
                    reasons["L_mean"].append(f"{where}: fewer than 2 trapped balls")
    with np.errstate(invalid="ignore", divide="ignore"):
        spacing = (cube["stop_distance"] / cube["n_collisions"].where(cube["n_collisions"] > 0)
                   / (cube["D"] / 2)).transpose("D", "theta", "Xi", "ball").values.astype(np.float64)
    regime = classify_regime(status, air, spacing, trapped_A=s["trapped_A"], airborne_C=s["airborne_C"],
                             jump_C=s["jump_C"])

    coords = {c: cube[c] for c in ("D", "theta", "Xi")}
    ds = xr.Dataset(coords=coords)
    dims = ("D", "theta", "Xi")
    for name, arr in {**counts, **out}.items():
        ds[name] = (dims, arr)
    ds["regime"] = (dims, regime, dict(REGIME_ATTRS))

    _across_theta(ds, s, boots, reasons)
    _across_speed(ds, s, reasons)

    for name, (units, long_name) in _UNITS.items():
        if name in ds:
            ds[name].attrs.update(units=units, long_name=long_name)
    ds.attrs.update(cube.attrs)
    ds.attrs["fit_settings"] = repr(s)
    for group, lines in reasons.items():
        if lines:
            ds.attrs[f"reason_{group}"] = "\n".join(lines)
    return ds


def _across_theta(ds, s, boots, reasons):
    Ds, thetas, Xis = ds["D"].values, ds["theta"].values, ds["Xi"].values
    names = ["theta_T", "theta_T_ci_low", "theta_T_ci_high", "branch_theta", "alpha_b", "alpha_a_prime",
             "alpha_a_exp", "L_star_amplitude", "L_star_amplitude_ci_low", "L_star_amplitude_ci_high",
             "L_star_exponent", "L_star_exponent_ci_low", "L_star_exponent_ci_high",
             "theta_AB", "theta_AB_ci_low", "theta_AB_ci_high", "theta_AB_amplitude"]
    res = {n: np.full((Ds.size, Xis.size), np.nan) for n in names}
    n_low = np.zeros((Ds.size, Xis.size), dtype=np.int32)
    n_high = np.zeros_like(n_low)
    reasons["theta_T"], reasons["L_star_amplitude"], reasons["theta_AB"] = [], [], []
    for i, D in enumerate(Ds):
        for x, Xi in enumerate(Xis):
            where = _label(D=D, Xi=Xi)
            if thetas.size < int(s["min_theta"]):
                msg = f"the campaign has {thetas.size} θ value(s) (< {s['min_theta']}): no across-θ fit"
                reasons["theta_T"].append(f"{where}: {msg}")
                reasons["L_star_amplitude"].append(f"{where}: {msg}")
                reasons["theta_AB"].append(f"{where}: {msg}")
                continue
            alpha = ds["alpha"].values[i, :, x]
            se = ds["alpha_se"].values[i, :, x]
            alpha_boot = boots[i, :, x] if s["theta_T_ci"] == "balls" else None
            tr = transition_angle(thetas, alpha, se, D=float(D), alpha_boot=alpha_boot,
                                  n_boot=int(s["n_boot"]), seed=_point_seed(s["seed"], (i, x, 1 << 20)))
            res["theta_T"][i, x] = tr.theta_T
            res["theta_T_ci_low"][i, x], res["theta_T_ci_high"][i, x] = tr.theta_T_ci
            res["branch_theta"][i, x] = tr.branch_theta
            res["alpha_b"][i, x], res["alpha_a_prime"][i, x] = tr.b, tr.a_prime
            res["alpha_a_exp"][i, x] = tr.a_exp
            n_low[i, x], n_high[i, x] = tr.n_low, tr.n_high
            if tr.reason:
                reasons["theta_T"].append(f"{where}: {tr.reason}")
            dv = L_star_divergence(thetas, ds["L_star"].values[i, :, x], tr.theta_T)
            res["L_star_amplitude"][i, x] = dv.amplitude
            res["L_star_amplitude_ci_low"][i, x], res["L_star_amplitude_ci_high"][i, x] = dv.amplitude_ci
            res["L_star_exponent"][i, x] = dv.exponent
            res["L_star_exponent_ci_low"][i, x], res["L_star_exponent_ci_high"][i, x] = dv.exponent_ci
            if dv.reason:
                reasons["L_star_amplitude"].append(f"{where}: {dv.reason}")
            ab = divergence_angle(thetas, ds["L_star"].values[i, :, x], ds["L_star_ci_low"].values[i, :, x],
                                  ds["L_star_ci_high"].values[i, :, x])
            res["theta_AB"][i, x] = ab.theta_AB
            res["theta_AB_ci_low"][i, x], res["theta_AB_ci_high"][i, x] = ab.theta_AB_ci
            res["theta_AB_amplitude"][i, x] = ab.amplitude
            if ab.reason:
                reasons["theta_AB"].append(f"{where}: {ab.reason}")
    for n, arr in res.items():
        ds[n] = (("D", "Xi"), arr)
    ds["alpha_n_low"] = (("D", "Xi"), n_low)
    ds["alpha_n_high"] = (("D", "Xi"), n_high)


def _physical(ph):
    # V_min's sign is not tested (it is flagged instead): a constant offset of L̃ (the ~D travelled
    # before any trapping) shifts V_min below zero without making the viscous branch any less real
    return bool(ph.K > 0 and ph.a > 0 and np.isfinite(ph.V_l))


def _across_speed(ds, s, reasons):
    Ds, thetas, Xis = ds["D"].values, ds["theta"].values, ds["Xi"].values
    names = ["K", "V_l", "a", "V_min"]
    res = {}
    for n in names:
        res[n] = np.full(Ds.size, np.nan)
        res[f"{n}_ci_low"] = np.full(Ds.size, np.nan)
        res[f"{n}_ci_high"] = np.full(Ds.size, np.nan)
    res["K_linear_from"] = np.full(Ds.size, np.nan)
    res["phenom_j"] = np.full(Ds.size, np.nan)
    res["V_min_free"] = np.full(Ds.size, np.nan)
    flag = np.zeros(Ds.size, dtype=np.int8)
    reasons["K"] = []
    t = int(np.argmin(np.abs(thetas - float(s["phenom_theta"])))) if thetas.size > 1 else 0
    theta_used = float(thetas[t])
    mode = s["phenom_viscous"]
    if mode not in ("auto", "per_D", "shared"):
        raise ValueError(f"phenom_viscous must be 'auto', 'per_D' or 'shared', got {mode!r}")
    if s["phenom_V_min"] not in ("free", "bounded"):
        raise ValueError(f"phenom_V_min must be 'free' or 'bounded', got {s['phenom_V_min']!r}")
    bounded = s["phenom_V_min"] == "bounded"
    res["phenom_viscous_from"] = np.full(Ds.size, np.nan)
    n_boot = max(int(s["n_boot"]), 200)
    fits, notes = {}, {}
    for i, D in enumerate(Ds):
        where = _label(D=D)
        if Xis.size < int(s["min_Xi"]):
            notes[i] = (f"{where}: the campaign has {Xis.size} X_i value(s) (< {s['min_Xi']}): "
                        "no friction-model fit")
            continue
        if thetas.size > 1 and abs(theta_used - float(s["phenom_theta"])) > float(s["phenom_theta_tol"]):
            notes[i] = f"{where}: no θ within {s['phenom_theta_tol']}° of {s['phenom_theta']}°"
            continue
        args = (ds["V_i"].values[i, t], ds["L_mean"].values[i, t], ds["L_mean_se"].values[i, t])
        fits[i] = (args, phenomenological(*args, n_boot=n_boot, seed=_point_seed(s["seed"], (i, 1 << 21)),
                                          V_min_bound=bounded))
        res["phenom_viscous_from"][i] = D
    physical = [i for i, (_, ph) in fits.items() if _physical(ph)]
    if mode != "per_D" and physical:
        donor = max(physical, key=lambda i: Ds[i])
        a_d, Vmin_d = fits[donor][1].a, fits[donor][1].V_min
        for i, (args, ph) in list(fits.items()):
            if i == donor or (mode == "auto" and i in physical):
                continue
            shared = phenomenological(*args, n_boot=n_boot, seed=_point_seed(s["seed"], (i, 1 << 22)),
                                      a=a_d, V_min=Vmin_d)
            fits[i] = (args, shared)
            res["phenom_viscous_from"][i] = Ds[donor]
            notes[i] = (f"{_label(D=Ds[i])}: a, V_min held at those of D={Ds[donor]:.6g} (paper's procedure)"
                        + (f"; per-D fit was not physical ({ph.reason or 'a ≤ 0 or V_min < 0'})"
                           if mode == "auto" else "") + (f"; {shared.reason}" if shared.reason else ""))
    for i, (_, ph) in fits.items():
        for n in names:
            res[n][i] = getattr(ph, n)
            res[f"{n}_ci_low"][i], res[f"{n}_ci_high"][i] = getattr(ph, f"{n}_ci")
        res["K_linear_from"][i], res["phenom_j"][i] = ph.linear_from, ph.j
        if ph.reason and i not in notes:
            notes[i] = f"{_label(D=Ds[i])}: {ph.reason}"
        res["V_min_free"][i] = ph.V_min_free
        if ph.V_min_negative or ph.V_min_at_bound:
            flag[i] = V_MIN_NEGATIVE if ph.V_min_negative else V_MIN_AT_BOUND
            what = (f"V_min = {100 * ph.V_min:.3g} cm/s < 0: an offset of L_mean as V -> 0, not a trapping speed"
                    if ph.V_min_negative else
                    f"V_min held at its bound 0 (the free fit gave {100 * ph.V_min_free:.3g} cm/s)")
            notes[i] = "; ".join(filter(None, [notes.get(i), f"{_label(D=Ds[i])}: {what}"]))
    reasons["K"] = [notes[i] for i in sorted(notes)]
    for n, arr in res.items():
        ds[n] = (("D",), arr)
    ds["V_min_flag"] = (("D",), flag, dict(V_MIN_FLAG_ATTRS))
    ds["phenom_theta"] = ((), theta_used)
