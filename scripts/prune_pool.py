#!/usr/bin/env python3
"""What g's pooled prune (--prune-pool) keeps: for each run, the entry its own g leads with at the
prune, each pool start's leader there, and the entry the pooled prune kept (the run's CSV row at
the prune). Prints the counts the results cite.

usage: prune_pool.py DIR PATTERN PRUNE_STEP [ENTRY]  (PATTERN: the runs' CSV names with {seed})

The prune keeps each of g's rows its leader; for a g of more than one row every entry is named
ROW.ENTRY and the leaders are given per row. With ENTRY (e.g. torso_x, or torso_x.torso_x for a
g of several rows), also the share of 20000 random K-subsets (K = 3, 5, 7, 9; seed 0) of the
other starts whose summed |W| in ENTRY's row leads with ENTRY: what a pool of K would keep,
estimated from starts already trained.
"""
import csv
import glob
import os
import random
import re
import sys


def weights(header, row):
    """{g's row: {entry: weight}} from a CSV row's g.ROW.ENTRY columns."""
    w = {}
    for name, value in zip(header, row):
        if name.startswith("g.") and not name.endswith(".bias"):
            _, out, entry = name.split(".", 2)
            w.setdefault(out, {})[entry] = value
    return w


def leader(w):
    name = max(w, key=lambda k: w[k])
    return name, w[name]


def at(path, step):
    """g's weights in path's row at step, flat: {ENTRY} for a one-row g, {ROW.ENTRY} otherwise;
    None if the CSV has no row at step (a run still going)."""
    with open(path) as f:
        r = list(csv.reader(f))
    for row in r[1:]:
        if int(row[0]) == step:
            w = weights(r[0], list(map(float, row)))
            if len(w) == 1:
                return next(iter(w.values()))
            return {f"{out}.{entry}": v for out, entries in w.items() for entry, v in entries.items()}
    return None


def row_leaders(w):
    """Each of g's rows' leader, from at()'s flat weights: [(name, weight)]."""
    rows = {}
    for name, v in w.items():
        rows.setdefault(name.split(".")[0] if "." in name else "", {})[name] = v
    return [leader(r) for r in rows.values()]


def of_row(w, entry):
    """The weights of ENTRY's row (all of w for a one-row g)."""
    if "." not in entry:
        return w
    row = entry.split(".")[0] + "."
    return {k: v for k, v in w.items() if k.startswith(row)}


def main():
    if len(sys.argv) not in (4, 5) or not sys.argv[3].isdigit():
        raise SystemExit(__doc__.split("\n\n")[1])
    folder, pattern, step = sys.argv[1], sys.argv[2], int(sys.argv[3])
    regex = re.compile("^" + re.escape(pattern).replace(r"\{seed\}", r"(\d+)") + "$")
    runs = sorted((int(m.group(1)), name) for name in os.listdir(folder)
                  if (m := regex.match(name)))
    if not runs:
        raise SystemExit(f"no file matches {pattern} in {folder}")
    kept_counts, start_counts, start_weights = {}, {}, []
    for seed, name in runs:
        path = os.path.join(folder, name)
        own = at(path, step)
        starts = sorted(glob.glob(path[:-len(".csv")] + ".pool*.csv"))
        if own is None or any(at(s, step) is None for s in starts):
            print(f"seed {seed}: not at {step} yet")
            continue
        kept = " + ".join(name for name, _ in row_leaders(own))
        kept_counts[kept] = kept_counts.get(kept, 0) + 1
        leaders = []
        pooled = {}
        for s in starts:
            w = at(s, step)
            start_weights.append(w)
            lead = row_leaders(w)
            leaders.append(" + ".join("%s %.2f" % x for x in lead))
            name = " + ".join(x[0] for x in lead)
            start_counts[name] = start_counts.get(name, 0) + 1
            for k, v in w.items():
                pooled[k] = pooled.get(k, 0.0) + v
        others = (f"the {len(starts)} other starts lead with " + ", ".join(leaders)
                  + "; their summed leader " + " + ".join("%s %.2f" % x for x in row_leaders(pooled))
                  ) if starts else "no other starts"
        print(f"seed {seed}: kept {kept}; {others}")
    print("kept:", ", ".join(f"{k} {v}" for k, v in sorted(kept_counts.items(), key=lambda x: -x[1])),
          f"of {sum(kept_counts.values())} runs")
    if start_counts:
        print("the other starts' own leaders at the prune:",
              ", ".join(f"{k} {v}" for k, v in sorted(start_counts.items(), key=lambda x: -x[1])),
              f"of {sum(start_counts.values())}")

    if len(sys.argv) > 4:
        entry = sys.argv[4]
        several = any("." in name for w in start_weights for name in w)
        if several and "." not in entry:
            sys.exit(f"prune_pool.py: g has several rows; name ENTRY as ROW.ENTRY, not {entry}")
        resample(start_weights, entry)


def resample(starts, entry, sizes=(3, 5, 7, 9)):
    alone = sum(leader(of_row(w, entry))[0] == entry for w in starts)
    print(f"{entry} leads its row in {alone} of the {len(starts)} other starts on their own")
    rng = random.Random(0)
    for k in sizes:
        if k > len(starts):
            break
        hits = 0
        for _ in range(20000):
            pooled = {}
            for w in rng.sample(starts, k):
                for name, v in of_row(w, entry).items():
                    pooled[name] = pooled.get(name, 0.0) + v
            hits += leader(pooled)[0] == entry
        print(f"pools of {k} of the {len(starts)} other starts: {entry} leads in {hits / 20000:.3f}")


if __name__ == "__main__":
    main()
