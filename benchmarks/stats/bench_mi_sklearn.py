#!/usr/bin/env python3
"""udil::MIEstimator against scikit-learn, side by side in one run, on one thread.

Usage: bench_mi_sklearn.py <path to udil-bench-mi> [--sizes 1000 10000 100000] [--columns 20]

Per-column MI (mutual_info_classif, k = 3) for N samples x 20 columns, and the 2-D transition form
(s_n, s'_n) against the same estimator written with scikit-learn's neighbour search (KDTree,
Chebyshev), which is how one computes it in Python (mutual_info_classif takes 1-D features only).
Prints markdown tables: seconds, speed ratio, and the largest difference of the values next to
scikit-learn's own noise (two random_state seeds of its tie-breaking noise).
"""
import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[var] = "1"

import argparse
import subprocess
import tempfile
import time

import numpy as np
from scipy.special import digamma
from sklearn.feature_selection import mutual_info_classif
from sklearn.neighbors import KDTree
from sklearn.preprocessing import scale


def write(path, x, labels):
    with open(path, "wb") as f:
        np.array([x.shape[0], x.shape[1]], dtype=np.int64).tofile(f)
        np.asfortranarray(x, dtype=np.float64).T.tofile(f)
        labels.astype(np.int32).tofile(f)


def run_udil(binary, mode, x, labels, repeats):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "data.bin")
        write(path, x, labels)
        out = subprocess.run([binary, mode, path, "3", str(repeats)], check=True, capture_output=True,
                             text=True).stdout.split("\n")
    cpu, wall = (float(v) for v in out[0].split()[1:3])
    mi = np.array([float(v) for v in out[1].split()[1:]])
    return cpu, wall, mi


def best_of(repeats, f):
    """Best CPU and wall seconds over the repeats (CPU time counts only this process's work, so
    other jobs on a shared machine do not distort it)."""
    cpu, wall, value = float("inf"), float("inf"), None
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        value = f()
        cpu, wall = min(cpu, time.process_time() - c0), min(wall, time.perf_counter() - w0)
    return cpu, wall, value


def ross_sklearn(x, labels, k=3, seed=0):
    """Ross's estimator for a vector variable with scikit-learn's neighbour search: the steps of
    sklearn's _compute_mi_cd, with the max-norm and unit-variance columns plus its noise."""
    rng = np.random.default_rng(seed)
    x = scale(x, with_mean=False)
    x = x + 1e-10 * np.maximum(1, np.mean(np.abs(x), axis=0)) * rng.standard_normal(x.shape)
    n = x.shape[0]
    radius, k_all, counts = np.empty(n), np.empty(n), np.empty(n)
    for label in np.unique(labels):
        mask = labels == label
        kk = min(k, mask.sum() - 1)
        tree = KDTree(x[mask], metric="chebyshev")
        dist, _ = tree.query(x[mask], k=kk + 1)
        radius[mask] = np.nextafter(dist[:, -1], 0)
        k_all[mask], counts[mask] = kk, mask.sum()
    m = KDTree(x, metric="chebyshev").query_radius(x, radius, count_only=True)
    return max(0.0, digamma(n) + np.mean(digamma(k_all)) - np.mean(digamma(counts)) - np.mean(digamma(m)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--columns", type=int, default=20)
    args = parser.parse_args()
    rng = np.random.default_rng(0)

    print(f"## Per-column MI, {args.columns} columns, k = 3, one thread\n")
    print("| N | udil CPU s | sklearn CPU s | speed-up (CPU) | speed-up (wall) | max abs diff udil - sklearn |"
          " sklearn seed-to-seed |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for n in args.sizes:
        labels = rng.integers(0, 2, n)
        shift = np.linspace(0.0, 1.0, args.columns)
        x = rng.standard_normal((n, args.columns)) + labels[:, None] * shift[None, :]
        repeats = 3 if n <= 10000 else 1
        c_udil, w_udil, mi_udil = run_udil(args.binary, "columns", x, labels, repeats)
        c_sk, w_sk, mi_sk = best_of(repeats, lambda: mutual_info_classif(x, labels, n_neighbors=3, random_state=0))
        mi_sk1 = mutual_info_classif(x, labels, n_neighbors=3, random_state=1)
        print(f"| {n} | {c_udil:.4f} | {c_sk:.3f} | {c_sk / c_udil:.0f}x | {w_sk / w_udil:.0f}x | "
              f"{np.abs(mi_udil - mi_sk).max():.2e} | {np.abs(mi_sk1 - mi_sk).max():.2e} |", flush=True)

    print("\n## 2-D transition form (s, s'), k = 3, one thread\n")
    print("| N | udil CPU s | sklearn-KDTree CPU s | speed-up (CPU) | speed-up (wall) | udil MI |"
          " sklearn-KDTree MI | seed-to-seed |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in args.sizes:
        m = n // 2
        s = rng.standard_normal(m)
        expert = np.column_stack([s, s + 0.3 + 0.2 * rng.standard_normal(m)])
        random = rng.standard_normal((m, 2))
        x = np.vstack([expert, random])
        labels = np.concatenate([np.ones(m, dtype=np.int64), np.zeros(m, dtype=np.int64)])
        repeats = 3 if n <= 10000 else 1
        c_udil, w_udil, mi_udil = run_udil(args.binary, "joint", x, labels, repeats)
        c_sk, w_sk, mi_sk = best_of(repeats, lambda: ross_sklearn(x, labels, seed=0))
        mi_sk1 = ross_sklearn(x, labels, seed=1)
        print(f"| {n} | {c_udil:.4f} | {c_sk:.3f} | {c_sk / c_udil:.1f}x | {w_sk / w_udil:.1f}x | {mi_udil[0]:.6f} |"
              f" {mi_sk:.6f} | {abs(mi_sk1 - mi_sk):.1e} |", flush=True)


if __name__ == "__main__":
    main()
