#!/bin/sh
# Side-by-side run of the MLP training-step benchmark: udil in up to four builds (Eigen's kernels
# or OpenBLAS; portable or -march=native) and PyTorch, one thread each, one after another in
# rounds so that load from other processes affects all of them alike. Prints a Markdown table of
# CPU times (the median over the rounds).
#
# usage: benchmarks/nn/run_comparison.sh EIGEN_BUILD_DIR OPENBLAS_BUILD_DIR [ROUNDS] [MIN_TIME_S]
set -eu
eigen_dir=$1
blas_dir=$2
rounds=${3:-3}
min_time=${4:-0.5}
here=$(cd "$(dirname "$0")" && pwd)
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
out=$(mktemp -d)
for r in $(seq "$rounds"); do
  for variant in "eigen:$eigen_dir/benchmarks/nn/nn_mlp_benchmark" \
                 "openblas:$blas_dir/benchmarks/nn/nn_mlp_benchmark" \
                 "eigen-native:$eigen_dir/benchmarks/nn/nn_mlp_benchmark_native" \
                 "openblas-native:$blas_dir/benchmarks/nn/nn_mlp_benchmark_native"; do
    name=${variant%%:*}
    binary=${variant#*:}
    [ -x "$binary" ] || continue
    "$binary" --benchmark_min_time="$min_time" --benchmark_format=csv 2>/dev/null |
      awk -F, -v v="$name" '/^"BM_/ { gsub(/"/, "", $1); sub(/^BM_/, "", $1); print v, $1, $4 }' >> "$out/udil.txt"
  done
  /usr/bin/python3 "$here/mlp_pytorch.py" "$min_time" |
    awk '/^torch_/ { sub(/^torch_/, "", $1); print "torch", $1, $2 } /^#/ { print > "/dev/stderr" }' >> "$out/udil.txt"
done
/usr/bin/python3 - "$out/udil.txt" <<'PY'
import collections, statistics, sys
times = collections.defaultdict(list)
for line in open(sys.argv[1]):
    variant, case, us = line.split()
    times[(variant, case)].append(float(us))
median = {k: statistics.median(v) for k, v in times.items()}
variants = [v for v in ["torch", "eigen", "openblas", "eigen-native", "openblas-native"]
            if any(k[0] == v for k in median)]
cases = ["MlpTrainStep/64/100", "MlpTrainStep/256/256", "MlpPredict/64/100", "MlpPredict/256/256",
         "DiscriminatorUpdate/100", "Gemm/64", "Gemm/256"]
def flops(case):
    parts = case.split("/")
    if parts[0] == "Gemm":
        n = int(parts[1]); return 2.0 * n ** 3
    if parts[0] == "MlpTrainStep":
        h, b = int(parts[1]), int(parts[2]); sizes = [23, h, h, 1]
        return sum(2.0 * a * c * b * (2.0 if i == 0 else 3.0)
                   for i, (a, c) in enumerate(zip(sizes[:-1], sizes[1:])))
    return None
print("| case | " + " | ".join(variants) + " |")
print("|---|" + "---|" * len(variants))
for case in cases:
    cells = []
    for v in variants:
        t = median.get((v, case))
        if t is None:
            cells.append("-"); continue
        cell = f"{t:.1f} us"
        f = flops(case)
        if f: cell += f" ({f / t * 1e-3:.0f} GFLOP/s)"
        if v != "torch" and (("torch", case) in median):
            cell += f", {median[('torch', case)] / t:.1f}x torch"
        cells.append(cell)
    print(f"| {case} | " + " | ".join(cells) + " |")
PY
rm -rf "$out"
