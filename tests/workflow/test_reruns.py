"""Edit the config or the code, rerun only what changed (README, "Editing the config and rerunning").

One real run of the tiny config; each test edits a copy of the finished tree and compares the jobs
`snakemake -n` plans with the exact set the edit should touch.
"""
import pytest

from incline.config import bed_file

from conftest import planned, read_config, snakemake, tiny_copy, write_config

pytestmark = pytest.mark.slow


def batch_outputs(config, campaign, batches=None):
    c = config["campaigns"][campaign]
    from incline import config as grid
    n = grid.batch_count(c["n_balls"], grid.batch_size(config, c["engine"]))
    return {("simulate", f"results/sims/{c['engine']}/{c['bed']}/D{D}/theta{t}/Xi{X}/batch{b}.nc")
            for D, t, X in grid.campaign_points(config, campaign) for b in (batches or range(n))}


def restamped(tree, edited):
    """The code_stamp jobs an edit to src/<edited> replans: those whose stamp lists the file."""
    path = f"src/{edited}"
    return {("code_stamp", str(stamp.relative_to(tree))) for stamp in (tree / "results" / "code").glob("*.sha256")
            if any(line.split("  ", 1)[1] == path for line in stamp.read_text().splitlines())}


def downstream(config, campaigns, traces=False):
    """The cube, fit, figure, table and scorecard jobs that follow from changed campaigns/traces."""
    from incline.figures import FIGURES
    jobs = set()
    for name in campaigns:
        jobs |= {("cube", f"results/cubes/{name}.nc"), ("fit", f"results/fits/{name}.nc")}
    scored = False
    for fig, options in config["figures"].items():
        if options.get("campaign") in campaigns or (traces and "traces" in options):
            if fig == "table1":
                jobs.add(("table1", "results/tables/table1.csv"))
            elif fig == "energy_ledger":
                jobs.add(("energy_ledger", "results/figures/energy_ledger.png"))
            else:
                jobs.add((f"figure_{fig}", f"results/figures/{fig}_{FIGURES[fig]}.png"))
            scored |= fig in {f"fig{n:02d}" for n in range(1, 10)} or traces
    if campaigns:
        jobs.add(("regime_map", "results/figures/regime_map.png"))
    if scored:
        jobs.add(("scorecard", "results/scorecard.md"))
    return jobs


def test_second_dry_run_has_nothing_to_do(tree):
    assert planned(tree) == set()


def test_adding_one_theta_runs_only_its_batches_and_that_campaign(tree):
    config = read_config(tree)
    config["campaigns"]["sweep"]["theta_deg"].append(4.2)
    write_config(tree, config)
    new = {job for job in batch_outputs(config, "sweep") if "theta4.2/" in job[1]}
    assert planned(tree) == new | downstream(config, {"sweep"})


def test_raising_n_balls_runs_only_the_new_batches(tree):
    config = read_config(tree)
    config["campaigns"]["sweep"]["n_balls"] += config["batch_size"]
    write_config(tree, config)
    assert planned(tree) == batch_outputs(config, "sweep", batches=[1]) | downstream(config, {"sweep"})


def test_batches_per_job_groups_a_points_batches_and_reruns_only_the_grown_files(tree):
    """Three batches at two per job: files batch0 (batches 0-1, grown from one batch) and batch2 (new); the
    points that still need one batch keep their files."""
    config = read_config(tree)
    config["campaigns"]["sweep"]["n_balls"] = 3 * config["batch_size"]
    config["batches_per_job"] = 2
    write_config(tree, config)
    assert planned(tree) == batch_outputs(config, "sweep", batches=[0, 2]) | downstream(config, {"sweep"})


def test_a_figure_option_reruns_that_figure_only(tree):
    config = read_config(tree)
    config["figures"]["fig01"]["bins"] = 7
    write_config(tree, config)
    assert planned(tree) == {("figure_fig01", "results/figures/fig01_stopping_histograms.png")}


def dem3d_campaigns(config):
    return {name for name, c in config["campaigns"].items() if c["engine"] == "dem3d"}


