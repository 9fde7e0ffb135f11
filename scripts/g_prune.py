#!/usr/bin/env python3
"""g's rows on the simplex, pruned to each row's strongest entry (session 31), from the committed CSVs.

  scripts/g_prune.py cheetah   # cheetah from hopper: tuning probes at 200k; the final seeds at 1M, pooled prune, baselines
  scripts/g_prune.py walker    # walker from hopper: the pruned g against g on torso_x alone; finals
  scripts/g_prune.py hopper    # hopper from cheetah: the recipe's g pruned at 100k, single start and pool of 9, tuning seeds; the pool's finals

Each series prints its per-seed value at the reading step, the mean +- s.e., and the mean of the
ten evaluations up to that step (110k-200k for 200k; less noisy than one), each run's best reading
and the range of its readings (from 500k on too, for the 1M finals); cheetah adds g's torso_x weight
the two largest entries at 10k, the entry kept at 20k (what the prune chose) with its weight then
and at the end, g's bias at 20k, torso_x's largest weight and when, and for the final seeds
the share of the cheetah expert's 246.02 m (docs/walker.md) and each baseline's difference in
standard errors (unpaired and paired).
"""
import collections
import csv
import glob
import re
import statistics
import sys

import prune_pool

RUNS = "docs/runs"
CHEETAH_EXPERT = 246.02


def rows(path):
    return {int(r["env_steps"]): r for r in csv.DictReader(open(path))}


def seed(path):
    return int(re.search(r"_s(\d+)\.csv$", path).group(1))


def mean_se(values):
    if len(values) < 2:
        return values[0] if values else float("nan"), float("nan")
    return statistics.mean(values), statistics.stdev(values) / len(values) ** 0.5


def score(r, step):
    return float(r[step]["score_mean"])


def late_mean(r, step=200000):
    """Mean of the ten evaluations up to step (every 10k), less noisy than the one at step."""
    return statistics.mean(score(r, s) for s in range(step - 90000, step + 1, 10000))


def row_weights(r, step, row="torso_x"):
    """g's `row` at `step`: entry -> weight (the bias left out)."""
    prefix = f"g.{row}."
    return {c[len(prefix):]: float(v) for c, v in r[step].items()
            if c.startswith(prefix) and not c.endswith(".bias")}


def leaders(r, step):
    g = row_weights(r, step)
    return " / ".join(f"{k} {v:.2f}" for k, v in sorted(g.items(), key=lambda kv: -kv[1])[:2])


def series(pattern, step):
    """Per-seed readings of the runs matching pattern that reached step, keyed by seed."""
    found = {}
    for p in sorted(glob.glob(pattern), key=seed):
        r = rows(p)
        if step in r:
            found[seed(p)] = r
    return found


def report(name, runs, step, detail=False):
    if not runs:
        print(f"{name}: no finished runs")
        return {}
    ends = {s: score(r, step) for s, r in runs.items()}
    m, e = mean_se(list(ends.values()))
    line = (f"{name}, seeds {sorted(ends)}, at {step // 1000}k: "
            f"{' / '.join(f'{v:.2f}' for v in ends.values())} = {m:.2f} +- {e:.2f}")
    lm, le = mean_se([late_mean(r, step) for r in runs.values()])
    line += f"; mean of the ten readings to {step // 1000}k {lm:.2f} +- {le:.2f}"
    best = lambda r: max((score(r, k), k) for k in r)
    line += "; best reading (at): " + ", ".join(f"{best(r)[0]:.2f} ({best(r)[1] // 1000}k)"
                                                for r in runs.values())
    line += "; every reading within: " + ", ".join(
        f"{min(score(r, k) for k in r):.2f}..{max(score(r, k) for k in r):.2f}" for r in runs.values())
    if step >= 500000:
        line += "; readings from 500k on: " + ", ".join(
            f"{min(score(r, k) for k in r if k >= 500000):.1f}-"
            f"{max(score(r, k) for k in r if k >= 500000):.1f}" for r in runs.values())
    if detail:
        line += "; torso_x weight " + " / ".join(f"{float(r[step]['g.torso_x.torso_x']):.2f}"
                                                 for r in runs.values())
        line += "; leaders at 10k: " + ", ".join(leaders(r, 10000) for r in runs.values())
        kept = {s: leaders(r, 20000).split()[0] for s, r in runs.items()}
        line += "; kept at 20k (its weight at 20k and at the end): " + ", ".join(
            f"{kept[s]} {float(r[20000]['g.torso_x.' + kept[s]]):.2f} "
            f"{float(r[step]['g.torso_x.' + kept[s]]):.2f}" for s, r in runs.items())
        if all("g.torso_x.bias" in r[20000] for r in runs.values()):
            line += "; g's bias at 20k: " + " / ".join(f"{float(r[20000]['g.torso_x.bias']):.2f}"
                                                       for r in runs.values())
        peak = lambda r: max((float(x["g.torso_x.torso_x"]), k) for k, x in r.items())
        line += "; largest torso_x weight (at): " + ", ".join(
            f"{peak(r)[0]:.2f} ({peak(r)[1] // 1000}k)" for r in runs.values())
    print(line)
    return ends


