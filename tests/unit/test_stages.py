"""The stage layer: one entry shape, paper units to SI in one place, a log per job, derived code inputs."""
import logging
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from incline.stages import deps, table1
from incline.stages._job import stage
from incline.units import si

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"


def test_si_drops_the_unit_and_divides_as_the_library_did():
    settings = {"D_mm": "2", "theta_deg": "3.5", "Xi_cm": 0.3, "v_stop_cm_s": 0.1, "t_c_s": 5e-5,
                "g_m_s2": 9.81, "L0_mm": "auto", "e_n": 0.6, "clip_normal_force": False, "seed": 7}
    assert si(settings) == {"D": 2 / 1000, "theta": 3.5, "Xi": 0.3 / 100, "v_stop": 0.1 / 100, "t_c": 5e-5,
                            "g": 9.81, "L0": "auto", "e_n": 0.6, "clip_normal_force": False, "seed": 7}


def test_si_refuses_two_keys_for_one_quantity():
    with pytest.raises(ValueError, match="D_mm"):
        si({"D_mm": 2, "D_cm": 0.2})


def test_a_stage_writes_its_outputs_and_a_log(tmp_path):
    outputs = {kind: tmp_path / f"table1.{kind}" for kind in ("csv", "md", "tex")}
    log = tmp_path / "logs" / "table1.log"
    table1.run({"fit": DATA / "fits" / "speeds.nc", "paper": ROOT / "config" / "paper_values.yaml"},
               outputs, {}, [log])
    assert all(path.read_text() for path in outputs.values())
    text = log.read_text()
    assert "incline.stages.table1" in text and "done in" in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["logs", "table1.csv", "table1.md", "table1.tex"]


def test_a_failing_stage_logs_the_traceback_and_leaves_no_output(tmp_path):
    outputs = {kind: tmp_path / f"table1.{kind}" for kind in ("csv", "md", "tex")}
    log = tmp_path / "table1.log"
    with pytest.raises(FileNotFoundError):
        table1.run({"fit": tmp_path / "missing.nc", "paper": ROOT / "config" / "paper_values.yaml"},
                   outputs, {}, log)
    text = log.read_text()
    assert "failed after" in text and "Traceback" in text and "missing.nc" in text
    assert not any(path.exists() for path in outputs.values())


def test_library_records_and_warnings_of_a_job_go_to_its_log_and_stop_there(tmp_path):
    @stage
    def run(inputs, outputs, params, log):
        logging.getLogger("incline.fit.tails").info("a library record")
        warnings.warn("a numerical warning", RuntimeWarning, stacklevel=1)

    log = tmp_path / "job.log"
    run({}, {}, {"n_boot": 3}, log)
    logging.getLogger("incline.fit.tails").warning("after the job")
    text = log.read_text()
    assert "a library record" in text and "a numerical warning" in text and "'n_boot': 3" in text
    assert "after the job" not in text


@pytest.fixture
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)   # the rules name code paths relative to the workflow's folder


def test_figure_code_holds_the_modules_its_plot_imports(at_root):
    """Fig. 5 draws with Fig. 4's curves: its code inputs hold median_vs_theta.py and the style sheet."""
    files = deps.code_files("incline.stages.figure", "incline.figures.median_two_speeds")
    assert "src/incline/figures/median_vs_theta.py" in files
    assert "src/incline/figures/incline.mplstyle" in files
    assert "src/incline/figures/stopping_histograms.py" not in files


def test_stage_code_follows_relative_imports_and_stops_at_run_time_choices(at_root):
    fit_files = deps.code_files("incline.stages.fit")
    assert "src/incline/records.py" in fit_files      # through fit/campaign.py's `from ..records import`
    simulate_files = deps.code_files("incline.stages.simulate")
    assert "src/incline/engines.py" in simulate_files
    assert not any("dem3d" in f or "bds2d" in f for f in simulate_files)  # the rule names the engine
    assert "src/incline/dem3d/kernel.py" in deps.code_files("incline.stages.simulate", "incline.dem3d")


def test_deps_reads_the_source_without_running_it(tmp_path):
    package = tmp_path / "incline"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("raise SystemExit('executed')\n\ndef f():\n    from incline.sub import b\n")
    (package / "sub" / "__init__.py").write_text("")
    (package / "sub" / "b.py").write_text("from . import c\nfrom ..d import name\nimport numpy\n")
    (package / "sub" / "c.py").write_text("")
    (package / "sub" / "table.csv").write_text("1\n")
    (package / "d.py").write_text("name = 1\n")
    (package / "unused.py").write_text("")
    files = deps.code_files("incline.a", src=tmp_path)
    assert files == sorted(str(tmp_path / p) for p in (
        "incline/__init__.py", "incline/a.py", "incline/d.py", "incline/sub/__init__.py", "incline/sub/b.py",
        "incline/sub/c.py", "incline/sub/table.csv"))


def test_a_missing_module_is_named(at_root):
    with pytest.raises(ModuleNotFoundError, match="incline.nowhere"):
        deps.code_files("incline.nowhere")


def test_a_stamp_changes_exactly_when_a_file_does(tmp_path):
    """The code stamp is one SHA-256 per file: same bytes, same stamp; one byte more, another stamp."""
    import hashlib
    files = [tmp_path / "a.py", tmp_path / "b.py"]
    for f in files:
        f.write_text(f"# {f.name}\n")
    stamp = tmp_path / "code" / "x.sha256"
    deps.write_stamp([str(f) for f in files], stamp)
    first = stamp.read_text()
    assert first.splitlines()[0] == f"{hashlib.sha256(b'# a.py' + bytes([10])).hexdigest()}  {files[0]}"
    files[1].write_text("# b.py\n")       # rewritten as it was
    deps.write_stamp([str(f) for f in files], stamp)
    assert stamp.read_text() == first
    files[1].write_text("# b.py \n")
    deps.write_stamp([str(f) for f in files], stamp)
    lines, before = stamp.read_text().splitlines(), first.splitlines()
    assert lines[0] == before[0] and lines[1] != before[1]


STAGES = sorted(p.stem for p in (ROOT / "src" / "incline" / "stages").glob("[a-z]*.py") if p.stem != "deps")


@pytest.mark.parametrize("stage", STAGES)
def test_importing_a_stage_loads_no_numba(stage):
    """A stage's module loads neither numba nor an engine: a job pays for the kernel it calls, when it calls it."""
    code = (f"import sys; import incline.stages.{stage}; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'numba'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_a_job_s_threads_are_numba_s_threads(tmp_path):
    """A job given one thread runs numba's parallel loops on one, whatever the host's CPU count, and
    so does the simulate script (snakemake.threads): numba is not yet imported when the stage starts,
    so the thread pool is sized by it; where numba is imported already, its count is set, within that pool."""
    script = f"""
import sys
from incline.stages._job import stage

@stage
def run(inputs, outputs, params, log):
    import numba
    print(numba.config.NUMBA_NUM_THREADS, numba.get_num_threads())

assert "numba" not in sys.modules
run({{}}, {{}}, {{}}, {str(tmp_path / "job.log")!r}, threads=1)
import numba
from incline.stages._job import use_threads
use_threads(2)
print(numba.get_num_threads())
"""
    env = {"NUMBA_NUM_THREADS": "2", "PATH": "/usr/bin:/bin", "PYTHONPATH": str(ROOT / "src")}
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, check=True)
    assert out.stdout.split() == ["1", "1", "1"]
    assert "snakemake.threads" in (ROOT / "workflow" / "scripts" / "simulate.py").read_text()
