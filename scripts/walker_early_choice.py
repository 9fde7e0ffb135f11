#!/usr/bin/env python3
"""What a walker run's 50k row says about its end, from the committed CSVs (sessions 24-25).

  scripts/walker_early_choice.py best-of   # keep the least accurate D of every 2 to 6 seeds
  scripts/walker_early_choice.py angles    # g's angle weights beside torso_x on the torso_x starts
  scripts/walker_early_choice.py five      # the best of five starts on the final seeds
  scripts/walker_early_choice.py price     # the squared price 0.05 against 0.01, tuning seeds
  scripts/walker_early_choice.py five05    # the best of five and the single start with price 0.05
  scripts/walker_early_choice.py cheetah   # hopper from cheetah: the 50k row against the 200k end
  scripts/walker_early_choice.py cheetah-finals  # hopper from cheetah: best of five on seeds 0-5
  scripts/walker_early_choice.py cheetah-no-time # hopper from cheetah: UDIL and states-only D without D's time
  scripts/walker_early_choice.py walker-probes   # walker from hopper: session 28's probes of g
  scripts/walker_early_choice.py walker-leaders  # walker from hopper: g's two largest entries over time

best-of: over the 12 non-final seeds of hopper from walker (--embedding 1 --encoder-weight-decay
0.01, 200k), for each reading step and every subset of 2 to 6 seeds, keeps the seed whose
discriminator_accuracy at that step is lowest; prints the mean 200k distance of the kept seeds and
the share past 2.5 m. angles: for every run to 200k whose torso_x weight exceeds 0.4 at 50k, the
sum of its weights on the angle entries at 50k beside the 200k distance. five: each final seed's
five candidates (D's accuracy and g's torso_x weight at 50k), the chosen one's distance at 800k,
and paired differences against the single start and the best of three. price: means, standard
errors and the difference of the means in standard errors, at 200k and 1M. five05: as five for
the squared price 0.05 on the final seeds, with paired differences against its single start and
against price 0.01's best of five and single start. cheetah: for hopper from cheetah (the recipe +
D's time) on the tuning seeds, each run's D accuracy and g's torso_x weight at 50k beside its 200k
distance, and what keeping the least accurate D or the largest torso_x weight of every 3 or 5
seeds gives; then the final seeds' five candidates at 50k. cheetah-finals: hopper from cheetah on
the final seeds, the chosen candidate at 800k and candidate 0 (the single start) at 1M, against the
1M table's UDIL (an older build), frozen g, states-only D and GWIL, and against the baselines rerun
by this build on the seeds done. cheetah-no-time: hopper from cheetah at 1M on the final seeds, UDIL
and the states-only D with and without D's time on one build, each pair's difference in standard
errors (unpaired and paired). walker-probes: walker from hopper at 200k on the tuning seeds, each
probe's finals, its paired difference from the learned g, and g's torso_x weight, largest other
weight and the other weights' median and sum at 200k. walker-probes-600k: the same for g from 0.01
(alone and with the squared price 0.05) and for g's rows on the simplex with Adam step 1e-3 at
600k, and for the pruned g at 300k, with D's accuracy and the paired difference.
walker-leaders: for session 30's probes, g's two largest entries at 10k-200k per seed, g on
torso_x alone on seeds 103-105, and the simplex with step 1e-3 against the step alone, paired.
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


def mean_se(values):
    return statistics.mean(values), statistics.stdev(values) / len(values) ** 0.5


def candidate(s, k):
    """Candidate k of final seed s: its file, whose rows run on to the end where it was chosen."""
    if k == 0:
        return f"{RUNS}/walker_1m_price/{SETTING}_s{s}.csv"
    run = (f"{RUNS}/walker_1m_candidates/{SETTING}_candidates3_s{s}" if k < 3 else
           f"{RUNS}/walker_1m_candidates5/{SETTING}_candidates5_s{s}")
    alone = f"{run}.candidate{k}.csv"
    return alone if glob.glob(alone) else f"{run}.csv"


def chosen(s, count):
    return min(range(count),
               key=lambda k: float(rows(candidate(s, k))[50000]["discriminator_accuracy"]))


def five():
    at = lambda path, step: float(rows(path)[step]["score_mean"])
    series = {"five at 800k": [], "three at 800k": [], "three at 900k": [], "single at 1M": []}
    for s in range(6):
        cells = []
        for k in range(5):
            r = rows(candidate(s, k))[50000]
            cells.append(f"{k}: {float(r['discriminator_accuracy']):.4f} "
                         f"({float(r['g.torso_x.torso_x']):.2f})")
        best5, best3 = chosen(s, 5), chosen(s, 3)
        series["five at 800k"].append(at(candidate(s, best5), 800000))
        series["three at 800k"].append(at(candidate(s, best3), 800000))
        series["three at 900k"].append(at(candidate(s, best3), 900000))
        series["single at 1M"].append(at(candidate(s, 0), 1000000))
        print(f"seed {s}  {'  '.join(cells)}  chosen {best5} (of three: {best3})  "
              f"{series['five at 800k'][-1]:.2f} m at 800k")
    for name, values in series.items():
        m, e = mean_se(values)
        print(f"{name}: {' / '.join(f'{v:.2f}' for v in values)} = {m:.2f} +- {e:.2f}")
    for other in ("single at 1M", "three at 900k", "three at 800k"):
        m, e = mean_se([a - b for a, b in zip(series["five at 800k"], series[other])])
        print(f"five at 800k - {other}: {m:+.2f} +- {e:.2f} ({m / e:.1f} s.e.)")


PRICE05 = "hopper_from_walker_udil_embedding1_weight_decay0.05"


def candidate05(s, k):
    """Candidate k of final seed s with price 0.05 (k = 0 the single run, to 1M)."""
    run = f"{RUNS}/walker_1m_price05/{PRICE05}"
    return f"{run}_s{s}.csv" if k == 0 else f"{run}_candidates5_s{s}.candidate{k}.csv"


def five05():
    at = lambda path, step: float(rows(path)[step]["score_mean"])
    series = {"0.05 five at 800k": [], "0.05 single at 1M": [], "0.01 five at 800k": [],
              "0.01 single at 1M": []}
    for s in range(6):
        accuracy = lambda k: float(rows(candidate05(s, k))[50000]["discriminator_accuracy"])
        cells = [f"{k}: {accuracy(k):.4f} "
                 f"({float(rows(candidate05(s, k))[50000]['g.torso_x.torso_x']):.2f})"
                 for k in range(5)]
        best = min(range(5), key=accuracy)
        series["0.05 five at 800k"].append(at(candidate05(s, best), 800000))
        series["0.05 single at 1M"].append(at(candidate05(s, 0), 1000000))
        series["0.01 five at 800k"].append(at(candidate(s, chosen(s, 5)), 800000))
        series["0.01 single at 1M"].append(at(candidate(s, 0), 1000000))
        print(f"seed {s}  {'  '.join(cells)}  chosen {best}  "
              f"{series['0.05 five at 800k'][-1]:.2f} m at 800k")
    for name, values in series.items():
        m, e = mean_se(values)
        print(f"{name}: {' / '.join(f'{v:.2f}' for v in values)} = {m:.2f} +- {e:.2f}, "
              f"median {statistics.median(values):.2f}")
    for a, b in (("0.05 five at 800k", "0.05 single at 1M"), ("0.05 five at 800k", "0.01 five at 800k"),
                 ("0.05 single at 1M", "0.01 single at 1M")):
        m, e = mean_se([x - y for x, y in zip(series[a], series[b])])
        print(f"{a} - {b}: {m:+.2f} +- {e:.2f} ({m / e:.1f} s.e.)")


def cheetah():
    paths = glob.glob(f"{RUNS}/rung3_recenter/hopper_from_cheetah_udil_recipe_time_s10[013].csv") + \
        glob.glob(f"{RUNS}/hopper_from_cheetah_candidates5/hopper_from_cheetah_udil_s1[01][0-9].csv")
    runs = {seed(p): rows(p) for p in paths}
    reading = lambda s, column: float(runs[s][50000][column])
    end = lambda s: float(runs[s][200000]["score_mean"])
    for s in sorted(runs, key=int):
        print(f"seed {s}: D {reading(s, 'discriminator_accuracy'):.4f}  torso_x "
              f"{reading(s, 'g.torso_x.torso_x'):.2f} at 50k  {end(s):6.2f} m at 200k")
    print(f"{len(runs)} seeds at random: {statistics.mean(end(s) for s in runs):.2f} m")
    for size in (size for size in (3, 5) if size <= len(runs)):
        for name, key in (("least accurate D", lambda s: reading(s, "discriminator_accuracy")),
                          ("largest torso_x", lambda s: -reading(s, "g.torso_x.torso_x"))):
            kept = [end(min(sub, key=key)) for sub in itertools.combinations(runs, size)]
            print(f"best of {size} by {name}: {statistics.mean(kept):.2f} m")
    for s in range(6):
        cells = []
        for k in range(5):
            r = rows(f"{RUNS}/hopper_from_cheetah_candidates5/"
                     f"hopper_from_cheetah_udil_candidates5_s{s}.candidate{k}.csv")[50000]
            cells.append(f"{k}: {float(r['discriminator_accuracy']):.4f} "
                         f"({float(r['g.torso_x.torso_x']):.2f})")
        print(f"final seed {s}  {'  '.join(cells)}")


CHEETAH_FINALS = f"{RUNS}/hopper_from_cheetah_candidates5/hopper_from_cheetah_udil_candidates5"


def cheetah_finals():
    at = lambda path, step: float(rows(path)[step]["score_mean"])
    candidate = lambda s, k: f"{CHEETAH_FINALS}_s{s}.candidate{k}.csv"
    table = lambda method, s: f"{RUNS}/walker_1m_time/hopper_from_cheetah_{method}_s{s}.csv"
    series = {"five at 800k": [], "single at 1M": []}
    series.update({f"table {m} at 1M": [] for m in ("udil", "frozen", "states", "gwil")})
    for s in range(6):
        accuracy = lambda k: float(rows(candidate(s, k))[50000]["discriminator_accuracy"])
        best = min(range(5), key=accuracy)
        series["five at 800k"].append(at(candidate(s, best), 800000))
        series["single at 1M"].append(at(candidate(s, 0), 1000000))
        for m in ("udil", "frozen", "states", "gwil"):
            series[f"table {m} at 1M"].append(at(table(m, s), 1000000))
        print(f"seed {s}: chosen {best} (D {accuracy(best):.4f} at 50k), "
              f"{series['five at 800k'][-1]:.2f} m at 800k; candidate 0 "
              f"{series['single at 1M'][-1]:.2f} m at 1M")
    for name, values in series.items():
        m, e = mean_se(values)
        print(f"{name}: {' / '.join(f'{v:.2f}' for v in values)} = {m:.2f} +- {e:.2f}, "
              f"median {statistics.median(values):.2f}")
    for a, b in (("five at 800k", "single at 1M"), ("single at 1M", "table udil at 1M")):
        m, e = mean_se([x - y for x, y in zip(series[a], series[b])])
        print(f"{a} - {b}, paired: {m:+.2f} +- {e:.2f} ({m / e:.1f} s.e.)")
    for a in ("five at 800k", "single at 1M"):
        for b in ("table frozen at 1M", "table states at 1M", "table gwil at 1M"):
            (ma, ea), (mb, eb) = mean_se(series[a]), mean_se(series[b])
            e = (ea ** 2 + eb ** 2) ** 0.5
            print(f"{a} - {b}: {ma - mb:+.2f}, {(ma - mb) / e:.1f} s.e. of the difference ({e:.2f})")
    # The baselines rerun by this build, on the seeds done so far.
    for method in ("states", "frozen", "gwil"):
        done = sorted(int(seed(p)) for p in glob.glob(
            f"{RUNS}/hopper_from_cheetah_rebuilt_baselines/hopper_from_cheetah_{method}_s[0-5].csv"))
        if len(done) < 2:
            continue
        ours = [series["single at 1M"][s] for s in done]
        theirs = [at(f"{RUNS}/hopper_from_cheetah_rebuilt_baselines/hopper_from_cheetah_{method}_s{s}.csv",
                     1000000) for s in done]
        (ma, ea), (mb, eb) = mean_se(ours), mean_se(theirs)
        e = (ea ** 2 + eb ** 2) ** 0.5
        print(f"{method} rerun by this build, seeds {done}: {' / '.join(f'{v:.2f}' for v in theirs)} "
              f"= {mb:.2f} +- {eb:.2f}; single start on those seeds {ma:.2f} +- {ea:.2f}: "
              f"{ma - mb:+.2f}, {(ma - mb) / e:.1f} s.e. of the difference ({e:.2f})")
        older = [series[f"table {method} at 1M"][s] for s in done]
        md, ed = mean_se([a - b for a, b in zip(theirs, older)])
        print(f"  the table's (older builds) on those seeds: {' / '.join(f'{v:.2f}' for v in older)} "
              f"= {statistics.mean(older):.2f}; this build minus the older, paired {md:+.2f} +- {ed:.2f}")
        m6, e6 = mean_se(series["single at 1M"])
        e = (e6 ** 2 + eb ** 2) ** 0.5
        print(f"  single start on seeds 0-5 ({m6:.2f} +- {e6:.2f}) against it: {m6 - mb:+.2f}, "
              f"{(m6 - mb) / e:.1f} s.e. of the difference ({e:.2f})")


def cheetah_no_time():
    at = lambda path: float(rows(path)[1000000]["score_mean"])
    series = {"UDIL with D's time (single start)": f"{CHEETAH_FINALS}_s{{s}}.candidate0.csv",
              "states-only D with D's time": f"{RUNS}/hopper_from_cheetah_rebuilt_baselines/"
                                             "hopper_from_cheetah_states_s{s}.csv"}
    for method, name in (("udil", "UDIL"), ("states", "states-only D")):
        series[f"{name} without D's time"] = (f"{RUNS}/hopper_from_cheetah_no_time/"
                                              f"hopper_from_cheetah_{method}_s{{s}}.csv")
    finals = {}
    for name, pattern in series.items():
        finals[name] = {s: at(pattern.format(s=s)) for s in range(6) if glob.glob(pattern.format(s=s))}
        m, e = mean_se(list(finals[name].values())) if len(finals[name]) > 1 else (float("nan"),) * 2
        print(f"{name}, seeds {sorted(finals[name])}: "
              f"{' / '.join(f'{v:.2f}' for v in finals[name].values())} = {m:.2f} +- {e:.2f}")
    names = list(series)
    for a, b in itertools.combinations(names, 2):
        both = sorted(set(finals[a]) & set(finals[b]))
        if len(both) < 2:
            continue
        (ma, ea), (mb, eb) = mean_se([finals[a][s] for s in both]), mean_se([finals[b][s] for s in both])
        e = (ea ** 2 + eb ** 2) ** 0.5
        d, de = mean_se([finals[a][s] - finals[b][s] for s in both])
        print(f"{a} - {b}, seeds {both}: {ma - mb:+.2f}, {(ma - mb) / e:.1f} s.e. of the difference "
              f"({e:.2f}); paired {d:+.2f} +- {de:.2f}")


def price():
    base = glob.glob(f"{RUNS}/rung3_g_scale/{SETTING}_s10[0-2].csv") + glob.glob(
        f"{RUNS}/rung3_early_decision/{SETTING}_s10[3-7].csv")
    larger = glob.glob(f"{RUNS}/rung3_g_l1_change/hopper_from_walker_udil_embedding1_"
                       "weight_decay0.05_s10[0-7].csv")
    for step, a, b in ((200000, base, larger),
                       (1000000, glob.glob(f"{RUNS}/rung3_g_scale_1m/{SETTING}_s10*.csv"),
                        glob.glob(f"{RUNS}/rung3_g_scale_1m/hopper_from_walker_udil_embedding1_"
                                  "weight_decay0.05_s10*.csv"))):
        ends = [{seed(p): float(rows(p)[step]["score_mean"]) for p in paths} for paths in (a, b)]
        (ma, ea), (mb, eb) = (mean_se(list(e.values())) for e in ends)
        line = (f"at {step // 1000}k: 0.01 {ma:.2f} +- {ea:.2f} ({len(ends[0])} seeds, "
                f"{sum(v > 2.5 for v in ends[0].values())} past 2.5 m), 0.05 {mb:.2f} +- {eb:.2f} "
                f"({len(ends[1])}, {sum(v > 2.5 for v in ends[1].values())}); difference "
                f"{mb - ma:+.2f}, {(mb - ma) / (ea ** 2 + eb ** 2) ** 0.5:.1f} s.e.")
        both = sorted(set(ends[0]) & set(ends[1]), key=int)
        if len(both) > 1:
            m, e = mean_se([ends[1][s] - ends[0][s] for s in both])
            line += f"; paired over {len(both)} seeds {m:+.2f} +- {e:.2f}"
        print(line)


def g_shape(r):
    g = {c[len("g.torso_x."):]: float(v) for c, v in r.items() if c.startswith("g.torso_x.")}
    others = [v for c, v in g.items() if c != "torso_x"]
    other = max((v, c) for c, v in g.items() if c != "torso_x")
    return (f"{g['torso_x']:.2f}/{other[1]} {other[0]:.2f} "
            f"({statistics.median(others):.2f}, {sum(others):.2f})")


def walker_probes_600k():
    wfh = f"{RUNS}/walker_from_hopper_probes/walker_from_hopper_udil_embedding1"
    finals = {}
    for name, step in (("init0.01_to600k", 600000), ("init0.01_weight_decay0.05_to600k", 600000),
                       ("simplex_lr1e-3_to600k", 600000), ("prune100k", 300000)):
        ends = {seed(p): rows(p)[step] for p in sorted(glob.glob(f"{wfh}_{name}_s10[0-2].csv"))}
        finals[name] = {k: float(r["score_mean"]) for k, r in ends.items()}
        m, e = mean_se(list(finals[name].values()))
        print(f"{name}: {' / '.join(f'{v:.2f}' for v in finals[name].values())} = {m:.2f} +- {e:.2f}; "
              f"D accuracy {' / '.join(r['discriminator_accuracy'][:5] for r in ends.values())}; "
              f"torso_x / largest other (others' median, sum) at {step // 1000}k: "
              f"{', '.join(g_shape(r) for r in ends.values())}")
    a, b = finals["init0.01_to600k"], finals["init0.01_weight_decay0.05_to600k"]
    d, de = mean_se([b[k] - a[k] for k in sorted(set(a) & set(b))])
    print(f"price 0.05 beside it, paired: {d:+.2f} +- {de:.2f}")


def walker_leaders():
    wfh = f"{RUNS}/walker_from_hopper_probes/walker_from_hopper_udil_embedding1"
    for name in ("simplex", "simplex_lr1e-3", "lr1e-3", "simplex_lr1e-3_prune20k",
                 "simplex_lr1e-3_prune20k_weight_decay0.05", "simplex_prune20k", "prune100k"):
        for p in sorted(glob.glob(f"{wfh}_{name}_s10[0-2].csv")):
            r = rows(p)
            cells = []
            for step in (10000, 20000, 50000, 100000, 200000):
                g = {c[len("g.torso_x."):]: float(v) for c, v in r[step].items()
                     if c.startswith("g.torso_x.")}
                (a, wa), (b, wb) = sorted(g.items(), key=lambda kv: -kv[1])[:2]
                cells.append(f"{step // 1000}k {a} {wa:.2f} / {b} {wb:.2f}")
            print(f"{name} s{seed(p)}: " + ", ".join(cells))
    ends = lambda name: {seed(p): float(rows(p)[200000]["score_mean"])
                         for p in glob.glob(f"{wfh}_{name}_s10[0-2].csv")}
    more = sorted(glob.glob(f"{wfh}_counterpart_support_s10[3-5].csv"))
    if more:
        finals = [float(rows(p)[200000]["score_mean"]) for p in more]
        m, e = mean_se(finals + [float(rows(p)[200000]["score_mean"]) for p in
                                 sorted(glob.glob(f"{wfh}_counterpart_support_s10[0-2].csv"))])
        print(f"g on torso_x alone, seeds {[seed(p) for p in more]}: "
              f"{' / '.join(f'{v:.2f}' for v in finals)}; with seeds 100-102 {m:.2f} +- {e:.2f}")
    a, b = ends("simplex_lr1e-3"), ends("lr1e-3")
    d, de = mean_se([a[k] - b[k] for k in sorted(a)])
    print(f"the simplex with step 1e-3 against the step alone, paired at 200k: {d:+.2f} +- {de:.2f}")


def walker_probes():
    wfh = f"{RUNS}/walker_from_hopper_probes/walker_from_hopper"
    probes = {"learned g": f"{RUNS}/walker_pairs_200k/walker_from_hopper_udil_embedding1",
              "g frozen": f"{wfh}_frozen_embedding1"}
    for name in ("weight_decay0.05", "init0.05", "init0.05_lr1e-3", "change_only",
                 "change_only_step_scaled", "raw_same_kind_support", "standardized_d", "recentering1000",
                 "stride50", "stride50_change_only", "l1_0.05", "l1_0.2", "init0.01",
                 "discriminator_stride50", "simplex", "simplex_lr1e-3", "simplex_lr3e-3", "lr1e-3",
                 "prune100k", "simplex_lr1e-3_prune20k", "simplex_lr1e-3_prune20k_weight_decay0.05",
                 "simplex_prune20k",
                 "counterpart_support"):
        probes[name] = f"{wfh}_udil_embedding1_{name}"
    probes["states-only D"] = f"{wfh}_states_embedding1"
    finals = {}
    for name, stem in probes.items():
        paths = sorted(glob.glob(f"{stem}_s10[0-2].csv"))
        if not paths:
            continue
        ends = {seed(p): rows(p)[200000] for p in paths}
        finals[name] = {k: float(r["score_mean"]) for k, r in ends.items()}
        m, e = mean_se(list(finals[name].values())) if len(ends) > 1 else (float("nan"),) * 2
        weights = []
        for k, r in sorted(ends.items()):
            weights.append(g_shape(r))
        line = (f"{name}: {' / '.join(f'{v:.2f}' for v in finals[name].values())} = {m:.2f} +- {e:.2f}"
                f"; torso_x / largest other (others' median, sum) at 200k: {', '.join(weights)}")
        both = sorted(set(finals[name]) & set(finals["learned g"]))
        if name != "learned g" and len(both) > 1:
            d, de = mean_se([finals[name][k] - finals["learned g"][k] for k in both])
            line += f"; paired against the learned g {d:+.2f} +- {de:.2f}"
        print(line)


if __name__ == "__main__":
    {"best-of": best_of, "angles": angles, "five": five, "price": price, "five05": five05, "cheetah": cheetah,
     "cheetah-finals": cheetah_finals, "cheetah-no-time": cheetah_no_time, "walker-probes": walker_probes,
     "walker-probes-600k": walker_probes_600k, "walker-leaders": walker_leaders}[sys.argv[1] if len(sys.argv) > 1 else "best-of"]()
