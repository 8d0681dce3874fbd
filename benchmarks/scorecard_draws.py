"""The scorecard across draws of the bed: pass counts by role on each, and each row's spread (a measurement).

    python benchmarks/scorecard_draws.py seed1=results/scorecard.json seed0=../run_s0/results/scorecard.json ...

Each argument is label=path of a scorecard.json from the default pipeline run with only beds.sand.seed
changed. Prints markdown: the pass counts by role per draw, then every row with its value and verdict
(✓ pass, ✗ fail or not run) on each draw and the SD of its values over the draws (in the row's units).
"""
import json
import math
import statistics
import sys


def main():
    runs = {}
    for arg in sys.argv[1:]:
        label, path = arg.split("=", 1)
        runs[label] = {r["id"]: r for r in json.load(open(path))["rows"]}
    labels = list(runs)
    roles = sorted({r["role"] for rows in runs.values() for r in rows.values()})
    print("| role | " + " | ".join(labels) + " |")
    print("|---|" + "---|" * len(labels))
    for role in roles:
        cells = []
        for label in labels:
            rows = [r for r in runs[label].values() if r["role"] == role]
            cells.append(f"{sum(r['status'] == 'pass' for r in rows)} of {sum(r['status'] != 'not run' for r in rows)}")
        print(f"| {role} | " + " | ".join(cells) + " |")
    print()
    print("| row | role | paper | " + " | ".join(labels) + " | SD | tolerance |")
    print("|---|---|---|" + "---|" * (len(labels) + 2))
    ids = list(runs[labels[0]])
    for rid in ids:
        rows = [runs[label].get(rid) for label in labels]
        values = [r["ours"] if r and isinstance(r["ours"], (int, float)) and r["ours"] is not None
                  and math.isfinite(r["ours"]) else None for r in rows]
        numbers = [v for v in values if v is not None]
        sd = f"{statistics.stdev(numbers):.3g}" if len(numbers) >= 2 else "—"
        cells = [("—" if v is None else f"{v:.4g}") + (" ✓" if r and r["status"] == "pass" else " ✗")
                 for v, r in zip(values, rows, strict=True)]
        first = rows[0]
        print(f"| {rid} | {first['role']} | {first['paper']} | " + " | ".join(cells)
              + f" | {sd} | {first['tolerance']} |")


if __name__ == "__main__":
    main()
