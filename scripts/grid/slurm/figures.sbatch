#!/usr/bin/env bash
# The grid's figures and tables (scripts/grid/figures.sh), once every run has succeeded: submitted
# by scripts/grid/slurm/submit.sh with --dependency=afterok on the run array.
#   sbatch figures.sbatch REPO OUT BUILD
#SBATCH --job-name=udil-figures
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
[[ $# -eq 3 ]] || { echo "figures.sbatch: usage: REPO OUT BUILD" >&2; exit 1; }
exec "$1/scripts/grid/figures.sh" "$2" "$3"
