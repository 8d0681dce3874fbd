"""Refcount operations left inside dem3d's step loop (docs/kernel.md: arrays in a piece): there should be none.

Run:  python benchmarks/dem3d_refcounts.py
numba shows the LLVM of a kernel only when it compiled it in this process, so the kernel is compiled
afresh into a temporary cache (NUMBA_CACHE_DIR, ~1 min). For run_ball with the ledger off and on, the
script lists every basic block other than the function's entry that calls NRT_incref (the decrefs pair
with them), naming what it increfs. Each such call in the loop costs an atomic operation per step.
"""
import os
import re
import subprocess
import sys
import tempfile

CHILD = """
import re, sys
from incline import beds, dem3d
from incline.dem3d import kernel
bed = beds.make_bed([], [], [], length=10.0, width=0.02)
for ledger in (False, True):
    dem3d.trace(bed, 2e-3, 2.0, [0.01, 0.01, 1e-3], [0, 0, 0], [0, 0, 0], dem3d.Params(ledger=ledger),
                t_max=0.001, sample_dt=1.0)
for sig in kernel.run_ball.signatures:
    ir = kernel.run_ball.inspect_llvm(sig)
    body = re.search(r"define [^\\n]*run_ball[^\\n]*\\{\\n(.*?)\\n\\}\\n", ir, re.S).group(1)
    found = []
    for block in re.split(r"\\n(?=[\\w.$\\"-]+:)", body)[1:]:   # past the entry (LLVM may rename it)
        label = block.split(":", 1)[0]
        if "NRT_incref" in block:
            found.append(f"{label}: " + ", ".join(re.findall(r"NRT_incref\\(ptr[^%]*%([\\w.]+)", block)))
    ledger = "none" not in str(sig[-1]).lower()
    print(f"run_ball, ledger {'on' if ledger else 'off'}: {len(found)} block(s) with NRT_incref past the entry")
    for line in found:
        print("   ", line)
"""


def main():
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        done = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True)
        print(done.stdout, end="")
        if done.returncode:
            sys.exit(done.stderr)
        if re.search(r": [1-9]\d* block", done.stdout):
            sys.exit("refcount operations inside the step loop: see docs/kernel.md")


if __name__ == "__main__":
    main()
