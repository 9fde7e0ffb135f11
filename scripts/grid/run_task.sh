#!/usr/bin/env bash
# Runs one run of a manifest (scripts/grid/manifest.sh): the INDEX-th run line, counted from 0.
#   scripts/grid/run_task.sh MANIFEST INDEX OUT [build-dir]
# Writes OUT/runs/RUN.csv, appends the program's output to OUT/runs/RUN.log and a line to
# OUT/wall_times.tsv when the program ends (RUN, start and end in Unix seconds, exit status, host).
# A run whose CSV already has its final row (at --steps env steps) is skipped; with CHECKPOINTS (a
# folder) the run saves RUN.ckpt there every CHECKPOINT_INTERVAL env steps (50000) and continues
# from it when started again, so a killed or requeued run resumes where its checkpoint left it,
# with the CSV an uninterrupted run writes. Exits non-zero if the run fails or ends without its
# final row.
set -euo pipefail
manifest="${1:?usage: run_task.sh MANIFEST INDEX OUT [build-dir]}"
index="${2:?usage: run_task.sh MANIFEST INDEX OUT [build-dir]}"
out="${3:?usage: run_task.sh MANIFEST INDEX OUT [build-dir]}"
build="${4:-build}"
[[ -f "$manifest" ]] || { echo "run_task.sh: no manifest $manifest" >&2; exit 1; }
[[ "$index" =~ ^[0-9]+$ ]] || { echo "run_task.sh: INDEX '$index' is not a number" >&2; exit 1; }
line=$(grep -v '^#' "$manifest" | grep -v '^[[:space:]]*$' | sed -n "$((index + 1))p")
[[ -n "$line" ]] || { echo "run_task.sh: $manifest has no run $index" >&2; exit 1; }
read -r run program args <<< "$line"
[[ -x "$build/$program" ]] || { echo "run_task.sh: $build/$program not built" >&2; exit 1; }
# The final row's env steps: the value of --steps.
steps=$(sed -n 's/.*--steps \([0-9][0-9]*\).*/\1/p' <<< " $args ")
[[ -n "$steps" ]] || { echo "run_task.sh: run $run has no --steps" >&2; exit 1; }

mkdir -p "$out/runs"
csv="$out/runs/$run.csv"
log="$out/runs/$run.log"
# Complete: the last row is at --steps or beyond (learners that train whole episodes may overrun).
complete() {
  [[ -f "$csv" ]] || return 1
  local last
  last=$(tail -n 1 "$csv" | cut -d, -f1)
  [[ "$last" =~ ^[0-9]+$ ]] && (( last >= steps ))
}
if complete; then echo "complete: $run"; exit 0; fi
resume=()
if [[ -n "${CHECKPOINTS:-}" ]]; then
  mkdir -p "$CHECKPOINTS"
  resume=(--checkpoint "$CHECKPOINTS/$run.ckpt" --checkpoint-interval "${CHECKPOINT_INTERVAL:-50000}")
fi
# One BLAS thread per run: parallelism comes from running runs side by side.
export OPENBLAS_NUM_THREADS=1
start=$(date -u +%s)
echo "== $(date -u -d "@$start" +%FT%TZ) $run on $(hostname)" >> "$log"
rc=0
# shellcheck disable=SC2086  # the manifest's arguments are a list of options
"$build/$program" $args "${resume[@]}" --csv "$csv" >> "$log" 2>&1 || rc=$?
# Every part that ends, finished or not, for the grid's wall time (scripts/grid/wall_time.sh);
# one short line per append, so runs side by side do not interleave.
printf '%s\t%s\t%s\t%s\t%s\n' "$run" "$start" "$(date -u +%s)" "$rc" "$(hostname)" \
  >> "$out/wall_times.tsv"
[[ "$rc" -eq 0 ]] || { echo "run_task.sh: $run failed, see $log" >&2; exit 1; }
complete || { echo "run_task.sh: $run ended without its final row ($steps env steps), see $log" >&2; exit 1; }
echo "done: $run ($(tail -n 1 "$csv"))"
