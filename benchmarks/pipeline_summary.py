"""Per-rule job counts, job seconds and peak memory of a finished run, from Snakemake's benchmark files.

    python benchmarks/pipeline_summary.py [RUN_DIR [RUN_CONFIG OTHER_CONFIG]]

Reads RUN_DIR/benchmarks/out/<rule>/**.tsv (written by each rule's `benchmark:`). Given the config of
that run and another (e.g. config/config.yaml and config/paper.yaml), it also extrapolates the other's
simulation cost: each point's measured seconds per ball (the mean over its campaign where the point
was not run) times the balls the other config asks for, in core-seconds. Each config is read as
`--configfile` gives it to the workflow: merged over config/config.yaml.
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import yaml
from snakemake.utils import update_config

from incline import config as grid

DEFAULT_CONFIG = Path(__file__).resolve().parents[1] / "config" / "config.yaml"


def load_config(path):
    config = yaml.safe_load(DEFAULT_CONFIG.read_text())
    update_config(config, yaml.safe_load(Path(path).read_text()))
    return config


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


def seconds_per_ball(run_dir, config):
    """Measured job seconds per ball at each simulated point, keyed like the batch paths."""
    cost = defaultdict(list)
    for path in Path(run_dir, "benchmarks", "out", "simulate").rglob("*.tsv"):
        engine, bed = path.parts[-3], path.parts[-2]
        point = path.stem.rsplit("_b", 1)[0]
        with open(path) as handle:
            seconds = float(list(csv.DictReader(handle, delimiter="\t"))[-1]["s"])
        cost[(engine, bed, point)].append(seconds / grid.batch_size(config, engine))
    return {key: sum(v) / len(v) for key, v in cost.items()}


def extrapolate(run_dir, run_config, other_config):
    run, other = (load_config(p) for p in (run_config, other_config))
    cost = seconds_per_ball(run_dir, run)
    total = 0.0
    print(f"\n{'campaign':<20} {'balls':>8} {'core-s (est.)':>14}")
    for name, campaign in other["campaigns"].items():
        keys = [(campaign["engine"], campaign["bed"], f"D{D}_theta{t}_Xi{X}")
                for D, t, X in grid.campaign_points(other, name)]
        known = [cost[k] for k in keys if k in cost]
        if not known:
            print(f"{name:<20} {'':>8} {'no measured point':>14}")
            continue
        mean = sum(known) / len(known)
        seconds = sum(cost.get(k, mean) for k in keys) * campaign["n_balls"]
        total += seconds
        print(f"{name:<20} {len(keys) * campaign['n_balls']:>8} {seconds:>14.0f}")
    print(f"{'total':<20} {'':>8} {total:>14.0f}  (points shared between campaigns counted in each)")


if __name__ == "__main__":
    main(*sys.argv[1:2])
    if len(sys.argv) == 4:
        extrapolate(*sys.argv[1:4])