def trace_jobs(config):
    from incline import config as grid
    return {("trace", f"results/traces/{t['engine']}/{t['bed']}/D{D}/theta{th}/Vi{V}/trace.nc")
            for name, t in config["traces"].items() for D, th, V in grid.trace_points(config, name)}


def test_dem3d_restitution_reruns_every_dem3d_batch_and_no_bds2d_batch(tree):
    config = read_config(tree)
    config["engines"]["dem3d"]["e_n"] = 0.55
    write_config(tree, config)
    campaigns = dem3d_campaigns(config)
    expected = set().union(*(batch_outputs(config, c) for c in campaigns))
    assert planned(tree) == expected | trace_jobs(config) | downstream(config, campaigns, traces=True)


def test_the_ledgers_sample_reruns_every_dem3d_batch_and_no_trace(tree):
    """engines.dem3d.ledger_every is a batch setting: it changes what a batch books, never a trajectory."""
    config = read_config(tree)
    config["engines"]["dem3d"]["ledger_every"] = 3
    write_config(tree, config)
    campaigns = dem3d_campaigns(config)
    expected = set().union(*(batch_outputs(config, c) for c in campaigns))
    assert planned(tree) == expected | downstream(config, campaigns)


def test_editing_a_bed_reruns_that_bed_and_what_stands_on_it(tree):
    config = read_config(tree)
    config["beds"]["sand"]["height_jitter_mm"] = 0.05
    write_config(tree, config)
    campaigns = {name for name, c in config["campaigns"].items() if c["bed"] == "sand"}
    expected = {("bed", bed_file(config, "sand")), ("bed_figure", "results/figures/bed_sand.png")}
    expected |= set().union(*(batch_outputs(config, c) for c in campaigns))
    assert planned(tree) == expected | downstream(config, campaigns)


def kernel_jobs(*engines):
    return {("kernels", f"results/code/{engine}-kernels.txt") for engine in engines}


def test_editing_the_dem3d_source_reruns_dem3d_work_only(tree):
    with open(tree / "src" / "incline" / "dem3d" / "kernel.py", "a") as handle:
        handle.write("\n# an edit\n")
    config = read_config(tree)
    campaigns = dem3d_campaigns(config)
    expected = set().union(*(batch_outputs(config, c) for c in campaigns)) | kernel_jobs("dem3d")
    assert planned(tree) == (expected | trace_jobs(config) | downstream(config, campaigns, traces=True)
                             | restamped(tree, "incline/dem3d/kernel.py"))


def test_editing_a_figure_module_reruns_that_figure_only(tree):
    with open(tree / "src" / "incline" / "figures" / "stopping_histograms.py", "a") as handle:
        handle.write("\n# an edit\n")
    assert planned(tree) == ({("figure_fig01", "results/figures/fig01_stopping_histograms.png")}
                             | restamped(tree, "incline/figures/stopping_histograms.py"))


@pytest.mark.parametrize("module, figs", [("median_vs_theta", ("fig04", "fig05")),
                                          ("mean_vs_runup", ("fig07", "fig09"))])
def test_editing_a_shared_figure_module_reruns_every_figure_that_imports_it(tree, module, figs):
    """Fig. 5 draws Fig. 4's curves and Fig. 9 uses Fig. 7's linear part: the code inputs, derived from the
    imports, make an edit to the shared module rerun both figures and nothing else."""
    from incline.figures import FIGURES
    with open(tree / "src" / "incline" / "figures" / f"{module}.py", "a") as handle:
        handle.write("\n# an edit\n")
    assert planned(tree) == ({(f"figure_{fig}", f"results/figures/{fig}_{FIGURES[fig]}.png") for fig in figs}
                             | restamped(tree, f"incline/figures/{module}.py"))


def test_editing_the_ball_record_reruns_all_but_the_beds(tree):
    """records.py is imported by both engines, the cubes and the fits: every batch, trace, cube, fit and what
    follows reruns; the beds, which never touch a ball record, do not. The bed figures do: they draw with
    figures._common, which imports records (for TRAPPED)."""
    with open(tree / "src" / "incline" / "records.py", "a") as handle:
        handle.write("\n# an edit\n")
    config = read_config(tree)
    campaigns = set(config["campaigns"])
    expected = set().union(*(batch_outputs(config, c) for c in campaigns)) | kernel_jobs("dem3d", "bds2d")
    bed_figures = {("bed_figure", f"results/figures/bed_{bed}.png") for bed in config["beds"]}
    assert planned(tree) == (expected | trace_jobs(config) | downstream(config, campaigns, traces=True) | bed_figures
                             | restamped(tree, "incline/records.py"))


