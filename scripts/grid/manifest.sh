#!/usr/bin/env bash
# The experiment grid as a run manifest: one line per run and seed,
#   RUN PROGRAM ARGS...
# RUN is FIGURE_SERIES_sSEED: it names the run's files (OUT/runs/RUN.csv, .log; its checkpoint
# RUN.ckpt), and FIGURE (which may contain _) the PNG and table the run is drawn in
# (OUT/FIGURE.png, .md) as a curve SERIES (which has no _) over its seeds (scripts/grid/figures.sh).
# PROGRAM is relative to the build folder; ARGS are all its options but the output files (--csv,
# --checkpoint), which the runners add. Lines starting with # are comments. The local runner
# (examples/walker/run_experiments.sh, scripts/grid/run_local.sh) and the Slurm runner
# (scripts/grid/slurm/submit.sh) both run a manifest; docs/cluster.md shows how.
#   scripts/grid/manifest.sh > grid.txt
# Settings from the environment; the defaults are the paper's grid at the paper's budget:
#   FIGURES ("pairs ablations sweep sweep-others"): walker figures pairs (every body from every
#     other body's demonstrations, UDIL and GWIL), ablations (hopper <-> cheetah: other embeddings,
#     no time invariance, frozen g, one demonstration, GWIL), ladder (each body from its own
#     demonstrations, g fixed to the embedding's entries), table (docs/results.md's walker table:
#     each pair with the setting tuned for it, 64 wide, and the baselines frozen g, states-only D
#     and GWIL on hopper <-> cheetah; scripts/walker_table.py --out OUT prints it); sweep figures
#     sweep (Longstick <-> Gripper, simplified UDIL and the XIRL-style goal distance),
#     sweep-others (both from the Shortstick and the Mediumstick), sweep-ceiling (TD3 on the
#     arena's own sparse and dense reward, drawn in the sweep figures).
#   SEEDS ("0 1 2 3 4 5"), ONLY (an extended regex: only runs whose name without the seed matches)
#   walker runs: STEPS (1000000), HIDDEN (256; the table's 64), EVAL_INTERVAL (10000),
#     EVAL_EPISODES (5), ARGS (more udil-walker-imitate options for every walker run)
#   sweep runs: SWEEP_STEPS (per learner: Longstick 150000, Gripper 1000000, twice XIRL's as in
#     the paper), SWEEP_HIDDEN (64), SWEEP_EVAL_INTERVAL (10000), SWEEP_EVAL_EPISODES (20),
#     SWEEP_ARGS (more udil-sweep-imitate options for every sweep run)
set -euo pipefail
figures="${FIGURES:-pairs ablations sweep sweep-others}"
seeds="${SEEDS:-0 1 2 3 4 5}"
walker="examples/walker/udil-walker-imitate"
sweep="examples/sweep/udil-sweep-imitate"
walker_options="--steps ${STEPS:-1000000} --hidden ${HIDDEN:-256}"
walker_options+=" --eval-interval ${EVAL_INTERVAL:-10000} --eval-episodes ${EVAL_EPISODES:-5}"
walker_options+="${ARGS:+ $ARGS}"
table_options="${walker_options/--hidden ${HIDDEN:-256}/--hidden ${HIDDEN:-64}}"
sweep_options="--hidden ${SWEEP_HIDDEN:-64}"
sweep_options+=" --eval-interval ${SWEEP_EVAL_INTERVAL:-10000} --eval-episodes ${SWEEP_EVAL_EPISODES:-20}"
sweep_options+="${SWEEP_ARGS:+ $SWEEP_ARGS}"
for seed in $seeds; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "manifest.sh: seed '$seed' is not a number" >&2; exit 1; }
done

sweep_steps() {  # learner -> its env steps
  if [[ -n "${SWEEP_STEPS:-}" ]]; then echo "$SWEEP_STEPS"
  elif [[ "$1" == gripper ]]; then echo 1000000
  else echo 150000; fi
}

