#!/usr/bin/env bash
# Side by side in one run: udil's gw_coupling against POT's entropic_gromov_wasserstein
# (gw_coupling_pot.py) on the same inputs, one thread each, for n = m = 100, 200, 500.
# Usage: run_gw_coupling.sh BUILD_DIR [REPEATS]
set -euo pipefail
python=${PYTHON:-/usr/bin/python3}  # Debian's python3-pot lives in the system interpreter
build=${1:?usage: run_gw_coupling.sh BUILD_DIR [REPEATS]}
repeats=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
field() { awk -v f="$1" '{for (i = 1; i < NF; ++i) if ($i == f) print $(i + 1)}'; }
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| n = m | udil s/coupling | udil iterations | POT s/coupling | POT iterations (checks x 10) | POT / udil | udil loss | POT loss |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|"
for n in 100 200 500; do
  u=$("$build/benchmarks/baselines/gw_coupling" -n "$n" -m "$n" --repeats "$repeats" | tail -1)
  p=$("$python" "$here/gw_coupling_pot.py" -n "$n" -m "$n" --repeats "$repeats" | tail -1)
  us=$(field seconds_per_coupling <<<"$u") ps=$(field seconds_per_coupling <<<"$p")
  echo "| $n | $us | $(field iterations <<<"$u") | $ps | $(field iterations <<<"$p") |" \
       "$("$python" -c "print(f'{$ps / $us:.1f}x')") | $(field loss <<<"$u") | $(field loss <<<"$p") |"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