def compare(a_name, a, b_name, b):
    both = sorted(set(a) & set(b))
    if len(both) < 2:
        return
    (ma, ea), (mb, eb) = mean_se([a[s] for s in both]), mean_se([b[s] for s in both])
    e = (ea ** 2 + eb ** 2) ** 0.5
    d, de = mean_se([a[s] - b[s] for s in both])
    print(f"  {a_name} - {b_name}, seeds {both}: {ma - mb:+.2f}, {(ma - mb) / e:.1f} s.e. of the "
          f"difference ({e:.2f}); paired {d:+.2f} +- {de:.2f}")


def cheetah():
    pairs = f"{RUNS}/walker_pairs_200k/cheetah_from_hopper"
    prune = f"{RUNS}/cheetah_from_hopper_prune/cheetah_from_hopper"
    print("Tuning seeds, 200k:")
    report("oracle g (torso_x, unit scale; session 22)", series(f"{pairs}_oracle_embedding1_s*.csv", 200000), 200000)
    report("learned g (session 22)", series(f"{pairs}_udil_embedding1_s*.csv", 200000), 200000, True)
    for name, stem in (("learned g, this build", "udil_embedding1_lr1e-3"),
                       ("simplex", "udil_embedding1_simplex_lr1e-3"),
                       ("nonnegative, pruned at 20k", "udil_embedding1_lr1e-3_prune20k"),
                       ("simplex, pruned at 20k", "udil_embedding1_simplex_lr1e-3_prune20k")):
        report(name, series(f"{prune}_{stem}_s10*.csv", 200000), 200000, True)
    print("Final seeds, 1M:")
    finals = {}
    for name, stem in (("UDIL, simplex pruned at 20k", "udil"), ("states-only D, same g", "states")):
        runs = series(f"{RUNS}/cheetah_from_hopper_prune_final/cheetah_from_hopper_{stem}_"
                      "embedding1_simplex_lr1e-3_prune20k_s[0-9].csv", 1000000)
        finals[name] = report(name, runs, 1000000, True)
        if finals[name]:
            share = [v / CHEETAH_EXPERT for v in finals[name].values()]
            m, e = mean_se(share)
            print(f"  share of the cheetah expert's {CHEETAH_EXPERT} m: {m:.3f} +- {e:.3f}")
    table = {}
    for name, stem in (("the 1M table's UDIL (elbow embedding)", "walker_1m_time/cheetah_from_hopper_udil"),):
        table[name] = {s: score(r, 1000000) for s, r in series(f"{RUNS}/{stem}_s[0-9].csv", 1000000).items()}
        if table[name]:
            print(f"{name}: " + " / ".join(f"s{s} {v:.2f}" for s, v in sorted(table[name].items())))
    final = f"{RUNS}/cheetah_from_hopper_prune_final/cheetah_from_hopper"
    frozen = series(f"{final}_frozen_embedding1_simplex_lr1e-3_s[0-9].csv", 1000000)
    b = report("g frozen at its start", frozen, 1000000)
    for s, r in frozen.items():
        w = row_weights(r, 1000000).values()
        print(f"  seed {s}: best reading {max(score(r, k) for k in r):.2f}, weights at the end "
              f"{min(w):.2f}-{max(w):.2f}, torso_x_velocity "
              f"{float(r[1000000]['g.torso_x.torso_x_velocity']):.2f}")
    gwil = report("GWIL", series(f"{final}_gwil_s[0-9].csv", 1000000), 1000000)
    a = finals["UDIL, simplex pruned at 20k"]
    # The pooled prune's 1M runs exist where its kept entry differs from the single start's; on the
    # other seeds it repeats the single start's run.
    pooled = dict(a)
    pooled.update({s: score(r, 1000000) for s, r in series(
        f"{final}_udil_embedding1_simplex_lr1e-3_prune20k_pool9_s[0-9].csv", 1000000).items()})
    print("UDIL with the prune pooled over 9 starts: "
          + " / ".join(f"{v:.2f}" for _, v in sorted(pooled.items())))
    for name, baseline in (("states-only D", finals["states-only D, same g"]), ("frozen g", b),
                           ("GWIL", gwil)):
        compare("UDIL", a, name, baseline)
        compare("UDIL, pooled prune", pooled, name, baseline)


