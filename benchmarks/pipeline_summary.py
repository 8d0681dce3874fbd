"""Per-rule job counts, job seconds and peak memory of a finished run, from Snakemake's benchmark files.

    python benchmarks/pipeline_summary.py [RUN_DIR]        # RUN_DIR defaults to the checkout

Reads RUN_DIR/benchmarks/out/<rule>/**.tsv (written by each rule's `benchmark:`), and for the
simulate rule also the per-engine cost per ball, which is what extrapolates to config/paper.yaml.
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path


def rows(run_dir):
    for path in sorted(Path(run_dir, "benchmarks", "out").rglob("*.tsv")):
        with open(path) as handle:
            record = list(csv.DictReader(handle, delimiter="\t"))[-1]
        rule = path.relative_to(Path(run_dir, "benchmarks", "out")).parts[0]
        engine = path.relative_to(Path(run_dir, "benchmarks", "out")).parts[1] if rule == "simulate" else ""
        yield rule, engine, float(record["s"]), float(record["max_rss"])


def main(run_dir="."):
    totals = defaultdict(lambda: [0, 0.0, 0.0])
    for rule, engine, seconds, rss in rows(run_dir):
        entry = totals[(rule, engine)]
        entry[0] += 1
        entry[1] += seconds
        entry[2] = max(entry[2], rss)
    print(f"{'rule':<10} {'engine':<7} {'jobs':>5} {'job s':>9} {'s/job':>7} {'peak RSS MB':>12}")
    for (rule, engine), (n, seconds, rss) in sorted(totals.items()):
        print(f"{rule:<10} {engine:<7} {n:>5} {seconds:>9.1f} {seconds / n:>7.2f} {rss:>12.0f}")


if __name__ == "__main__":
    main(*sys.argv[1:])
