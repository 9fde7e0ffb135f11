#!/usr/bin/env bash
# Runs a manifest (scripts/grid/manifest.sh) on a Slurm cluster: one job array task per run, each
# checkpointed and requeue-safe (task.sbatch), and a job that draws the figures and tables when
# every task has succeeded (figures.sbatch, --dependency=afterok). Prints the two job ids.
#   scripts/grid/slurm/submit.sh MANIFEST OUT [build-dir]
# OUT and the build folder must be on a file system the compute nodes share. Settings from the
# environment: MAX_RUNNING (at most this many tasks at once: --array=0-N%MAX_RUNNING; default no
# limit), SBATCH_ARGS (sbatch options for both jobs, e.g. "--partition=cpu --account=lab"),
# TASK_ARGS (sbatch options for the run tasks only, e.g. "--time=8:00:00 --mem=2G"), CHECKPOINTS
# (the runs' checkpoint folder, OUT/checkpoints), CHECKPOINT_INTERVAL (env steps, 50000).
# Submitting again once the array has ended runs only what is missing: finished runs are skipped
# and interrupted ones continue from their checkpoints (two arrays must not run the same OUT at
# once: their tasks would write the same files). docs/cluster.md has the whole recipe.
set -euo pipefail
usage="usage: submit.sh MANIFEST OUT [build-dir]"
manifest="${1:?$usage}"
out="${2:?$usage}"
build="${3:-build}"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../../.." && pwd)"
command -v sbatch > /dev/null || { echo "submit.sh: sbatch not found (not on a Slurm cluster?)" >&2; exit 1; }
[[ -f "$manifest" ]] || { echo "submit.sh: no manifest $manifest" >&2; exit 1; }
[[ -d "$build" ]] || { echo "submit.sh: no build folder $build" >&2; exit 1; }
[[ -z "${MAX_RUNNING:-}" || "$MAX_RUNNING" =~ ^[1-9][0-9]*$ ]] ||
  { echo "submit.sh: MAX_RUNNING '$MAX_RUNNING' is not a positive number" >&2; exit 1; }
count=$(grep -v '^#' "$manifest" | grep -cv '^[[:space:]]*$' || true)
[[ "$count" -gt 0 ]] || { echo "submit.sh: $manifest has no runs" >&2; exit 1; }
mkdir -p "$out/slurm"
out="$(cd "$out" && pwd)"
build="$(cd "$build" && pwd)"
# The tasks read their line from a copy that stays as it was at submission; another grid in the
# same OUT would give a still pending task of the first one another run.
copy="$out/manifest.txt"
if [[ -f "$copy" ]] && ! cmp -s "$manifest" "$copy"; then
  echo "submit.sh: $copy holds another manifest: give this grid its own OUT" >&2
  exit 1
fi
[[ "$(realpath "$manifest")" == "$(realpath "$copy" 2> /dev/null)" ]] || cp "$manifest" "$copy"
checkpoints="${CHECKPOINTS:-$out/checkpoints}"
mkdir -p "$checkpoints"
checkpoints="$(cd "$checkpoints" && pwd)"

# shellcheck disable=SC2086  # SBATCH_ARGS and TASK_ARGS are lists of options
array=$(sbatch --parsable --array="0-$((count - 1))${MAX_RUNNING:+%$MAX_RUNNING}" \
          --output="$out/slurm/run_%A_%a.out" ${SBATCH_ARGS:-} ${TASK_ARGS:-} \
          "$here/task.sbatch" "$repo" "$copy" "$out" "$build" "$checkpoints" \
          "${CHECKPOINT_INTERVAL:-50000}")
array="${array%%;*}"
# shellcheck disable=SC2086
figures=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
            --output="$out/slurm/figures_%j.out" ${SBATCH_ARGS:-} \
            "$here/figures.sbatch" "$repo" "$out" "$build")
figures="${figures%%;*}"
echo "runs: job array $array, $count tasks (logs in $out/slurm, CSVs in $out/runs)"
echo "figures: job $figures, after every task of $array has succeeded ($out/*.png, $out/*.md)"
