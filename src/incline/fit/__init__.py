"""Statistics of the stopping distances: censoring-aware α, L*, θ_T, the friction model, regimes.

Public: exponential_tail, kaplan_meier_median, mean_trapped, transition_angle, L_star_divergence, divergence_angle,
alpha_linear, alpha_exponential, phenomenological, model_L, linear_intercept, classify_regime, fit_campaign
(and their result dataclasses).
SI units; angles in degrees. Degenerate inputs give NaN with a `reason`, never an exception.
"""
from .campaign import DEFAULTS, fit_campaign
from .phenomenological import PhenomFit, linear_intercept, model_L, phenomenological
from .regimes import REGIME_A, REGIME_B, REGIME_C, REGIME_NONE, classify_regime
from .survival import MedianFit, kaplan_meier, kaplan_meier_median, mean_trapped
from .tails import TailFit, auto_L0, exponential_tail
from .transition import (
                         DivergenceAngleFit,
                         DivergenceFit,
                         L_star_divergence,
                         TransitionFit,
                         alpha_exponential,
                         alpha_linear,
                         divergence_angle,
                         transition_angle,
)

__all__ = [
    "TailFit", "auto_L0", "exponential_tail", "MedianFit", "kaplan_meier", "kaplan_meier_median", "mean_trapped",
    "DivergenceAngleFit", "DivergenceFit", "TransitionFit", "divergence_angle",
    "L_star_divergence", "alpha_exponential", "alpha_linear", "transition_angle",
    "PhenomFit", "linear_intercept", "model_L", "phenomenological",
    "REGIME_A", "REGIME_B", "REGIME_C", "REGIME_NONE", "classify_regime", "DEFAULTS", "fit_campaign",
]
