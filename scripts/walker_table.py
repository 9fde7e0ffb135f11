#!/usr/bin/env python3
"""The walker table of docs/results.md from the committed CSVs: every pair's 1M finals on seeds 0-5.

  scripts/walker_table.py              # from the committed CSVs in docs/runs/
  scripts/walker_table.py --out OUT    # from a grid run by FIGURES=table run_experiments.sh OUT
  scripts/walker_table.py --check      # exit 1 if a run is absent or unfinished

Each pair runs the setting tuned for it on seeds >= 100 (its folder's manifest.txt holds the
commands); a method's row is left out where none of its CSVs has finished. The final distance is a
run's score_mean at 1M env steps (--steps); the expert's is the mean distance of the body's shipped
demonstrations (examples/walker/data/BODY_demos.npz, the first observation entry being torso_x).
A margin is UDIL's mean minus the baseline's in standard errors of that difference (the two
means' errors added in quadrature), over the seeds each has finished, and paired: the mean
difference on the seeds both finished, in its own standard error. The wall time sums the parts
of the finished runs recorded in their folder's wall_times.tsv (scripts/grid/run_task.sh writes
them; a folder without one, or a run missing from it, is not counted).
"""
import argparse
import csv
import math
import os
import statistics
import sys

import numpy as np

RUNS = "docs/runs"
DATA = "examples/walker/data"
SEEDS = range(6)

NAMES = {"udil": "UDIL", "frozen": "frozen g", "states": "states-only D", "gwil": "GWIL"}
# (learner, expert, [(series, committed CSV with {s} for the seed)]); the series are the paper's
# lines, named as scripts/grid/manifest.sh's table figure names them: UDIL, g frozen at its start,
# the states-only D (no time invariance), GWIL.
PAIRS = [
    ("hopper", "cheetah", [
        ("udil", "hopper_from_cheetah_pool_final/"
                 "hopper_from_cheetah_udil_recipe_time_prune20k_pool9_s{s}.csv"),
        ("frozen", "hopper_from_cheetah_rebuilt_baselines/hopper_from_cheetah_frozen_s{s}.csv"),
        ("states", "hopper_from_cheetah_pool_final/"
                   "hopper_from_cheetah_states_recipe_time_prune20k_pool9_s{s}.csv"),
        ("gwil", "hopper_from_cheetah_rebuilt_baselines/hopper_from_cheetah_gwil_s{s}.csv"),
    ]),
    ("hopper", "walker", [
        ("udil", "walker_1m_price05/hopper_from_walker_udil_embedding1_weight_decay0.05_s{s}.csv"),
    ]),
    ("walker", "hopper", [
        ("udil", "walker_from_hopper_pool_final/"
                 "walker_from_hopper_udil_embedding1_simplex_lr1e-3_prune20k_unit_gain_pool9_s{s}.csv"),
    ]),
    ("cheetah", "hopper", [
        ("udil", "cheetah_from_hopper_prune_final/"
                 "cheetah_from_hopper_udil_embedding1_simplex_lr1e-3_prune20k_s{s}.csv"),
        ("frozen", "cheetah_from_hopper_prune_final/"
                   "cheetah_from_hopper_frozen_embedding1_simplex_lr1e-3_s{s}.csv"),
        ("states", "cheetah_from_hopper_prune_final/"
                   "cheetah_from_hopper_states_embedding1_simplex_lr1e-3_prune20k_s{s}.csv"),
        ("gwil", "cheetah_from_hopper_prune_final/cheetah_from_hopper_gwil_s{s}.csv"),
    ]),
]


def expert_distance(body):
    demos = np.load(f"{DATA}/{body}_demos.npz")
    starts = np.flatnonzero(demos["episode_starts"].astype(bool))
    x = demos["obs"][:, 0]
    ends = np.append(starts[1:], len(x)) - 1
    return float(np.mean(x[ends] - x[starts]))


