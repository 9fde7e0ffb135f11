"""Reference numbers for gromov_wasserstein_test.cpp, computed with POT 0.8.2 (Debian python3-pot).

Command: /usr/bin/python3 tests/baselines/gromov_wasserstein_reference.py
Prints C++ initialisers; the test holds a copy of them (it does not run this script).
"""
import numpy as np
import ot

# Two small trajectories of different dimensions and lengths (rows = points).
X = np.array([[0.0, 0.0, 0.0], [0.3, 0.1, -0.2], [0.7, 0.4, -0.1],
              [1.2, 0.2, 0.3], [1.5, -0.3, 0.4], [1.6, -0.9, 0.2]])
Y = np.array([[0.0, 1.0], [0.4, 0.8], [0.9, 0.9], [1.1, 0.3], [0.8, -0.4]])


def distances(P):
    D = ot.dist(P, P, metric='euclidean')
    return D / D.max()


def show(name, a):
    a = np.atleast_2d(a)
    rows = ",\n    ".join(", ".join(f"{v:.17g}" for v in r) for r in a)
    print(f"// {name}: {a.shape[0]} x {a.shape[1]}\n{{\n    {rows}}}")


C1, C2 = distances(X), distances(Y)
p, q = ot.unif(len(X)), ot.unif(len(Y))
show("C1", C1)
show("C2", C2)
for eps in (5e-3, 5e-2):
    T, log = ot.gromov.entropic_gromov_wasserstein(C1, C2, p, q, 'square_loss', epsilon=eps,
                                                   max_iter=1000, tol=1e-9, log=True)
    constC, hC1, hC2 = ot.gromov.init_matrix(C1, C2, p, q, 'square_loss')
    tens = ot.gromov.tensor_product(constC, hC1, hC2, T)
    print(f"// epsilon {eps}: outer checks {len(log['err'])}, last err {log['err'][-1]:.3g}")
    show(f"T (epsilon {eps})", T)
    print(f"// gw loss (epsilon {eps}): {log['gw_dist']:.17g}")
    show(f"rewards (epsilon {eps})", -np.sum(T * tens, axis=0))
# The tensor product at a coupling that is not the product of its marginals' kind.
T0 = np.arange(1.0, 31.0).reshape(6, 5)
T0 /= T0.sum() * 1.0
constC, hC1, hC2 = ot.gromov.init_matrix(C1, C2, T0.sum(1), T0.sum(0), 'square_loss')
show("L x T0", ot.gromov.tensor_product(constC, hC1, hC2, T0))
print(f"// loss at T0: {ot.gromov.gwloss(constC, hC1, hC2, T0):.17g}")
# The curve of IsometricCopyGivesZeroLossAndAPermutation coupled with itself (GW is invariant to
# isometries and equivariant under permutations, so its rotated, permuted copy gives the same loss).
i = np.arange(12)
t = 0.15 * i + 0.02 * i * i
Z = np.stack([np.cos(2 * t), np.sin(2 * t), 0.5 * t], 1)
C = distances(Z)
for eps in (5e-3, 1e-3):
    T, log = ot.gromov.entropic_gromov_wasserstein(C, C, ot.unif(12), ot.unif(12), 'square_loss',
                                                   epsilon=eps, log=True)
    print(f"// curve with itself, epsilon {eps}: gw loss {log['gw_dist']:.17g}, "
          f"smallest row maximum * n {(T.max(1) * 12).min():.10f}")
