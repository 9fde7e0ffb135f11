#!/usr/bin/env bash
# The walker table's grid: scripts/grid/manifest.sh's table figure holds each pair's setting and
# the baselines, and scripts/walker_table.py prints known finals, margins and wall time from a
# grid's OUT.
#   tests/grid/walker_table_test.sh SOURCE_DIR PYTHON (a python3 with numpy)
set -euo pipefail
src="${1:?}" python="${2:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

manifest=$(FIGURES=table SEEDS="0 1" "$src/scripts/grid/manifest.sh")
runs=$(grep -v '^#' <<< "$manifest")
[[ $(wc -l <<< "$runs") -eq 20 ]] || fail "expected 10 lines x 2 seeds, got: $runs"
line() { grep "^$1 " <<< "$runs" || fail "no run $1"; }
[[ $(line table_walker_from_hopper_udil_s1) == *"--encoder-prune-unit-gain --prune-pool 9"*"--hidden 64"*"--seed 1" ]] ||
  fail "walker from hopper's setting: $(line table_walker_from_hopper_udil_s1)"
[[ $(line table_cheetah_from_hopper_states_s0) == *"--method udil-states"*"--encoder-prune-step 20000"* ]] ||
  fail "cheetah from hopper's states-only D: $(line table_cheetah_from_hopper_states_s0)"
for pair in cheetah_from_hopper hopper_from_cheetah; do
  for run in "table_${pair}_frozen_s0" "table_${pair}_gwil_s0"; do
    [[ $(line "$run") != *prune* ]] || fail "$run has a prune, which a frozen g or GWIL cannot use"
  done
done
for run in table_hopper_from_cheetah_udil_s0 table_hopper_from_cheetah_states_s0; do
  [[ $(line "$run") == *"--encoder-range nonnegative"*"--encoder-prune-step 20000 --prune-pool 9"*"--steps 1000000"* ]] ||
    fail "hopper from cheetah's setting: $(line "$run")"
done

# Known finals: hopper from cheetah's UDIL 1..6 m on seeds 0-5, its frozen g 0 / 0 / 3 m on seeds 0-2.
mkdir -p "$work/out/runs"
csv() { printf 'env_steps,score_mean\n10,-9\n20,%s\n' "$2" > "$work/out/runs/$1.csv"; }
for s in 0 1 2 3 4 5; do csv "table_hopper_from_cheetah_udil_s$s" "$((s + 1))"; done
for s in 0 1; do csv "table_hopper_from_cheetah_frozen_s$s" 0; done
csv table_hopper_from_cheetah_frozen_s2 3
# Two parts of the table's runs count; a run outside the table does not.
printf 'table_hopper_from_cheetah_udil_s0\t0\t3600\t0\thost\ntable_hopper_from_cheetah_frozen_s1\t100\t1900\t0\thost\nprobe_s0\t0\t9000\t0\thost\n' \
  > "$work/out/wall_times.tsv"
table=$(cd "$src" && "$python" scripts/walker_table.py --out "$work/out" --steps 20)
grep -qF '| hopper from cheetah (expert 18.34 m) | UDIL | 1.00 / 2.00 / 3.00 / 4.00 / 5.00 / 6.00 | 3.50 +- 0.76 | 19% |  |' <<< "$table" ||
  fail "UDIL's row: $table"
grep -qF '| frozen g | 0.00 / 0.00 / 3.00 / - / - / - | 1.00 +- 1.00 | 5% | +2.50 m, 2.0 s.e.; paired on 3 seeds +1.00 m, 1.7 s.e. |' <<< "$table" ||
  fail "the frozen g's row: $table"
grep -q 'states-only D\|GWIL' <<< "$table" && fail "rows without runs: $table"
grep -qF 'Wall time: 2 of the 9 finished runs have recorded parts in their folder'"'"'s wall_times.tsv: 2 parts, 1.50 run-hours.' <<< "$table" ||
  fail "wall time: $table"
if (cd "$src" && "$python" scripts/walker_table.py --out "$work/out" --steps 20 --check > /dev/null 2>&1); then
  fail "--check passed with runs absent"
fi
# A malformed run CSV is named, not a traceback.
printf 'steps,score\n20,1\n' > "$work/out/runs/table_walker_from_hopper_udil_s0.csv"
if message=$(cd "$src" && "$python" scripts/walker_table.py --out "$work/out" --steps 20 2>&1); then
  fail "a malformed CSV was read"
fi
[[ "$message" == *"table_walker_from_hopper_udil_s0.csv has no env_steps and score_mean columns"* ]] ||
  fail "message for a malformed CSV: $message"
echo "walker table test passed"
