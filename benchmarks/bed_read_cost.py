"""What a bed adds to every simulate job: reading its file and building the cell grid (a measurement).

    python benchmarks/bed_read_cost.py results/beds/sand-<key>.nc [--repeat 5]

Each repeat is a fresh process (as a job is), importing incline first, so only the read and the grid are
timed: beds.load (netCDF4, zlib) and dem3d.grid.bed_grid (the cell sort). Prints the grain count, the file
size and, per repeat, the two times in seconds, then their medians.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

CHILD = r"""
import json, sys, time
from incline import beds
from incline.dem3d import grid
t = time.perf_counter()
bed = beds.load(sys.argv[1])
t_load = time.perf_counter() - t
t = time.perf_counter()
grid.bed_grid(bed)
t_grid = time.perf_counter() - t
print(json.dumps({"grains": int(bed.sizes["grain"]), "load_s": t_load, "grid_s": t_grid}))
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bed")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    runs = [json.loads(subprocess.run([sys.executable, "-c", CHILD, args.bed], check=True, capture_output=True,
                                      text=True).stdout) for _ in range(args.repeat)]
    print(f"{args.bed}: {runs[0]['grains']} grains, {os.path.getsize(args.bed) / 1e6:.1f} MB")
    for r in runs:
        print(f"  load {r['load_s']:.3f} s, grid {r['grid_s']:.3f} s")
    load, grid = (statistics.median(r[k] for r in runs) for k in ("load_s", "grid_s"))
    print(f"median: load {load:.3f} s + grid {grid:.3f} s = {load + grid:.3f} s per job")


if __name__ == "__main__":
    main()
