#!/usr/bin/env bash
# The wall time of a grid from the parts its runs took (OUT/wall_times.tsv, written by
# scripts/grid/run_task.sh: RUN, start, end, exit status, host per part):
#   scripts/grid/wall_time.sh [--per-run] WALL_TIMES.TSV...
# prints (after each run's parts and minutes, with --per-run) the runs and parts counted, the sum of the parts' hours (what the grid costs on one
# lane) and the span from the first start to the last end (what it took side by side, including
# any time between sessions when it ran in several). Lines starting with # are comments (e.g. where
# the times come from).
set -euo pipefail
per_run=0
[[ "${1:-}" == --per-run ]] && { per_run=1; shift; }
[[ $# -gt 0 ]] || { echo "usage: wall_time.sh [--per-run] WALL_TIMES.TSV..." >&2; exit 1; }
for f in "$@"; do [[ -f "$f" ]] || { echo "wall_time.sh: no file $f" >&2; exit 1; }; done
awk -F'\t' -v per_run="$per_run" '
  /^#/ { next }
  NF < 4 || $2 !~ /^[0-9]+$/ || $3 !~ /^[0-9]+$/ || $3 < $2 {
    printf "wall_time.sh: %s line %d is not RUN, start, end, status, host\n", FILENAME, FNR > "/dev/stderr"
    bad = 1; exit 1
  }
  {
    runs[$1] += $3 - $2; run_parts[$1]++; parts++; sum += $3 - $2
    if (first == "" || $2 < first) first = $2
    if ($3 > last) last = $3
  }
  END {
    if (bad) exit 1
    if (per_run) {
      for (r in runs)
        printf "%s: %d part%s, %.0f min\n", r, run_parts[r], (run_parts[r] > 1 ? "s" : ""),
               runs[r] / 60 | "sort"
      close("sort")
    }
    printf "%d runs in %d parts: %.2f run-hours, first start to last end %.2f hours\n",
           length(runs), parts, sum / 3600, (last - first) / 3600
  }' "$@"