def test_a_touched_source_with_the_same_bytes_reruns_nothing(tree):
    """A checkout that rewrites a file as it was (newer mtime, same content) reruns no job: Snakemake
    compares the checksum of a newer input with the one it recorded (profiles/default:
    max-checksum-file-size), so not even the file's code stamp is rebuilt."""
    import os
    kernel = tree / "src" / "incline" / "dem3d" / "kernel.py"
    later = kernel.stat().st_mtime + 60
    os.utime(kernel, (later, later))
    assert planned(tree) == set()


def test_no_job_but_a_code_stamp_lists_a_source_file(tree):
    """A job's code input is its rule's stamp (a digest per source file), so the scheduler's work per pass
    does not grow with the number of source files times the number of ready batches."""
    out = snakemake(tree, "-n", "--cores", "1", "--forceall").output.splitlines()
    inputs = {}
    for i, line in enumerate(out[:-1]):
        rule = line.strip().removeprefix("local").removeprefix("rule ").rstrip(":")
        if line.strip().startswith(("rule ", "localrule ")) and out[i + 1].strip().startswith("input:"):
            inputs.setdefault(rule, []).append(out[i + 1].split(":", 1)[1])
    assert {"simulate", "cube", "fit", "figure_fig01", "code_stamp"} <= set(inputs)
    for rule, lines in inputs.items():
        if rule == "code_stamp":
            assert all("src/incline/" in i for i in lines)
        elif rule != "all":     # the default target runs no code
            assert all("results/code/" in i and "src/" not in i for i in lines), rule
    stamp = (tree / "results" / "code" / "stages.simulate+dem3d.sha256").read_text()
    assert "  src/incline/dem3d/kernel.py\n" in stamp


def cube_targets(config):
    return [f"results/cubes/{name}.nc" for name in config["campaigns"]]


def test_fresh_run_on_one_core_and_one_thread_gives_identical_cubes(tiny_finished, tmp_path):
    """Same config and seed: identical cubes, whatever the job order, core count or numba threads."""
    import os
    import subprocess
    import sys
    import xarray as xr
    workdir = tiny_copy(tmp_path / "wf")
    config = read_config(workdir)
    env = dict(os.environ, NUMBA_NUM_THREADS="1")
    subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", *cube_targets(config)],
                   cwd=workdir, env=env, check=True, capture_output=True)
    for target in cube_targets(config):
        ours, theirs = (xr.load_dataset(root / target) for root in (workdir, tiny_finished))
        for cube in (ours, theirs):
            cube.attrs.pop("git_commit")  # provenance: other commits may land between the two runs
        xr.testing.assert_identical(ours, theirs)


def test_forcerun_of_a_figure_rebuilds_identical_bytes(tree):
    stem = "results/figures/fig01_stopping_histograms"
    before = {ext: (tree / f"{stem}.{ext}").read_bytes() for ext in ("png", "pdf")}
    snakemake(tree, "--cores", "1", "--forcerun", f"{stem}.png")
    for ext, content in before.items():
        assert (tree / f"{stem}.{ext}").read_bytes() == content, ext
    assert planned(tree) == set()


def test_report_holds_every_figure_table_and_scorecard(tree):
    snakemake(tree, "--report", "results/report.html")
    report = (tree / "results" / "report.html").read_text(errors="replace")
    config = read_config(tree)
    from incline.figures import FIGURES
    for fig in config["figures"]:
        special = {"table1": "table1.csv", "energy_ledger": "energy_ledger.png"}
        name = special[fig] if fig in special else f"{fig}_{FIGURES[fig]}.png"
        assert name in report, name
    for name in ("scorecard.md", "regime_map.png", "bed_sand.png"):
        assert name in report, name
