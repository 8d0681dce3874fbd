"""What a person sees when a job fails on a damaged input (README, "When a job fails"): the job prints
the one line of incline.inputs.DamagedInput and nothing else, no traceback, and its log holds that line
as its one error. Around it stays Snakemake's own report of any failed job, which we cannot turn off
without losing it for every other failure: the RuleException naming the rule's file and the exit
status, and the "Error in rule" block listing the job's inputs, outputs and log."""
import re

import pytest

from incline import cubes, inputs

from conftest import snakemake

pytestmark = pytest.mark.slow
BATCH = "results/sims/dem3d/sand/D2/theta3.5/Xi0.2/batch0.nc"
CUBE = "results/cubes/sweep.nc"
LOG = "logs/cube/sweep.log"


def damaged_line(tree, path, monkeypatch):
    """The message DamagedInput gives for the file at `path`, named as the job names it (relative)."""
    monkeypatch.chdir(tree)
    with pytest.raises(inputs.DamagedInput) as error:
        inputs.load_netcdf(path, "batch", cubes.BATCH_VARIABLES)
    return str(error.value)


def test_a_damaged_batch_fails_its_job_with_one_line_and_no_traceback(tree, monkeypatch):
    data = (tree / BATCH).read_bytes()
    (tree / BATCH).write_bytes(data[: len(data) // 2])
    line = damaged_line(tree, BATCH, monkeypatch)
    result = snakemake(tree, "--cores", "1", CUBE, check=False)
    console = result.output
    assert result.returncode != 0
    assert "Traceback" not in console, console
    assert console.splitlines().count(line) == 1, console   # the line alone, not inside another
    assert sum(BATCH in text for text in console.splitlines() if "rebuild it with" in text) == 1, console
    # What Snakemake adds to any failed job's output (README): the job's start block before the line;
    # its RuleException, its error block and its exit after it.
    before, after = console.split(line, 1)
    assert re.search(r"^localrule cube:\n    input: .*" + re.escape(BATCH), before, re.MULTILINE), before
    assert re.search(r"^RuleException:\nCalledProcessError in file \"[^\"]+/aggregate\.smk\", line \d+:\n"
                     r"Command '.*' returned non-zero exit status 1\.$", after, re.MULTILINE), after
    assert re.search(r"^Error in rule cube:\n(    .*\n)*    input: .*" + re.escape(BATCH)
                     + r".*\n(    .*\n)*    log: " + re.escape(LOG), after, re.MULTILINE), after
    assert "Exiting because a job execution failed" in after, after
    run_log = max((tree / ".snakemake" / "log").glob("*.snakemake.log"), key=lambda path: path.stat().st_mtime)
    assert "rebuild it with" not in run_log.read_text()   # Snakemake's log of the run keeps no job's output

    log = (tree / LOG).read_text()
    assert "Traceback" not in log, log
    errors = [record.split(" ERROR: ", 1)[1] for record in log.splitlines() if " ERROR: " in record]
    assert errors == [line], log
