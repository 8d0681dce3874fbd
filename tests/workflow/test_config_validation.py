"""A bad config fails before any job runs, with one message naming the key, and writes nothing."""
import copy

import pytest

from conftest import planned, read_config, snakemake, write_config

CASES = {
    "unknown top-level key": (lambda c: c.update(colour="blue"), "colour"),
    "unknown campaign key": (lambda c: c["campaigns"]["histograms"].update(nballs=3), "nballs"),
    "negative diameter": (lambda c: c["campaigns"]["histograms"].update(D_mm=[-2]), "campaigns.histograms.D_mm"),
    "zero diameter": (lambda c: c["campaigns"]["histograms"].update(D_mm=[0]), "campaigns.histograms.D_mm"),
    "angle of 95 degrees": (lambda c: c["campaigns"]["histograms"].update(theta_deg=[95]),
                            "campaigns.histograms.theta_deg"),
    "angle of 0 degrees": (lambda c: c["campaigns"]["alpha_sweep"].update(theta_deg=[0, 2]),
                           "campaigns.alpha_sweep.theta_deg"),
    "r_min above r_max": (lambda c: c["beds"]["sand"].update(r_min_mm=0.5, r_max_mm=0.4), "beds.sand"),
    "fraction above 0.84": (lambda c: c["beds"]["sand"].update(fraction=0.9), "beds.sand.fraction"),
    "fraction of zero": (lambda c: c["beds"]["md"].update(fraction=0), "beds.md.fraction"),
    "empty list": (lambda c: c["campaigns"]["histograms"].update(Xi_cm=[]), "campaigns.histograms.Xi_cm"),
    "missing bed": (lambda c: c["campaigns"]["histograms"].update(bed="gravel"), "campaigns.histograms.bed"),
    "missing engine": (lambda c: c["campaigns"]["histograms"].update(engine="lattice_boltzmann"),
                       "campaigns.histograms.engine"),
    "V_i campaign without gravity": (lambda c: c["engines"]["dem3d"].update(g_m_s2=0), "campaigns.md_energy.V_i_cm_s"),
    "figure naming a missing campaign": (lambda c: c["figures"]["fig01"].update(campaign="nowhere"),
                                         "figures.fig01.campaign"),
    # Limits the jobs themselves would reject (beds.generate, the engines, the bed diagnostics):
    "height jitter above r_min": (lambda c: c["beds"]["sand"].update(height_jitter_mm=1.5 * c["beds"]["sand"]["r_min_mm"]),
                                  "beds.sand.height_jitter_mm"),
    "bed shorter than two grains": (lambda c: c["beds"]["md"].update(length_cm=0.1), "beds.md.length_cm"),
    "bed narrower than two grains": (lambda c: c["beds"]["md"].update(width_cm=0.15), "beds.md.width_cm"),
    "bed too small for three grains": (lambda c: c["beds"]["md"].update(length_cm=0.2, width_cm=0.2, fraction=0.5),
                                       "beds.md"),
    "ball reaching its periodic image": (lambda c: c["campaigns"]["histograms"].update(D_mm=[30]),
                                         "campaigns.histograms.D_mm"),
    "traced ball reaching its periodic image": (lambda c: c["traces"]["md_runs"].update(D_mm=19.5),
                                                "traces.md_runs.D_mm"),
    "contact so soft a ball at rest overlaps": (lambda c: c["engines"]["dem3d"].update(t_c_s=0.01),
                                                "engines.dem3d.t_c_s"),
    "2D disk no larger than the grains": (lambda c: c["campaigns"]["stochastic"].update(D_mm=[0.8]),
                                          "campaigns.stochastic.D_mm"),
    "2D model at 80 degrees": (lambda c: c["campaigns"]["stochastic"].update(theta_deg=[80]),
                               "campaigns.stochastic.theta_deg"),
    "2D model without gravity": (lambda c: c["engines"]["bds2d"].update(g_m_s2=0), "engines.bds2d.g_m_s2"),
    "grid value with no plain decimal name": (lambda c: c["campaigns"]["histograms"].update(D_mm=[2e-7]),
                                              "campaigns.histograms.D_mm"),
    "NaN angle": (lambda c: c["campaigns"]["histograms"].update(theta_deg=[float("nan")]),
                  "campaigns.histograms.theta_deg[0]"),
    "NaN bed fraction": (lambda c: c["beds"]["sand"].update(fraction=float("nan")), "beds.sand.fraction"),
    "infinite run time": (lambda c: c["engines"]["dem3d"].update(t_max_s=float("inf")), "engines.dem3d.t_max_s"),
    "infinite run-up": (lambda c: c["campaigns"]["histograms"].update(Xi_cm=[float("inf")]),
                        "campaigns.histograms.Xi_cm"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_config_fails_before_any_job(workflow_copy, case):
    edit, key = CASES[case]
    config = copy.deepcopy(read_config(workflow_copy))
    edit(config)
    write_config(workflow_copy, config)
    result = snakemake(workflow_copy, "-n", "--cores", "1", check=False)
    assert result.returncode != 0
    errors = [line for line in result.output.splitlines() if "config error" in line]
    assert len(errors) == 1, result.output[-2000:]
    assert key in errors[0], errors[0]
    assert not (workflow_copy / "results").exists()


def test_default_config_plans_every_stage(workflow_copy):
    """`snakemake -n` on the default config plans beds, batches, traces, cubes, fits, figures and reports."""
    config = read_config(workflow_copy)
    jobs = planned(workflow_copy)
    rules = {rule for rule, _ in jobs}
    paper_figures = {f"figure_{fig}" for fig in config["figures"] if fig not in ("table1", "energy_ledger")}
    assert rules == {"code_stamp", "kernels", "bed", "bed_figure", "simulate", "trace", "cube", "fit", "regime_map",
                     "table1", "energy_ledger", "scorecard"} | paper_figures
    assert {out for rule, out in jobs if rule == "cube"} == {f"results/cubes/{c}.nc" for c in config["campaigns"]}


def test_slurm_profile_plans_the_default_workflow(workflow_copy):
    """The SLURM profile (executor plugin, per-rule resources, grouped batches) passes a dry run."""
    result = snakemake(workflow_copy, "--profile", "profiles/slurm", "-n")
    assert "simulate" in result.output and "Job stats" in result.output
