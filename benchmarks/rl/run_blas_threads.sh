#!/usr/bin/env bash
# The BLAS thread collapse, measured: the same short sweep-arena run (3,000 env steps, 64-wide
# TD3) with the single-threaded OpenBLAS the build links and with the pthread build forced in by
# LD_LIBRARY_PATH (OpenBLAS's default: one worker per core), ROUNDS times each; prints wall, user
# and system seconds per run. Run it on a busy machine (e.g. beside two training runs) to see
# what a user of the pthread build sees. Usage: run_blas_threads.sh BUILD_DIR [ROUNDS]
set -euo pipefail
build=${1:?usage: run_blas_threads.sh BUILD_DIR [ROUNDS]}
rounds=${2:-3}
program="$build/examples/sweep/udil-sweep-imitate"
[[ -x "$program" ]] || { echo "run_blas_threads.sh: $program not built" >&2; exit 1; }
libdir=/usr/lib/$(gcc -print-multiarch)
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| OpenBLAS | round | wall s | user s | system s |"
echo "|---|---:|---:|---:|---:|"
for variant in serial pthread; do
  [[ -d "$libdir/openblas-$variant" ]] || { echo "| $variant | - | not installed | | |"; continue; }
  for ((r = 1; r <= rounds; ++r)); do
    TIMEFORMAT="| $variant | $r | %R | %U | %S |"
    time LD_LIBRARY_PATH="$libdir/openblas-$variant" "$program" --expert gripper \
      --learner longstick --method goal --seed 7 --steps 3000 --eval-interval 3000 \
      --eval-episodes 2 --hidden 64 > /dev/null
  done
done
