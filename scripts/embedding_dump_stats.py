#!/usr/bin/env python3
"""What D compares, from a udil-walker-imitate --embedding-dump CSV: per source and episode, each
embedding entry's range, its level at steps 100, 500 and 900, and the mean and sd of its change
per step.

  scripts/embedding_dump_stats.py docs/runs/walker_from_hopper_probes/walker_from_hopper_frozen_embedding1_s100_dump200k.csv
"""
import collections
import csv
import statistics
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
entries = [k for k in rows[0] if k not in ("source", "episode", "t")]
episodes = collections.defaultdict(list)
for r in rows:
    episodes[(r["source"], int(r["episode"]))].append(r)
for (source, episode), states in sorted(episodes.items()):
    for entry in entries:
        z = [float(r[entry]) for r in states]
        dz = [b - a for a, b in zip(z, z[1:])]
        levels = " ".join(f"{z[t]:.2f}" for t in (100, 500, 900) if t < len(z))
        print(f"{source} {episode} {entry}: {min(z):.2f}..{max(z):.2f}, at 100/500/900 {levels}, "
              f"change per step {statistics.mean(dz):.4f} +- sd {statistics.stdev(dz):.4f}")
