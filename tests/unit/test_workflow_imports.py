"""What the Snakefile imports from incline at every start loads none of the heavy numerical libraries.

Every `snakemake` start, and on a cluster every job's own Snakemake start, parses the Snakefile and so
runs these imports. With scipy and matplotlib among them a start took 5.2 s instead of 3.2 s (README,
"Budgets"); the modules import them inside the functions that compute.
"""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("scipy", "matplotlib", "numba")


def workflow_imports():
    """The `from incline... import ...` lines of the Snakefile and of every rule file."""
    files = [ROOT / "Snakefile", *sorted((ROOT / "workflow" / "rules").glob("*.smk"))]
    return [line.strip() for f in files for line in f.read_text().splitlines()
            if re.match(r"^(from|import) incline\b", line.strip())]


def test_the_rule_files_import_from_incline():
    assert len(workflow_imports()) >= 5


def test_the_workflow_s_imports_load_no_heavy_library():
    code = "\n".join([*workflow_imports(), "import sys",
                      f"print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"])
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert result.stdout.strip() == "", f"the Snakefile's imports load {result.stdout.strip()}"
