#!/usr/bin/env bash
# One task of the grid's job array: run SLURM_ARRAY_TASK_ID of the manifest, by
# scripts/grid/run_task.sh, checkpointed. Submitted by scripts/grid/slurm/submit.sh:
#   sbatch --array=0-N task.sbatch REPO MANIFEST OUT BUILD CHECKPOINTS CHECKPOINT_INTERVAL
# Requeue-safe: a task that is requeued (preempted, `scontrol requeue`, a failed node) starts again
# and continues its run from the last checkpoint; a finished run is not run again. Near the time
# limit (--signal below: USR1 300 s before it) the task requeues itself, so runs longer than the
# partition's limit go on in the next allocation.
#SBATCH --job-name=udil-grid
#SBATCH --requeue
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@300
set -euo pipefail
[[ $# -eq 6 ]] || { echo "task.sbatch: usage: REPO MANIFEST OUT BUILD CHECKPOINTS CHECKPOINT_INTERVAL" >&2; exit 1; }
[[ -n "${SLURM_ARRAY_TASK_ID:-}" ]] || { echo "task.sbatch: not an array task (sbatch --array)" >&2; exit 1; }
repo="$1" manifest="$2" out="$3" build="$4"
export CHECKPOINTS="$5" CHECKPOINT_INTERVAL="$6"
task="${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
echo "== task $task (job $SLURM_JOB_ID, restart ${SLURM_RESTART_COUNT:-0}) on $(hostname) at $(date -u +%FT%TZ)"

# The requeue stops every process of the task (the run is killed between checkpoints, which are
# written atomically) and puts the task back in the queue.
requeued=""
trap 'requeued=1; echo "== time limit near: requeueing $task"; scontrol requeue "$task"' USR1
"$repo/scripts/grid/run_task.sh" "$manifest" "$SLURM_ARRAY_TASK_ID" "$out" "$build" &
run=$!
while true; do
  status=0
  wait "$run" || status=$?
  # The trap interrupts wait while the run goes on; wait again until Slurm stops it.
  [[ -n "$requeued" ]] && kill -0 "$run" 2>/dev/null && continue
  break
done
exit "$status"
