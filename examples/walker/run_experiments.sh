#!/usr/bin/env bash
# The paper's walker experiments (section 5.2 and its ablations) on the Box2D walkers: every run of
# udil-walker-imitate a figure needs, one CSV per run and seed, then one PNG and one markdown
# table per figure from udil-curves.
#   examples/walker/run_experiments.sh OUT [build-dir]
# Settings from the environment (defaults: a small grid that shows the pipeline, not the paper's
# budget, which is STEPS=1000000 SEEDS="0 1 2 3 4 5"):
#   STEPS (100000), SEEDS ("0 1 2"), JOBS (parallel runs, 2), HIDDEN (256), EVAL_INTERVAL (10000),
#   EVAL_EPISODES (5), FIGURES ("pairs ablations"; "ladder" adds the diagnostic ladder's oracle
#   runs, each body from its own demonstrations with g fixed to the embedding's entries), ONLY (an
#   extended regex: run only the runs whose name matches, e.g. '^hopper_from_cheetah_(udil|gwil)$';
#   the figures still plot every CSV), ARGS (more udil-walker-imitate options for every run, e.g.
#   "--discriminator-input standardized-difference"; give each setting its own OUT), CHECKPOINTS
#   (a folder for the runs' checkpoints, every CHECKPOINT_INTERVAL env steps (50000); they hold
#   replay buffers, so keep them out of the repository; GWIL runs have none).
# A run whose CSV already has its final row is skipped, and with CHECKPOINTS an interrupted run
# continues from its last checkpoint, so an interrupted grid resumes.
set -euo pipefail
out="${1:?usage: run_experiments.sh OUT [build-dir]}"
build="${2:-build}"
imitate="$build/examples/walker/udil-walker-imitate"
curves="$build/examples/curves/udil-curves"
steps="${STEPS:-100000}"
seeds="${SEEDS:-0 1 2}"
jobs="${JOBS:-2}"
figures="${FIGURES:-pairs ablations}"
for program in "$imitate" "$curves"; do
  [[ -x "$program" ]] || { echo "run_experiments.sh: $program not built" >&2; exit 1; }
done
mkdir -p "$out/runs"

# One line per run: the CSV name and the arguments that differ between runs.
grid() {
  for figure in $figures; do
    case "$figure" in
      pairs)  # the paper's results figure: every body from every other body's demonstrations, UDIL and GWIL
        for expert in hopper walker cheetah; do
          for learner in hopper walker cheetah; do
            [[ "$expert" == "$learner" ]] && continue
            for method in udil gwil; do
              echo "${learner}_from_${expert}_${method} --expert $expert --learner $learner --method $method"
            done
          done
        done ;;
      ablations)  # the paper's ablation figure: hopper <-> cheetah with other embeddings, no time invariance, one demo
        for pair in "cheetah hopper" "hopper cheetah"; do
          set -- $pair
          echo "${2}_from_${1}_udil --expert $1 --learner $2 --method udil"
          echo "${2}_from_${1}_d3 --expert $1 --learner $2 --embedding 3"
          echo "${2}_from_${1}_d6 --expert $1 --learner $2 --embedding 6"
          echo "${2}_from_${1}_dall --expert $1 --learner $2 --embedding all"
          echo "${2}_from_${1}_states --expert $1 --learner $2 --method udil-states"
          echo "${2}_from_${1}_frozen --expert $1 --learner $2 --method udil-frozen-g"
          echo "${2}_from_${1}_one-demo --expert $1 --learner $2 --demo-count 1"
          echo "${2}_from_${1}_gwil --expert $1 --learner $2 --method gwil"
        done ;;
      ladder)  # rung 1: DAC on each body's own demonstrations, g fixed to the embedding's entries
        for body in hopper walker cheetah; do
          echo "${body}_from_${body}_oracle --expert $body --learner $body --method udil-oracle"
        done ;;
      *) echo "run_experiments.sh: unknown figure '$figure' (pairs, ablations, ladder)" >&2; exit 1 ;;
    esac
  done
}

run_one() {  # name seed args...
  local name="$1" seed="$2"; shift 2
  local csv="$out/runs/${name}_s${seed}.csv"
  if [[ -f "$csv" ]] && tail -n 1 "$csv" | grep -q "^${steps},"; then return 0; fi
  local resume=()
  if [[ -n "${CHECKPOINTS:-}" && " $* " != *" gwil "* ]]; then
    mkdir -p "$CHECKPOINTS"
    resume=(--checkpoint "$CHECKPOINTS/${name}_s${seed}.ckpt"
            --checkpoint-interval "${CHECKPOINT_INTERVAL:-50000}")
  fi
  # shellcheck disable=SC2086  # ARGS is a list of options
  "$imitate" "$@" ${ARGS:-} "${resume[@]}" --seed "$seed" --steps "$steps" --hidden "${HIDDEN:-256}" \
    --eval-interval "${EVAL_INTERVAL:-10000}" --eval-episodes "${EVAL_EPISODES:-5}" \
    --csv "$csv" >> "$out/runs/${name}_s${seed}.log" 2>&1 ||
    { echo "run_experiments.sh: $name seed $seed failed, see $out/runs/${name}_s${seed}.log" >&2; return 1; }
  echo "done: $name seed $seed ($(tail -n 1 "$csv"))"
}
export -f run_one
export out steps imitate

grid | sort -u | while read -r name args; do
  [[ "$name" =~ ${ONLY:-.} ]] || continue
  for seed in $seeds; do echo "$name $seed $args"; done
done | xargs -r -P "$jobs" -L 1 bash -c 'run_one "$@"' _

# One figure per learner (the methods and ablations that trained it), each a PNG and a table.
series_of() {  # prefix -> --series arguments for every run name starting with it
  local prefix="$1" name files
  for name in $(cd "$out/runs" && ls "${prefix}"*_s*.csv | sed 's/_s[0-9]*\.csv$//' | sort -u); do
    files=$(ls "$out/runs/${name}"_s*.csv | paste -sd, -)
    printf -- '--series\0%s=%s\0' "${name#"$prefix"}" "$files"
  done
}
for learner in hopper walker cheetah; do
  for expert in hopper walker cheetah; do
    prefix="${learner}_from_${expert}_"
    ls "$out/runs/${prefix}"*_s*.csv > /dev/null 2>&1 || continue
    series_of "$prefix" | xargs -0 "$curves" --title "$learner from $expert's demonstrations" \
      --x-label "learner env steps" --y-label "distance travelled in +x, m" \
      --png "$out/${learner}_from_${expert}.png" --markdown "$out/${learner}_from_${expert}.md"
  done
done
