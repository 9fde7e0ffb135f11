#!/usr/bin/env bash
# Runs a manifest's runs (scripts/grid/manifest.sh) on this machine, JOBS at a time, then draws
# the figures (scripts/grid/figures.sh).
#   scripts/grid/run_local.sh MANIFEST OUT [build-dir]
# Settings from the environment: JOBS (parallel runs, 2), CHECKPOINTS and CHECKPOINT_INTERVAL (as
# in scripts/grid/run_task.sh: a folder for the runs' checkpoints, which hold replay buffers, so
# keep it out of the repository). Finished runs are skipped and, with CHECKPOINTS, interrupted
# ones continue, so running the same command again resumes the grid.
set -euo pipefail
manifest="${1:?usage: run_local.sh MANIFEST OUT [build-dir]}"
out="${2:?usage: run_local.sh MANIFEST OUT [build-dir]}"
build="${3:-build}"
here="$(cd "$(dirname "$0")" && pwd)"
[[ -f "$manifest" ]] || { echo "run_local.sh: no manifest $manifest" >&2; exit 1; }
count=$(grep -v '^#' "$manifest" | grep -cv '^[[:space:]]*$' || true)
[[ "$count" -gt 0 ]] || { echo "run_local.sh: $manifest has no runs" >&2; exit 1; }
mkdir -p "$out/runs"
seq 0 $((count - 1)) |
  xargs -r -P "${JOBS:-2}" -I{} "$here/run_task.sh" "$manifest" {} "$out" "$build"
"$here/figures.sh" "$out" "$build"
