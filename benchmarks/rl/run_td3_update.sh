#!/usr/bin/env bash
# Side by side in one run: udil's td3_update against the PyTorch script, one thread each, at
# (hidden 64, batch 100) and (hidden 256, batch 256), TD3 and DAC updates, for td3_update (portable
# build) and td3_update_native (-march=native). Each configuration runs ROUNDS times (default 3),
# the three programs one after another in every round; the table gives the median rate of each
# (updates per CPU second) and the ratios of the medians. Usage: run_td3_update.sh BUILD_DIR [ROUNDS]
set -euo pipefail
# Debian's python3-torch lives in the system interpreter (not a pyenv/venv one).
python=${PYTHON:-/usr/bin/python3}
build=${1:?usage: run_td3_update.sh BUILD_DIR [ROUNDS]}
rounds=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
# The peer: Debian's PyTorch, on the same OpenBLAS as udil's default build.
if ! "$python" -c "import torch" 2>/dev/null; then
  sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
  sudo_if_needed apt-get update -q
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -q python3-torch
fi
rate() { "$@" | awk '/^updates_per_second/ {print $2}'; }
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
# Some machines pin OpenBLAS's kernels (OPENBLAS_CORETYPE) for every process; both sides run the same.
echo "OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}; OpenBLAS runs its $(OPENBLAS_VERBOSE=2 "$build/benchmarks/rl/td3_update" --updates 1 2>&1 | sed -n 's/^Core: //p') kernels"
echo "| update | hidden | batch | udil portable | udil native | PyTorch | portable / PyTorch | native / PyTorch |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for mode in td3 dac; do
  for config in "64 100 2000" "256 256 200"; do
    set -- $config
    args=(--mode "$mode" --hidden "$1" --batch "$2" --updates "$3")
    us=() ns=() ts=()
    for ((r = 0; r < rounds; ++r)); do
      us+=("$(rate "$build/benchmarks/rl/td3_update" "${args[@]}")")
      ns+=("$(rate "$build/benchmarks/rl/td3_update_native" "${args[@]}")")
      ts+=("$(rate "$python" "$here/td3_update.py" "${args[@]}")")
    done
    u=$(median "${us[@]}") n=$(median "${ns[@]}") t=$(median "${ts[@]}")
    echo "| $mode | $1 | $2 | $u | $n | $t | $("$python" -c "print(f'{$u / $t:.2f}x')") | $("$python" -c "print(f'{$n / $t:.2f}x')") |"
  done
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
