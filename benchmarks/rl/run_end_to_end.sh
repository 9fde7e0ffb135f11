#!/usr/bin/env bash
# End-to-end training throughput (issue 14; docs/benchmarks-rl.md). For each learner of
# benchmarks/rl/end_to_end at 64 and 256 wide: one run alone, then two copies side by side (same
# binary, seeds 0 and 1, started together), then td3_update on the learner's shapes, all in this
# one run. Prints a markdown table: env steps per CPU and per wall second alone; per CPU and per
# wall second of each run side by side, and their mean wall rate over the alone one (a CPU rate
# that drops too points at shared caches or cores rather than at a third process taking a core);
# the share of the two timed regions during which both ran; the CPU time per env step inside the
# environment and outside it; td3_update's updates per CPU second; the rate predicted from the two,
# 1 / (update time + env step time), and the alone CPU rate over it. Runs as users run them: no
# BLAS thread variables are set (the build links single-threaded OpenBLAS).
# Usage: [LEARNERS="..."] [WIDTHS="..."] run_end_to_end.sh BUILD_DIR [STEPS [native]]
#   STEPS: timed env steps per run (default 5000, about 5-10 minutes in all on 2 free cores);
#   native: end_to_end_native and td3_update_native; LEARNERS, WIDTHS: subsets (default: all
#   four learners, 64 and 256).
set -euo pipefail
usage="usage: run_end_to_end.sh BUILD_DIR [STEPS [native]]"
build=${1:?$usage}
steps=${2:-5000}
suffix=""
case "${3:-}" in
  "") ;;
  native) suffix=_native ;;
  *) echo "$usage" >&2; exit 1 ;;
esac
e2e="$build/benchmarks/rl/end_to_end$suffix"
update="$build/benchmarks/rl/td3_update$suffix"
for p in "$e2e" "$update"; do
  [[ -x "$p" ]] || { echo "run_end_to_end.sh: $p not built" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

value() { awk -v key="$1" '$1 == key { $1 = ""; sub(/^ /, ""); print; found = 1 } END { exit !found }' "$2"; }
calc() { awk "BEGIN { printf \"$1\", $2 }"; }

# td3_update's updates per CPU second for one argument list, measured once per script run (into
# $rate; no command substitution, which would run it in a subshell and lose the cache).
declare -A rates
update_rate() {
  local args="$*" n=2000
  if [[ -z "${rates[$args]:-}" ]]; then
    [[ " $args " == *" --hidden 64 "* ]] || n=200
    # shellcheck disable=SC2086
    rates[$args]=$("$update" $args --updates "$n" | awk '$1 == "updates_per_second" { print $2 }')
  fi
  rate=${rates[$args]}
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "programs: $e2e, $update; OpenBLAS: $(ldd "$e2e" | awk '/openblas/ { print $3 }')"
echo "timed env steps per run: $steps (after each learner's untimed warm-up); evaluation off"
echo
echo "| learner | width | alone steps/CPU s | alone steps/wall s | side by side steps/CPU s (each) | side by side steps/wall s (each) | side by side / alone (wall) | overlap | env us/step | outside env us/step | td3_update updates/s | predicted steps/s | alone CPU / predicted |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for learner in ${LEARNERS:-td3-walker dac-walker dac-sweep goal-sweep}; do
  for width in ${WIDTHS:-64 256}; do
    run=(--learner "$learner" --hidden "$width" --steps "$steps")
    "$e2e" "${run[@]}" --seed 0 > "$tmp/alone"
    "$e2e" "${run[@]}" --seed 0 > "$tmp/a" &
    a=$!
    "$e2e" "${run[@]}" --seed 1 > "$tmp/b" &
    b=$!
    wait "$a"
    wait "$b"
    cpu=$(value env_steps_per_cpu_second "$tmp/alone")
    wall=$(value env_steps_per_wall_second "$tmp/alone")
    cpu_a=$(value env_steps_per_cpu_second "$tmp/a")
    cpu_b=$(value env_steps_per_cpu_second "$tmp/b")
    wall_a=$(value env_steps_per_wall_second "$tmp/a")
    wall_b=$(value env_steps_per_wall_second "$tmp/b")
    env_us=$(value env_cpu_us_per_step "$tmp/alone")
    outside_us=$(calc "%.1f" "$(value outside_env_cpu_us_per_step "$tmp/alone")")
    # The share of the two timed regions' union during which both ran.
    overlap=$(awk -v s1="$(value timed_start_unix "$tmp/a")" -v e1="$(value timed_end_unix "$tmp/a")" \
                  -v s2="$(value timed_start_unix "$tmp/b")" -v e2="$(value timed_end_unix "$tmp/b")" \
      'BEGIN { both = (e1 < e2 ? e1 : e2) - (s1 > s2 ? s1 : s2); all = (e1 > e2 ? e1 : e2) - (s1 < s2 ? s1 : s2);
               printf "%.0f%%", 100 * (both > 0 ? both : 0) / all }')
    # The update the learner does per env step. The DAC learners keep DAC's 256-wide D at every
    # width, while td3_update --mode dac sizes D like TD3; at other widths the update time is
    # composed: TD3 at this width plus (DAC - TD3) at D's width, all with the learner's shapes.
    args=$(value td3_update_args "$tmp/alone")
    d_hidden=$(value discriminator_hidden "$tmp/alone")
    if [[ "$args" == *"--mode dac"* && "$d_hidden" != "$width" ]]; then
      update_rate "${args/--mode dac/--mode td3}"
      td3_here=$rate
      at_d="${args/--hidden $width/--hidden $d_hidden}"
      update_rate "$at_d"
      dac_d=$rate
      update_rate "${at_d/--mode dac/--mode td3}"
      rate=$(calc "%.1f" "1 / (1 / $td3_here + 1 / $dac_d - 1 / $rate)")
      note="*"
      composed=1
    else
      update_rate "$args"
      note=""
    fi
    predicted=$(calc "%.1f" "1 / (1 / $rate + $env_us * 1e-6)")
    echo "| $learner | $width | $cpu | $wall | $cpu_a, $cpu_b | $wall_a, $wall_b | $(calc "%.2f" "($wall_a + $wall_b) / 2 / $wall") | $overlap | $(calc "%.1f" "$env_us") | $outside_us | $rate$note | $predicted | $(calc "%.2f" "$cpu / $predicted") |"
  done
done
echo
[[ -z "${composed:-}" ]] || echo "(*: the DAC update with the learner's own D width, composed as td3(width) + dac(D width) - td3(D width).)"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg); $SECONDS s in all"
