#!/usr/bin/env python3
"""How far a sweep-arena run's g is from the true map, from the g.i.j columns of its CSV.

The true map takes the learner's own entries at f's dimensions (the bodies share the blocks'
layout): W*[i, dims[i]] = 1, every other entry 0. Prints, per evaluation, the score, D's accuracy,
the mean of the nine entries W* holds at 1 ("diagonal") and the sum of |W_ij| over the entries it
holds at 0 ("off-diagonal").

  scripts/sweep_g_drift.py RUN.csv [--dims 2,3,4,5,6,7,13,14,15] [--every K]
"""
import argparse
import csv
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--dims", default="2,3,4,5,6,7,13,14,15",
                        help="f's dimensions in the learner state (default: the Gripper's elbow)")
    parser.add_argument("--every", type=int, default=1, help="print every K-th evaluation")
    args = parser.parse_args()
    dims = [int(d) for d in args.dims.split(",")]
    with open(args.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"sweep_g_drift.py: {args.csv} has no rows")
    inputs = sum(1 for k in rows[0] if k.startswith("g.0."))
    if inputs == 0 or f"g.{len(dims) - 1}.0" not in rows[0]:
        sys.exit(f"sweep_g_drift.py: {args.csv} has no g.i.j columns for {len(dims)} outputs")
    print("| env steps | score | D accuracy | diagonal | off-diagonal |")
    print("|---:|---:|---:|---:|---:|")
    for n, row in enumerate(rows):
        if n % args.every and n != len(rows) - 1:
            continue
        w = [[float(row[f"g.{i}.{j}"]) for j in range(inputs)] for i in range(len(dims))]
        diagonal = sum(w[i][d] for i, d in enumerate(dims)) / len(dims)
        off = sum(abs(w[i][j]) for i in range(len(dims)) for j in range(inputs) if j != dims[i])
        print(f"| {row['env_steps']} | {float(row['score_mean']):.3f} | "
              f"{float(row['discriminator_accuracy']):.3f} | {diagonal:.2f} | {off:.1f} |")


if __name__ == "__main__":
    main()
