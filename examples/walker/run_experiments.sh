#!/usr/bin/env bash
# The paper's walker experiments (section 5.2 and its ablations) on the Box2D walkers: every run of
# udil-walker-imitate a figure needs, one CSV per run and seed, then one PNG and one markdown
# table per figure from udil-curves.
#   examples/walker/run_experiments.sh OUT [build-dir]
# Settings from the environment (defaults: a small grid that shows the pipeline, not the paper's
# budget, which is STEPS=1000000 SEEDS="0 1 2 3 4 5"):
#   STEPS (100000), SEEDS ("0 1 2"), JOBS (parallel runs, 2), HIDDEN (256), EVAL_INTERVAL (10000),
#   EVAL_EPISODES (5), FIGURES ("pairs ablations"; "ladder" adds the diagnostic ladder's oracle
#   runs, each body from its own demonstrations with g fixed to the embedding's entries; "table"
#   the table of docs/results.md, every pair with its tuned setting, printed by
#   scripts/walker_table.py --out OUT), ONLY (an
#   extended regex: run only the runs whose name matches, e.g. '^hopper_from_cheetah_(udil|gwil)$';
#   the figures still plot every CSV), ARGS (more udil-walker-imitate options for every run, e.g.
#   "--discriminator-input standardized-difference"; give each setting its own OUT), CHECKPOINTS
#   (a folder for the runs' checkpoints, every CHECKPOINT_INTERVAL env steps (50000); they hold
#   replay buffers, so keep them out of the repository).
# A run whose CSV already has its final row is skipped, and with CHECKPOINTS an interrupted run
# continues from its last checkpoint, so an interrupted grid resumes.
# The grid is the walker part of scripts/grid/manifest.sh's, written to OUT/manifest.txt and run
# by scripts/grid/run_local.sh; scripts/grid/slurm/submit.sh runs the same manifest on a cluster
# (docs/cluster.md).
set -euo pipefail
out="${1:?usage: run_experiments.sh OUT [build-dir]}"
build="${2:-build}"
grid="$(cd "$(dirname "$0")/../../scripts/grid" && pwd)"
for program in "$build/examples/walker/udil-walker-imitate" "$build/examples/curves/udil-curves"; do
  [[ -x "$program" ]] || { echo "run_experiments.sh: $program not built" >&2; exit 1; }
done
mkdir -p "$out"
FIGURES="${FIGURES:-pairs ablations}" SEEDS="${SEEDS:-0 1 2}" STEPS="${STEPS:-100000}" \
  "$grid/manifest.sh" > "$out/manifest.txt"
"$grid/run_local.sh" "$out/manifest.txt" "$out" "$build"
