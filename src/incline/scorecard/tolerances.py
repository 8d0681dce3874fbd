"""What the scorecard holds fixed before any result is seen: tolerances, roles, the note on the paper's a.

Public: TOLERANCES, CALIBRATION_TARGETS, THETA_AB_BRACKET, PAPER_A_NOTE.
Tolerances are never tuned to a result. A row's role is "calibration" when its paper value is a target
of the calibration protocol (the loss may use it, so passing it shows the fit, not the physics),
"validation" for every other number or claim of the paper, and "setup" for the settings we choose.
"""

TOLERANCES = {
    "alpha_rel": 0.30,            # α (cm⁻¹) of Fig. 1, relative
    "tail_pvalue_min": 0.01,      # an exponential tail is rejected below this LR-test p-value
    "peak_over_D": (0.5, 2.0),    # "distributions peak at L of the order of D": L0/D in this range
    "theta_deg": 0.5,             # θ_T and θ_AB, absolute (degree)
    "branch_slack_deg": 0.5,      # linear below 4°, exponential above 5°: split in [4 − s, 5 + s]
    "exponent_abs": 0.5,          # L* ∝ |θ − θ_T|^−p with p = 1
    "theta_T_spread_deg": 0.5,    # θ_T at the two launch speeds of Fig. 5 may differ by this
    "V_i_rel": 0.20,              # the launch speeds 5 and 45 cm/s of Fig. 5
    "narrow_cv_max": 0.5,         # "dispersion very small": std/mean of L at 2° at most this
    "linear_from_rel": 0.5,       # the X_i where L̃ turns linear in V_i² (Fig. 7), relative
    "K_rel": 0.30,                # Table I K, relative
    "V_l_rel": 0.30,              # Table I V_l, relative
    "V_min_zero_cm_s": 1.0,       # "V_min consistent with zero": |V_min| below this, or 0 in the CI
    "threshold_abs_cm_s": 2.0,    # trapping speed threshold (3 and 6.5 cm/s), absolute
    "travel_rel": 0.5,            # "travel about 15 cm before trapping", relative
    "D_match_mm": 0.05,           # a fitted D stands for the paper's D when this close
    "D_near_mm": 0.5,             # looser, for the D = 6 mm video claims, matched to our nearest D (6.3 mm)
    "theta_match_deg": 0.1,       # a fitted θ stands for the paper's θ when this close
    "rolling_onset_abs_cm_s": 3.5,  # rolling onset ~7 cm/s (Sec. V), absolute
    "onset_spread_cm_s": 3.0,     # the onset speed is independent of V_i: max − min at most this
    "jump_ratio_min": 2.0,        # long jumps first: mean early jump / mean late jump at least this
    "trapped_min": 0.95,          # "trapped" at an angle: at least this fraction of the balls trapped
    "moving_trapped_max": 0.05,   # "moving" (regime B) at an angle: at most this fraction trapped
    "setup_rel": 1e-6,            # a setting equals the paper's within this relative difference
}

# θ_AB(10.3 mm) = 2.5° as the calibration protocol states it: trapped at 2°, moving at 2.75°.
THETA_AB_BRACKET = {"D_mm": 10.3, "trapped_deg": 2.0, "moving_deg": 2.75}

# The calibration targets: wave 2's θ_T(2 mm) = 4.6°, θ_AB(10.3 mm) = 2.5° (its row and its bracket),
# and K(10.3 mm) = 0.5 m/s² (Table I, and the same K as Sec. IV.B's 50 cm/s² example); wave 3's
# (config calibration.gauss_newton.targets) θ_AB(3 mm) = 4.4° and α(5°, 2 mm) = 0.5 cm⁻¹.
CALIBRATION_TARGETS = frozenset({
    "fig02.theta_T.D2",
    "fig04.theta_AB.D10.3",
    "fig04.theta_AB.D3",
    "fig01.alpha.theta5",
    "fig04.trapped.D10.3.theta2",
    "fig04.moving.D10.3.theta2.75",
    "table1.K.D10.3",
    "table1.example.deceleration",
})

PAPER_A_NOTE = (
    "The paper's a = 0.03 s⁻¹ (Sec. IV.B) contradicts its own distances: below V_l the model's "
    "viscous travel is (V_l − V_min)/a, which for D = 10.3 mm (V_l = 20.7 cm/s, V_min ≈ 0) is "
    "≈ 690 cm, whereas its balls travel ~15 cm before trapping. Its 'maximum viscous deceleration "
    "0.6 cm/s²' is the same a times V_l. We fit a rather than copy it; the rows that rest on it are "
    "marked n/a or carry this note."
)
