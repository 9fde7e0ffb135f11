#!/usr/bin/env bash
# A grid's wall time: scripts/grid/run_task.sh records each part of a run in OUT/wall_times.tsv,
# a failed part too, and scripts/grid/wall_time.sh sums them; a malformed line is refused.
#   tests/grid/wall_time_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src="${1:?}" build="${2:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > "$work/manifest.txt" <<MANIFEST
# two tiny runs, the second with an option the program refuses
sweep_longstick_from_gripper_reward_s0 examples/sweep/udil-sweep-imitate --method reward --steps 300 --eval-interval 300 --eval-episodes 1 --hidden 16 --seed 0
sweep_longstick_from_gripper_bad_s0 examples/sweep/udil-sweep-imitate --method reward --steps 300 --hidden 0 --seed 0
MANIFEST
"$src/scripts/grid/run_task.sh" "$work/manifest.txt" 0 "$work/out" "$build" > /dev/null ||
  fail "the first run failed"
"$src/scripts/grid/run_task.sh" "$work/manifest.txt" 1 "$work/out" "$build" > /dev/null 2>&1 &&
  fail "the second run did not fail"
tsv="$work/out/wall_times.tsv"
[[ $(wc -l < "$tsv") -eq 2 ]] || fail "expected two parts in $tsv, found: $(cat "$tsv")"
awk -F'\t' 'NR == 1 && ($1 != "sweep_longstick_from_gripper_reward_s0" || $4 != 0) { exit 1 }
            NR == 2 && ($1 != "sweep_longstick_from_gripper_bad_s0" || $4 == 0) { exit 1 }
            $3 < $2 { exit 1 }' "$tsv" || fail "unexpected parts: $(cat "$tsv")"
# A finished run is skipped: no part.
"$src/scripts/grid/run_task.sh" "$work/manifest.txt" 0 "$work/out" "$build" > /dev/null
[[ $(wc -l < "$tsv") -eq 2 ]] || fail "a skipped run added a part"
printf '# where the times come from\na\t100\t3700\t0\thost\nb\t200\t7400\t0\thost\na\t7400\t9100\t0\thost\n' > "$work/known.tsv"
summary=$("$src/scripts/grid/wall_time.sh" "$work/known.tsv")
[[ "$summary" == "2 runs in 3 parts: 3.47 run-hours, first start to last end 2.50 hours" ]] ||
  fail "summary of known parts: $summary"
per_run=$("$src/scripts/grid/wall_time.sh" --per-run "$work/known.tsv")
[[ "$per_run" == $'a: 2 parts, 88 min\nb: 1 part, 120 min\n'"$summary" ]] || fail "per run: $per_run"
"$src/scripts/grid/wall_time.sh" "$tsv" | grep -q '^2 runs in 2 parts: ' || fail "summary of the runs"
printf 'a\t100\n' > "$work/bad.tsv"
if message=$("$src/scripts/grid/wall_time.sh" "$work/bad.tsv" 2>&1); then fail "a malformed line was summed"; fi
[[ "$message" == *"bad.tsv line 1 is not RUN, start, end, status, host"* ]] || fail "message: $message"
echo "wall time test passed"
