"""POT's ot.gromov.entropic_gromov_wasserstein on the inputs of gw_coupling.cpp (same defaults as
GWIL: square loss, epsilon 5e-3, max_iter 1000, tol 1e-9). Process CPU time, one thread.
Last line: `seconds_per_coupling X iterations Y loss Z` (iterations: POT checks convergence every
10th iteration, so this is the number of checks times 10, an upper bound).
Usage: gw_coupling_pot.py -n 100 -m 100 [--repeats 3]"""
import argparse
import time
import warnings

import numpy as np
import ot


def curve(n, d, phase):
    t = np.arange(n)[:, None]
    k = np.arange(d)[None, :]
    return np.sin(0.05 * (k + 1) * t + phase * k) + 0.01 * t


def distances(x):
    c = ot.dist(x, x, metric='euclidean')
    return c / c.max()


parser = argparse.ArgumentParser()
parser.add_argument('-n', type=int, default=100)
parser.add_argument('-m', type=int, default=100)
parser.add_argument('--repeats', type=int, default=3)
args = parser.parse_args()
c1, c2 = distances(curve(args.n, 17, 0.3)), distances(curve(args.m, 12, 0.7))
p, q = ot.unif(args.n), ot.unif(args.m)
warnings.simplefilter('ignore')  # "Sinkhorn did not converge" at this epsilon


def solve():
    return ot.gromov.entropic_gromov_wasserstein(c1, c2, p, q, 'square_loss', epsilon=5e-3,
                                                 max_iter=1000, tol=1e-9, log=True)


solve()
start = time.process_time()
for _ in range(args.repeats):
    T, log = solve()
seconds = (time.process_time() - start) / args.repeats
print(f"seconds_per_coupling {seconds:.6g} iterations {10 * len(log['err'])} loss {log['gw_dist']:.10g}")