# One line per run without its seed: FIGURE SERIES PROGRAM ARGS.
runs() {
  local figure expert learner method pair
  for figure in $figures; do
    case "$figure" in
      pairs)
        for expert in hopper walker cheetah; do
          for learner in hopper walker cheetah; do
            [[ "$expert" == "$learner" ]] && continue
            for method in udil gwil; do
              echo "${learner}_from_${expert} $method $walker --expert $expert --learner $learner --method $method"
            done
          done
        done ;;
      ablations)
        for pair in "cheetah hopper" "hopper cheetah"; do
          read -r expert learner <<< "$pair"
          local to="${learner}_from_${expert}" who="--expert $expert --learner $learner"
          echo "$to udil $walker $who --method udil"
          echo "$to d3 $walker $who --embedding 3"
          echo "$to d6 $walker $who --embedding 6"
          echo "$to dall $walker $who --embedding all"
          echo "$to states $walker $who --method udil-states"
          echo "$to frozen $walker $who --method udil-frozen-g"
          echo "$to one-demo $walker $who --demo-count 1"
          echo "$to gwil $walker $who --method gwil"
        done ;;
      table)
        # D on standardised step differences with its time, g every 5 D steps on standardised
        # inputs from 0.25, then per pair what its tuning seeds chose (docs/results.md).
        local base="--discriminator-input standardized-difference --encoder-every 5"
        base+=" --standardize-encoder-inputs --encoder-initial-weight 0.25 --time-in-embedding"
        local recipe="$base --encoder-range nonnegative"
        local pruned="$base --encoder-range simplex --embedding 1 --encoder-lr 1e-3"
        echo "table_hopper_from_walker udil $walker --expert walker --learner hopper --method udil" \
             "$recipe --embedding 1 --encoder-weight-decay 0.05"
        echo "table_walker_from_hopper udil $walker --expert hopper --learner walker --method udil" \
             "$pruned --encoder-prune-step 20000 --encoder-prune-unit-gain --prune-pool 9"
        local to setting prune who
        for pair in "cheetah hopper" "hopper cheetah"; do
          read -r expert learner <<< "$pair"
          to="table_${learner}_from_${expert}"
          setting="$recipe" prune=""
          [[ "$learner" == cheetah ]] && setting="$pruned" prune=" --encoder-prune-step 20000"
          [[ "$learner" == hopper ]] && prune=" --encoder-prune-step 20000 --prune-pool 9"
          who="$walker --expert $expert --learner $learner"
          echo "$to udil $who --method udil $setting$prune"
          echo "$to states $who --method udil-states $setting$prune"
          # A frozen g has no learned entry to keep, so no prune; GWIL has no g.
          echo "$to frozen $who --method udil-frozen-g $setting"
          echo "$to gwil $who --method gwil $setting"
        done ;;
      ladder)
        for learner in hopper walker cheetah; do
          echo "${learner}_from_${learner} oracle $walker --expert $learner --learner $learner --method udil-oracle"
        done ;;
      sweep|sweep-others|sweep-ceiling)
        local experts=(gripper longstick)
        [[ "$figure" == sweep-others ]] && experts=(shortstick mediumstick)
        local methods=(goal goal-full)
        [[ "$figure" == sweep-ceiling ]] && methods=(reward reward-dense)
        for learner in longstick gripper; do
          for expert in "${experts[@]}"; do
            [[ "$expert" == "$learner" ]] && continue
            for method in "${methods[@]}"; do
              echo "sweep_${learner}_from_${expert} $method $sweep --expert $expert --learner $learner --method $method --steps $(sweep_steps "$learner")"
            done
          done
        done ;;
      *) echo "manifest.sh: unknown figure '$figure' (pairs, ablations, ladder, table, sweep, sweep-others, sweep-ceiling)" >&2
         exit 1 ;;
    esac
  done
}

echo "# udil run manifest: RUN PROGRAM ARGS, RUN = FIGURE_SERIES_sSEED (scripts/grid/manifest.sh)"
echo "# FIGURES=\"$figures\" SEEDS=\"$seeds\"${ONLY:+ ONLY='$ONLY'}"
# Sorted and without duplicates (the pairs and the ablations share two UDIL runs).
runs | LC_ALL=C sort -u | while read -r figure series program args; do
  name="${figure}_${series}"
  [[ "$name" =~ ${ONLY:-.} ]] || continue
  if [[ "$figure" == table_* ]]; then options="$table_options"
  elif [[ "$program" == "$walker" ]]; then options="$walker_options"
  else options="$sweep_options"; fi
  for seed in $seeds; do
    echo "${name}_s${seed} $program $args $options --seed $seed"
  done
done
