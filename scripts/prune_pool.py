#!/usr/bin/env python3
"""What g's pooled prune (--prune-pool) keeps: for each run, the entry its own g leads with at the
prune, each pool start's leader there, and the entry the pooled prune kept (the run's CSV row at
the prune). Prints the counts the results cite.

usage: prune_pool.py DIR PATTERN PRUNE_STEP  (PATTERN: the runs' CSV names with {seed})
"""
import csv
import glob
import os
import re
import sys


def weights(header, row):
    cols = [i for i, n in enumerate(header) if n.startswith("g.") and not n.endswith(".bias")]
    return {header[i].split(".", 2)[2]: row[i] for i in cols}


def leader(w):
    name = max(w, key=lambda k: w[k])
    return name, w[name]


def at(path, step):
    """g's weights in path's row at step; None if it has none (a run still going)."""
    with open(path) as f:
        r = list(csv.reader(f))
    for row in r[1:]:
        if int(row[0]) == step:
            return weights(r[0], list(map(float, row)))
    return None


def main():
    folder, pattern, step = sys.argv[1], sys.argv[2], int(sys.argv[3])
    regex = re.compile("^" + re.escape(pattern).replace(r"\{seed\}", r"(\d+)") + "$")
    runs = sorted((int(m.group(1)), name) for name in os.listdir(folder)
                  if (m := regex.match(name)))
    if not runs:
        raise SystemExit(f"no file matches {pattern} in {folder}")
    kept_counts, start_counts = {}, {}
    for seed, name in runs:
        path = os.path.join(folder, name)
        own = at(path, step)
        starts = sorted(glob.glob(path[:-len(".csv")] + ".pool*.csv"))
        if own is None or any(at(s, step) is None for s in starts):
            print(f"seed {seed}: not at {step} yet")
            continue
        kept = leader(own)[0]
        kept_counts[kept] = kept_counts.get(kept, 0) + 1
        leaders = []
        pooled = {}
        for s in starts:
            w = at(s, step)
            leaders.append("%s %.2f" % leader(w))
            start_counts[leader(w)[0]] = start_counts.get(leader(w)[0], 0) + 1
            for k, v in w.items():
                pooled[k] = pooled.get(k, 0.0) + v
        others = (f"the {len(starts)} other starts lead with " + ", ".join(leaders)
                  + "; their summed leader %s %.2f" % leader(pooled)) if starts else "no other starts"
        print(f"seed {seed}: kept {kept}; {others}")
    print("kept:", ", ".join(f"{k} {v}" for k, v in sorted(kept_counts.items(), key=lambda x: -x[1])),
          f"of {sum(kept_counts.values())} runs")
    if start_counts:
        print("the other starts' own leaders at the prune:",
              ", ".join(f"{k} {v}" for k, v in sorted(start_counts.items(), key=lambda x: -x[1])),
              f"of {sum(start_counts.values())}")


if __name__ == "__main__":
    main()
