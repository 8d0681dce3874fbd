"""The same config and seed give the same bytes on every x86-64 CPU.

What a CPU can change: numpy's kernels are chosen at run time by the CPU's features (AVX-512, AVX2/FMA3),
OpenBLAS picks its kernel by CPU model (SkylakeX on AVX-512 Intel, Haswell on AMD Zen), numba compiles
for the host, and glibc's libm picks FMA or SSE2 variants. The dem3d reference (tests/data/dem3d) is
rerun here in a subprocess with each of those narrowed to what an older or other-vendor CPU would get,
and must come out bit for bit as committed.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]
REFERENCE = ROOT / "tests" / "data" / "dem3d"

# numpy 2.4 groups its dispatch targets: X86_V4 and the AVX512_* groups are the AVX-512 family, X86_V3 is
# AVX2 + FMA3; the baseline (X86_V2, SSE4.2) cannot be disabled
NARROWED = {
    "no AVX-512, OpenBLAS Haswell (an AMD Zen's)": {
        "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
        "OPENBLAS_CORETYPE": "Haswell",
    },
    "no AVX2/FMA3 either, OpenBLAS Prescott, libm without FMA": {
        "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
        "OPENBLAS_CORETYPE": "Prescott",
        "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F",
    },
}

CHECK = """
import sys
import numpy as np
import numba
from numpy._core._multiarray_umath import __cpu_features__ as features
sys.path.insert(0, {reference!r})
import make_reference

disabled = {disabled!r}.split()
still_on = [name for name in disabled if features.get(name)]
assert not still_on, f"numpy kept {{still_on}} despite NPY_DISABLE_CPU_FEATURES"
assert numba.config.CPU_NAME == "generic", numba.config.CPU_NAME
expected = np.load({npz!r})
got = make_reference.run_cases()
assert sorted(got) == sorted(expected.files)
bad = [key for key in expected.files if got[key].tobytes() != expected[key].tobytes()]
print("differ:", bad)
sys.exit(1 if bad else 0)
"""


@pytest.fixture(scope="module")
def generic_cache(tmp_path_factory):
    """numba's cache for a generic x86-64 CPU, shared by the narrowed runs (compiled once, ~15 s)."""
    return tmp_path_factory.mktemp("numba_generic")


@pytest.mark.parametrize("case", list(NARROWED))
def test_reference_bytes_with_the_cpu_dispatch_narrowed(case, generic_cache):
    """Every array of the dem3d reference (linear, clipped and Hertz laws, batches and traces) is
    byte-identical with numpy's, OpenBLAS's, numba's and libm's CPU paths narrowed."""
    narrowed = NARROWED[case]
    env = dict(os.environ, NUMBA_CPU_NAME="generic", NUMBA_CACHE_DIR=str(generic_cache),
               OPENBLAS_VERBOSE="2", **narrowed)
    script = CHECK.format(reference=str(REFERENCE), disabled=narrowed["NPY_DISABLE_CPU_FEATURES"],
                          npz=str(REFERENCE / "reference.npz"))
    run = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                         timeout=300)
    assert f"Core: {'Katmai' if narrowed['OPENBLAS_CORETYPE'] == 'Prescott' else 'Haswell'}" in run.stderr, \
        "OpenBLAS did not take the narrowed kernel: " + run.stderr[-500:]
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
