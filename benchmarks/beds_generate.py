"""Benchmark: wall time and peak memory of beds.generate for the default beds (a measurement, not a test).

    python benchmarks/beds_generate.py [--bed sand|md|both] [--seed 0] [--length 0.5] [--width 0.02]

Each bed is generated in its own fresh process (so peak RSS is that bed's alone), after a tiny warm-up
bed that loads the numba cache; the first run after a code change also pays the compile (reported).
Prints time, peak RSS (getrusage), tracemalloc's Python-heap peak (numba's arrays are not in it),
then the diagnostics: grain count, fraction, max overlap, psi6, and whether a second generation with
the same seed writes a byte-identical file.
"""
import argparse
import json
import subprocess
import sys

BEDS = {"sand": (0.20e-3, 0.25e-3), "md": (0.5e-3, 0.5e-3)}

CHILD = r"""
import json, os, resource, sys, tempfile, time, tracemalloc
t = time.perf_counter()
from incline import bed_diagnostics, beds
beds.generate(0.01, 0.004, 0.20e-3, 0.25e-3, 0.80, 0)
warmup = time.perf_counter() - t
length, width, r_min, r_max, fraction, seed = map(float, sys.argv[1:7])
tracemalloc.start()
t = time.perf_counter()
bed = beds.generate(length, width, r_min, r_max, fraction, int(seed))
seconds = time.perf_counter() - t
heap_peak = tracemalloc.get_traced_memory()[1]
tracemalloc.stop()
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
t = time.perf_counter()
d = bed_diagnostics.diagnose(bed)
diag_seconds = time.perf_counter() - t
with tempfile.TemporaryDirectory() as folder:
    a, b = os.path.join(folder, "a.nc"), os.path.join(folder, "b.nc")
    beds.save(bed, a)
    beds.save(beds.generate(length, width, r_min, r_max, fraction, int(seed)), b)
    same_file = open(a, "rb").read() == open(b, "rb").read()
print(json.dumps(dict(
    grains=bed.sizes["grain"], generate_s=round(seconds, 2), warmup_and_import_s=round(warmup, 2),
    peak_rss_MB=round(rss / 1e6, 1), python_heap_peak_MB=round(heap_peak / 1e6, 1),
    diagnose_s=round(diag_seconds, 2), fraction=float(d.fraction), max_overlap_m=d.attrs["max_overlap"],
    max_wall_overlap_m=d.attrs["max_wall_overlap"], psi6_global=float(d.psi6_global),
    psi6_local_mean=d.attrs["psi6_local_mean"], mean_near_contacts=d.attrs["mean_near_contacts"],
    empty_circle_radius_mean_m=d.attrs["empty_circle_radius_mean"], same_seed_same_file=same_file)))
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bed", choices=["sand", "md", "both"], default="both")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--length", type=float, default=0.5, help="m")
    parser.add_argument("--width", type=float, default=0.02, help="m")
    parser.add_argument("--fraction", type=float, default=0.80)
    args = parser.parse_args()
    for name in (["sand", "md"] if args.bed == "both" else [args.bed]):
        r_min, r_max = BEDS[name]
        argv = [str(v) for v in (args.length, args.width, r_min, r_max, args.fraction, args.seed)]
        out = subprocess.run([sys.executable, "-c", CHILD, *argv], capture_output=True, text=True, check=True,
                             env={"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
                                  **__import__("os").environ})
        result = json.loads(out.stdout)
        print(f"{name}: " + json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
