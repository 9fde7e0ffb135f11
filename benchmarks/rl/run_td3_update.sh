#!/usr/bin/env bash
# Side by side in one run: udil's td3_update against the PyTorch script, one thread each, at
# (hidden 64, batch 100) and (hidden 256, batch 256). Usage: run_td3_update.sh BUILD_DIR [MODE]
set -euo pipefail
# Debian's python3-torch lives in the system interpreter (not a pyenv/venv one).
python=${PYTHON:-/usr/bin/python3}
build=${1:?usage: run_td3_update.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
echo "| hidden | batch | udil updates/s | PyTorch updates/s | ratio |"
echo "|---:|---:|---:|---:|---:|"
for config in "64 100 3000" "256 256 300"; do
  set -- $config
  u=$("$build/benchmarks/rl/td3_update" --hidden "$1" --batch "$2" --updates "$3" | awk '/^updates_per_second/ {print $2}')
  t=$("$python" "$here/td3_update.py" --hidden "$1" --batch "$2" --updates "$3" | awk '/^updates_per_second/ {print $2}')
  echo "| $1 | $2 | $u | $t | $(python3 -c "print(f'{$u / $t:.2f}x')") |"
done
