#!/usr/bin/env python3
"""What a walker run's 50k row says about its end, from the committed CSVs (session 24's note).

  scripts/walker_early_choice.py best-of   # keep the least accurate D of every 2 to 6 seeds
  scripts/walker_early_choice.py angles    # g's angle weights beside torso_x on the torso_x starts

best-of: over the 12 non-final seeds of hopper from walker (--embedding 1 --encoder-weight-decay
0.01, 200k), for each reading step and every subset of 2 to 6 seeds, keeps the seed whose
discriminator_accuracy at that step is lowest; prints the mean 200k distance of the kept seeds and
the share past 2.5 m. angles: for every run to 200k whose torso_x weight exceeds 0.4 at 50k, the
sum of its weights on the angle entries at 50k beside the 200k distance.
"""
import csv
import glob
import itertools
import re
import statistics
import sys

RUNS = "docs/runs"
SETTING = "hopper_from_walker_udil_embedding1_weight_decay0.01"


def rows(path):
    return {int(r["env_steps"]): r for r in csv.DictReader(open(path))}


def seed(path):
    return re.search(r"_s(\d+)\.csv$", path).group(1)


def best_of():
    paths = glob.glob(f"{RUNS}/rung3_g_scale/{SETTING}_s10[0-2].csv") + glob.glob(
        f"{RUNS}/rung3_early_decision/{SETTING}_s*.csv")
    runs = {seed(p): rows(p) for p in paths}
    end = lambda s: float(runs[s][200000]["score_mean"])
    print(f"{len(runs)} seeds: {' '.join(sorted(runs, key=int))}")
    for k in (20000, 30000, 40000, 50000, 100000):
        line = [f"read at {k // 1000}k:"]
        for size in range(2, 7):
            kept = [end(min(sub, key=lambda s: float(runs[s][k]["discriminator_accuracy"])))
                    for sub in itertools.combinations(runs, size)]
            line.append(f"best of {size} {statistics.mean(kept):.2f} m, "
                        f"{sum(x > 2.5 for x in kept) / len(kept):.2f} past 2.5 m")
        print("  ".join(line))
    every = [end(s) for s in runs]
    print(f"a seed at random: {statistics.mean(every):.2f} m, "
          f"{sum(x > 2.5 for x in every) / len(every):.2f} past 2.5 m")


def angles():
    paths = set(glob.glob(f"{RUNS}/rung3_g_scale/{SETTING}_s10[0-2].csv") +
                glob.glob(f"{RUNS}/rung3_early_decision/{SETTING}_s*.csv") +
                glob.glob(f"{RUNS}/walker_1m_price/{SETTING}_s*.csv") +
                glob.glob(f"{RUNS}/walker_1m_candidates/{SETTING}_candidates3_s[0-9].csv"))
    found = []
    for p in paths:
        r = rows(p)
        if 200000 not in r or float(r[50000]["g.torso_x.torso_x"]) <= 0.4:
            continue
        weight = sum(float(v) for name, v in r[50000].items()
                     if name.startswith("g.torso_x.") and name.endswith("_angle"))
        found.append((float(r[200000]["score_mean"]), weight, p[len(RUNS) + 1:]))
    for distance, weight, name in sorted(found):
        print(f"200k {distance:5.2f} m  angle weights at 50k {weight:.2f}  {name}")


if __name__ == "__main__":
    {"best-of": best_of, "angles": angles}[sys.argv[1] if len(sys.argv) > 1 else "best-of"]()