def walker():
    wfh = f"{RUNS}/walker_from_hopper_probes/walker_from_hopper_udil_embedding1"
    found = {}
    for name, stem in (("g on torso_x alone (the rung)", "counterpart_support"),
                       ("simplex, pruned at 20k", "simplex_prune20k"),
                       ("simplex, step 1e-3, pruned at 20k", "simplex_lr1e-3_prune20k"),
                       ("simplex, step 1e-3, pruned at 10k", "simplex_lr1e-3_prune10k"),
                       ("simplex, step 1e-3, pruned at 20k to unit gain",
                        "simplex_lr1e-3_prune20k_unit_gain")):
        runs = series(f"{wfh}_{stem}_s10*.csv", 200000)
        found[name] = ({s: late_mean(r) for s, r in runs.items()}, report(name, runs, 200000, True))
    rung, unit = "g on torso_x alone (the rung)", "simplex, step 1e-3, pruned at 20k to unit gain"
    print("means of the ten readings to 200k:")
    for name in ("simplex, pruned at 20k", unit):
        compare(name, found[name][0], rung, found[rung][0])
    print("finals at 200k:")
    compare(unit, found[unit][1], "the same, its scale learned", found["simplex, step 1e-3, pruned at 20k"][1])
    compare(unit, found[unit][1], rung, found[rung][1])
    short = series(f"{wfh}_simplex_lr1e-3_prune20k_unit_gain_to20k_s1*.csv", 20000)
    kept = [leaders(r, 20000).split()[0] for r in short.values()]
    print(f"the same setting to 20k on {len(kept)} more tuning seeds: the prune keeps "
          f"{', '.join(f'{k} {kept.count(k)}' for k in sorted(set(kept), key=lambda k: -kept.count(k)))}"
          "; leaders at 10k: " + ", ".join(f"s{s} {leaders(r, 10000)}" for s, r in short.items()))
    print("Final seeds, 1M:")
    runs = series(f"{wfh}_simplex_lr1e-3_prune20k_unit_gain_s[0-5].csv".replace(
        "walker_from_hopper_probes", "walker_from_hopper_unit_gain_final"), 1000000)
    report("UDIL, simplex pruned at 20k to unit gain", runs, 1000000, True)
    for name, stem in (("g on torso_x alone (the rung), to 1M", "counterpart_support_to1m"),
                       ("simplex, step 1e-3, pruned at 20k, to 1M", "simplex_lr1e-3_prune20k_to1m")):
        runs = series(f"{wfh}_{stem}_s10*.csv", 1000000)
        if runs:
            report(name, runs, 1000000, True)


def kept(r, step):
    """Each row of g's entries left after a prune before `step`: row -> [(entry, weight)]."""
    out = {}
    for c, v in r[step].items():
        if c.startswith("g.") and not c.endswith(".bias") and float(v) != 0:
            row, entry = c[2:].split(".", 1)
            out.setdefault(row, []).append(f"{entry} {float(v):.2f}")
    return out


def row_leaders(r, step):
    """Each row of g's strongest entry at `step`: "row: entry weight; ..."."""
    best = {}
    for c, v in r[step].items():
        if c.startswith("g.") and not c.endswith(".bias"):
            row, entry = c[2:].split(".", 1)
            if row not in best or abs(float(v)) > abs(best[row][1]):
                best[row] = (entry, float(v))
    return "; ".join(f"{row}: {e} {v:.2f}" for row, (e, v) in sorted(best.items()))


def summed(runs, step):
    """g's torso_x row summed over `runs` at `step` (nonnegative weights: the pool's |W| sum)."""
    total = collections.Counter()
    for r in runs:
        total.update(row_weights(r, step))
    return total


