"""`snakemake --lint`, failing on any lint except the ones the README explains (section "Lint").

    python .ci/snakemake_lint.py

Allowed: "Specify a conda environment or container for each rule." (every rule runs in the one pinned
pip environment of environment.txt) and "Mixed rules and functions in same snakefile." (each rule
file keeps the small helpers its rules use beside them). Every other lint is printed and fails the run.
"""
import re
import subprocess
import sys

ALLOWED = {
    "Specify a conda environment or container for each rule.",
    "Mixed rules and functions in same snakefile.",
}

run = subprocess.run(["snakemake", "--lint"], capture_output=True, text=True)
text = run.stdout + run.stderr
found = re.findall(r"^    \* (.+?):$", text, flags=re.MULTILINE)
unexplained = sorted(set(found) - ALLOWED)
if unexplained or (run.returncode != 0 and not found):
    print(text)
    print("snakemake --lint: unexplained lints:", unexplained or "(snakemake failed)", file=sys.stderr)
    sys.exit(1)
print(f"snakemake --lint: {len(found)} lints, all of the kinds the README explains")