def final(path, steps):
    """The run's distance at `steps` env steps, or None if the CSV is absent or unfinished."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        reader = csv.DictReader(f)
        if not {"env_steps", "score_mean"} <= set(reader.fieldnames or []):
            sys.exit(f"walker_table.py: {path} has no env_steps and score_mean columns")
        for line, row in enumerate(reader, start=2):
            try:
                if int(row["env_steps"]) == steps:
                    return float(row["score_mean"])
            except (TypeError, ValueError):
                sys.exit(f"walker_table.py: {path} line {line}: env_steps or score_mean is not a number")
    return None


def mean_se(values):
    m = statistics.mean(values)
    return m, (statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else math.nan)


def wall_hours(tables, runs):
    """The parts of `runs` (names) in the wall_times.tsv files `tables`: how many of the runs have
    any, the parts, and their summed hours."""
    timed, parts, seconds = set(), 0, 0
    for path in sorted(set(tables)):
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                run, start, end, *_ = line.rstrip("\n").split("\t")
                if run in runs:
                    timed.add(run)
                    parts += 1
                    seconds += int(end) - int(start)
    return len(timed), parts, seconds / 3600


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="a grid's OUT folder (run_experiments.sh with FIGURES=table) "
                        "instead of the committed runs")
    parser.add_argument("--steps", type=int, default=1000000,
                        help="the env steps whose evaluation is the final distance (1000000)")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if a run is absent or has no row at --steps")
    args = parser.parse_args()

    def path(learner, expert, series, pattern, s):
        if args.out:
            return f"{args.out}/runs/table_{learner}_from_{expert}_{series}_s{s}.csv"
        return f"{RUNS}/{pattern.format(s=s)}"

    missing, tables, finished = [], set(), set()
    print(f"| pair | method | seeds 0-5 at {args.steps} env steps (m) | mean +- s.e. (m) "
          "| % of expert | UDIL's margin |")
    print("|---|---|---|---|---|---|")
    for learner, expert, lines in PAIRS:
        distance = expert_distance(learner)
        udil = None
        for series, pattern in lines:
            paths = {s: path(learner, expert, series, pattern, s) for s in SEEDS}
            tables.add(f"{args.out}/wall_times.tsv" if args.out
                       else os.path.join(os.path.dirname(paths[0]), "wall_times.tsv"))
            finals = {s: final(p, args.steps) for s, p in paths.items()}
            finished |= {os.path.basename(p)[:-len(".csv")] for s, p in paths.items()
                         if finals[s] is not None}
            missing += [p for s, p in paths.items() if finals[s] is None]
            done = [v for v in finals.values() if v is not None]
            if not done:
                continue
            m, se = mean_se(done)
            margin = ""
            if series == "udil":
                udil = (m, se, finals)
            elif udil:
                paired = [udil[2][s] - v for s, v in finals.items()
                          if v is not None and udil[2][s] is not None]
                spread = math.hypot(udil[1], se)
                margin = f"{udil[0] - m:+.2f} m"
                margin += f", {(udil[0] - m) / spread:.1f} s.e." if spread > 0 else ""
                if paired:
                    pm, pse = mean_se(paired)
                    seeds = f"{len(paired)} seeds" if len(paired) > 1 else "1 seed"
                    margin += f"; paired on {seeds} {pm:+.2f} m"
                    margin += f", {pm / pse:.1f} s.e." if pse > 0 else ""
            error = f" +- {se:.2f}" if len(done) > 1 else " (one seed)"
            cells = " / ".join("-" if v is None else f"{v:.2f}" for v in finals.values())
            print(f"| {learner} from {expert} (expert {distance:.2f} m) | {NAMES[series]} | {cells} "
                  f"| {m:.2f}{error} | {round(100 * m / distance)}% | {margin} |")
    timed, parts, hours = wall_hours(tables, finished)
    print(f"\nWall time: {timed} of the {len(finished)} finished runs have recorded parts in their "
          f"folder's wall_times.tsv: {parts} parts, {hours:.2f} run-hours.")
    if missing:
        print(f"Absent or unfinished: {len(missing)} of the table's runs.")
        if args.check:
            print("\n".join(missing), file=sys.stderr)
            sys.exit(1)


if __name__ == "__main__":
    main()