def hopper():
    probes = f"{RUNS}/hopper_from_cheetah_prune_probes/hopper_from_cheetah_udil_recipe_time"
    recipe = series(f"{probes}_s10*.csv", 300000)
    pruned = series(f"{probes}_prune100k_s10*.csv", 300000)
    print("Tuning seeds, 300k:")
    a = report("the recipe", recipe, 300000)
    b = report("the recipe pruned at 100k", pruned, 300000)
    for s, r in pruned.items():
        rows_kept = kept(r, 110000)
        print(f"  seed {s}: torso_x row at 90k {leaders(r, 90000)}; kept at the prune: "
              + "; ".join(f"{row}: {', '.join(e)}" for row, e in sorted(rows_kept.items())))
    compare("pruned at 100k", b, "the recipe", a)
    # The prune pooled over 9 starts (session 34): what the pool keeps at the prune against what
    # the run's own start led with there (the recipe's run of that seed, equal up to the prune).
    for step in (100000, 20000):
        pooled = series(f"{probes}_prune{step // 1000}k_pool9_s10[0-9].csv", 300000)
        c = report(f"the recipe pruned at {step // 1000}k, pool of 9", pooled, 300000)
        for s, r in pooled.items():
            own = recipe[s]
            equal = all(r[k] == own[k] for k in range(10000, step, 10000))
            print(f"  seed {s}: the pool keeps "
                  + "; ".join(f"{row}: {', '.join(e)}" for row, e in sorted(kept(r, step).items()))
                  + f"; its own start led with {row_leaders(own, step)}"
                  + f" (rows before the prune {'equal' if equal else 'differ'})")
            if step == 100000:
                # What a pool at an earlier step would keep: the same starts' summed |W| there.
                starts = [r] + [rows(p) for p in sorted(glob.glob(
                    f"{probes}_prune100k_pool9_s{s}.pool*.csv"))]
                two = lambda runs, k: " / ".join(f"{e} {v:.1f}" for e, v in
                                                 summed(runs, k).most_common(2))
                print("    the 9 starts' summed |W|, the torso_x row's two largest: " + ", ".join(
                    f"{k // 1000}k {two(starts, k)}" for k in range(10000, step, 10000))
                      # The run's CSV row at the prune is already pruned: the others' alone.
                      + f"; at the prune the 8 other starts' {two(starts[1:], step)}")
        compare(f"pool of 9 at {step // 1000}k", c, "the recipe", a)
    # Every unpruned start of the recipe on tuning seeds, to 100k: the single starts of seeds 100,
    # 101, 103, 104-115 (runs/hopper_from_cheetah_candidates5/) and seed 103's 8 pool starts.
    starts = [rows(p) for p in
              [f"{probes}_s{s}.csv" for s in (100, 101, 103)]
              + [f"{RUNS}/hopper_from_cheetah_candidates5/hopper_from_cheetah_udil_s{s}.csv"
                 for s in range(104, 116)]
              + sorted(glob.glob(f"{probes}_prune100k_pool9_s103.pool*.csv"))]
    print(f"The recipe's {len(starts)} unpruned starts on tuning seeds: the torso_x row's leaders, "
          "and how often random pools of them keep torso_x (prune_pool.py's estimate):")
    for step in (10000, 20000, 50000, 100000):
        pool_estimate(f"{step // 1000}k", starts, step)
    # At 20k, also the other starts of the 20k pool's tuning runs of seeds 100-101 (they stop
    # there; seed 103's are its 100k pool's, already in), enough to ask what a larger pool keeps.
    starts += [rows(p) for p in sorted(glob.glob(f"{probes}_prune20k_pool9_s10[01].pool*.csv"))]
    pool_estimate(f"20k, with the 20k pools' other starts ({len(starts)})", starts, 20000, (9, 15, 21))
    # Session 35: single starts to 20k on new tuning seeds (116 on), on their own and pooled with
    # the rest.
    fresh = [rows(p) for p in sorted(glob.glob(f"{probes}_to20k_s1[0-9][0-9].csv"))]
    pool_estimate(f"20k, the {len(fresh)} starts of new tuning seeds", fresh, 20000, (9, 15, 21))
    pool_estimate(f"20k, all {len(starts) + len(fresh)} tuning starts", starts + fresh, 20000,
                  (9, 15, 21))
    final = f"{RUNS}/hopper_from_cheetah_pool_final/hopper_from_cheetah"
    print("Final seeds, 1M, the recipe pruned at 20k, pool of 9:")
    udil = report("UDIL", series(f"{final}_udil_recipe_time_prune20k_pool9_s[0-9].csv", 1000000), 1000000)
    states = report("states-only D, same g",
                    series(f"{final}_states_recipe_time_prune20k_pool9_s[0-9].csv", 1000000), 1000000)
    compare("UDIL", udil, "states-only D", states)


def pool_estimate(label, starts, step, sizes=(3, 5, 7, 9)):
    """The torso_x row's leaders over `starts` at `step`, and prune_pool.py's pool estimate."""
    w = [row_weights(r, step) for r in starts]
    leads = collections.Counter(prune_pool.leader(x)[0] for x in w)
    print(f"  {label}: leaders " + ", ".join(f"{k} {n}" for k, n in leads.most_common(3)))
    prune_pool.resample(w, "torso_x", sizes)


if __name__ == "__main__":
    commands = {"cheetah": cheetah, "walker": walker, "hopper": hopper}
    if len(sys.argv) != 2 or sys.argv[1] not in commands:
        sys.exit(f"usage: {sys.argv[0]} {'|'.join(commands)}")
    commands[sys.argv[1]]()
