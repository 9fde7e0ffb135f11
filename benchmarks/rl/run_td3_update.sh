#!/usr/bin/env bash
# Side by side in one run: udil's td3_update against the PyTorch script, one thread each, at
# (hidden 64, batch 100) and (hidden 256, batch 256), TD3 and DAC updates, for td3_update (portable
# build) and td3_update_native (-march=native). Usage: run_td3_update.sh BUILD_DIR
set -euo pipefail
# Debian's python3-torch lives in the system interpreter (not a pyenv/venv one).
python=${PYTHON:-/usr/bin/python3}
build=${1:?usage: run_td3_update.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
rate() { "$@" | awk '/^updates_per_second/ {print $2}'; }
echo "| update | hidden | batch | udil portable | udil native | PyTorch | portable / PyTorch | native / PyTorch |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for mode in td3 dac; do
  for config in "64 100 2000" "256 256 200"; do
    set -- $config
    args=(--mode "$mode" --hidden "$1" --batch "$2" --updates "$3")
    u=$(rate "$build/benchmarks/rl/td3_update" "${args[@]}")
    n=$(rate "$build/benchmarks/rl/td3_update_native" "${args[@]}")
    t=$(rate "$python" "$here/td3_update.py" "${args[@]}")
    echo "| $mode | $1 | $2 | $u | $n | $t | $("$python" -c "print(f'{$u / $t:.2f}x')") | $("$python" -c "print(f'{$n / $t:.2f}x')") |"
  done
done
