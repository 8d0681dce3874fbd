# The sensitivity map's reading of each scorecard row that it (or the draws beside it) speaks to: which lever
# reaches the paper, if any. Written by a person from the full map on the 24 cm bed at the default point
# (docs/runs/wide_bed_map_summary.md, `snakemake --cores 2 sensitivity` on a fresh clone of e0c4312, with its
# five bed draws; docs/calibration.md, "The full map on the wide bed"); re-read 2026-12-21 from the 2 cm
# strip's map (docs/runs/sensitivity_summary_adopted.md, 1bac66a), which it replaces. tests/fit/test_standing.py holds every "parameter" and "model-form" verdict below to the
# summary's steps (parameter: the best step reaches the paper in at most incline.scorecard.standing's
# REACHABLE_STEPS steps; model-form: no step does). After a new map, read its summary.md again and edit this.
#
# verdict: parameter (a model parameter reaches the paper), model-form (no parameter of the model does),
#          draw (the row moves with the bed's draw by a large share of its tolerance), sampling (its spread over
#          draws is no more than its balls' sampling error: docs/runs/wave4_map_summary.md), target (a calibration
#          target the search did not bring in), not in the map.
# doc: where to read why (relative to the repository root).
rows:
  table1.K.D2:
    verdict: model-form
    why: "no parameter reaches it on the 24 cm bed: the radius spread, the strongest lever, is 24 steps away; the small ball's impacts are too glancing (energy ledger)"
    doc: docs/sensitivity.md
  table1.K.D3:
    verdict: model-form
    why: "no parameter reaches it on the 24 cm bed: the radius spread is 13 steps away, every contact parameter 34 or more"
    doc: docs/sensitivity.md
  table1.K.D4.7:
    verdict: parameter
    parameter: radius_spread up
    why: "the radius spread up, 4.8 steps, at +6.2 tolerances per step on α(5°)"
    doc: docs/sensitivity.md
  energy.travel_before_trapping:
    verdict: parameter
    parameter: radius_spread down
    why: "the radius spread down (6.1 steps) or μ_r down (6.9), the first breaking α(5°) by 6.2 tolerances a step, the second the 10.3 mm ball's 2.75° row by 10"
    doc: docs/sensitivity.md
  fig01.peak.theta3.5:
    verdict: parameter
    parameter: radius_spread up
    why: "the radius spread up, 1.2 steps, at +6.2 tolerances per step on α(5°); μ_r up (3.9 steps) breaks the 10.3 mm ball's 2.75° row"
    doc: docs/sensitivity.md
  fig01.peak.theta5:
    verdict: parameter
    parameter: radius_spread up
    why: "as at 3.5° (the map measures the peak at 3.5° only)"
    doc: docs/sensitivity.md
  table1.V_l.D2:
    verdict: draw
    why: "on the 24 cm bed its SD over five draws is 4.45 tolerances, 2.41 of them the bed's (3.1–6.0 cm/s); a step of μ down moves it 2.5 tolerances"
    doc: docs/calibration.md
  table1.V_l.D3:
    verdict: draw
    why: "on the 24 cm bed its SD over five draws is 1.51 tolerances, 0.96 of them the bed's; no step moves it outside its CI of 0"
    doc: docs/calibration.md
  table1.V_l.D4.7:
    verdict: draw
    why: "on the 24 cm bed its SD over five draws is 0.65 tolerance, 0.47 of them the bed's (8.6–12.0 cm/s); no step moves it outside its CI of 0"
    doc: docs/calibration.md
  fig01.alpha.theta3.5:
    verdict: draw
    why: "on the 24 cm bed its SD over five draws is 1.7 tolerances, 1.5 of them the bed's (seed 3 reads 7.84 cm⁻¹, the others 3.89–4.99)"
    doc: docs/calibration.md
  fig01.alpha.theta5:
    verdict: sampling
    why: "on the 24 cm bed its SD over five draws (0.071 cm⁻¹, 0.47 tolerance) is below its balls' sampling error at 128 balls (0.075): more balls, not another draw"
    doc: docs/calibration.md
  fig01.exponential_tail.theta3.5:
    verdict: draw
    why: "the tail test fails on 3 of 8 bed draws at each angle"
    doc: docs/calibration.md
  fig01.exponential_tail.theta5:
    verdict: draw
    why: "the tail test fails on 3 of 8 bed draws at each angle"
    doc: docs/calibration.md
  fig05.theta_T.Xi0.3:
    verdict: draw
    why: "on the 24 cm bed its SD over five draws is 0.51 tolerance, 0.36 of them the bed's (3.61–4.09°)"
    doc: docs/calibration.md
  fig04.theta_AB.D3:
    verdict: target
    why: "on the 24 cm bed it is 5.04–5.05° on all five draws (SD 0.01 tolerance; its balls' resampling SE 0.21°), 0.6° above the paper on every surface; wave 4's step toward it was rejected"
    doc: docs/calibration.md
