#!/usr/bin/env bash
# Regenerates the figures and final-point tables of docs/results.md from the committed run CSVs
# (docs/runs/) with udil-curves: one PNG in docs/figures/ and one markdown table in docs/tables/
# per experiment, and the walker table (scripts/walker_table.py, a python3 with numpy), also
# copied into docs/results.md between its marker lines.
# Usage: scripts/results.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
curves="${1:-build}/examples/curves/udil-curves"
[[ -x "$curves" ]] || { echo "results.sh: $curves not built" >&2; exit 1; }
mkdir -p docs/figures docs/tables

# figure NAME TITLE Y-LABEL SERIES... (each SERIES is LABEL=glob of CSVs, one per seed); with
# UP_TO=N in the environment, every run's evaluations after N env steps are left out.
figure() {
  local name="$1" title="$2" ylabel="$3"; shift 3
  local args=() spec label files
  for spec in "$@"; do
    label="${spec%%=*}"
    # One or more globs after '=': files in the globs' order, each glob's sorted.
    files=$(for glob in ${spec#*=}; do ls $glob; done | paste -sd, -)
    args+=(--series "$label=$files")
  done
  "$curves" "${args[@]}" ${UP_TO:+--up-to "$UP_TO"} --title "$title" --x-label "learner env steps" --y-label "$ylabel" \
    --png "docs/figures/$name.png" --markdown "docs/tables/$name.md" > /dev/null
  echo "docs/figures/$name.png, docs/tables/$name.md"
}

distance="distance travelled in +x, m"
figure walker_hopper_from_cheetah_150k "hopper from cheetah's demonstrations" "$distance" \
  "udil=docs/runs/walker_150k/hopper_from_cheetah_udil_s*.csv" \
  "frozen=docs/runs/walker_150k/hopper_from_cheetah_frozen_s*.csv"
figure walker_cheetah_from_hopper_150k "cheetah from hopper's demonstrations" "$distance" \
  "udil=docs/runs/walker_150k/cheetah_from_hopper_udil_s*.csv" \
  "frozen=docs/runs/walker_150k/cheetah_from_hopper_frozen_s*.csv"
for body in hopper walker cheetah; do
  ls docs/runs/ladder_rung1/${body}_from_${body}_oracle_s[0-9]*.csv > /dev/null 2>&1 || continue
  series=("oracle g, standardized-difference D=docs/runs/ladder_rung1/${body}_from_${body}_oracle_s[0-9]*.csv")
  ls docs/runs/ladder_rung1/${body}_from_${body}_oracle_stacked_s[0-9]*.csv > /dev/null 2>&1 &&
    series+=("oracle g, stacked D (DAC)=docs/runs/ladder_rung1/${body}_from_${body}_oracle_stacked_s[0-9]*.csv")
  ls docs/runs/ladder_rung1/${body}_from_${body}_oracle_256_s[0-9]*.csv > /dev/null 2>&1 &&
    series+=("oracle g, standardized-difference D, 256 wide=docs/runs/ladder_rung1/${body}_from_${body}_oracle_256_s[0-9]*.csv")
  figure "ladder_rung1_$body" "rung 1: $body from its own demonstrations" "$distance" "${series[@]}"
done
figure rung3_hopper_from_cheetah_150k "rung 3: hopper from cheetah, learned g" "$distance" \
  "standardized-difference D=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_s[0-9]*.csv" \
  "same, non-saturating g=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_ns_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_150k_bound "rung 3: hopper from cheetah, g's bound and D's input" "$distance" \
  "stacked D (the paper), bound 5=docs/runs/rung3_150k/hopper_from_cheetah_udil_paper_s[0-9]*.csv" \
  "standardized-difference D, bound 50=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_bound50_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_150k_g "rung 3: hopper from cheetah, g's range, steps and inputs" "$distance" \
  "symmetric g=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_s[0-9]*.csv" \
  "nonnegative g=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_s[0-9]*.csv" \
  "nonnegative g, every 10=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_s[0-9]*.csv" \
  "same, standardised g inputs=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_stdg_s[0-9]*.csv"
figure sweep_ceiling_longstick "Longstick from Gripper: the true-reward ceiling and the goal rewards" "score (fraction of blocks in the zone)" \
  "sparse reward=docs/runs/sweep_ceiling/longstick_from_gripper_reward_s[0-9]*.csv" \
  "dense reward=docs/runs/sweep_ceiling/longstick_from_gripper_reward-dense_s[0-9]*.csv" \
  "goal distance in f=docs/runs/sweep_ceiling/longstick_from_gripper_goal_s[0-9]*.csv" \
  "goal distance, full state=docs/runs/sweep_ceiling/longstick_from_gripper_goal-full_s[0-9]*.csv"
figure rung3_150k_embedding_and_reverse "rung 3 with g on standardised states: 1-d embedding, and the reverse pair" "$distance" \
  "hopper from cheetah, (torso_x, fthigh_angle)=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_stdg_s[0-9]*.csv" \
  "hopper from cheetah, torso_x only=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_stdg_e1_s[0-9]*.csv" \
  "cheetah from hopper=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every10_stdg_s[0-9]*.csv"
figure sweep_goal_weighting_longstick "Longstick from Gripper: goal distance in f, XIRL's and spread-weighted" "score (fraction of blocks in the zone)" \
  "goal distance in f (XIRL's)=docs/runs/sweep_ceiling/longstick_from_gripper_goal_s[0-9]*.csv" \
  "goal distance in f, final-spread weighting=docs/runs/sweep_spread/longstick_from_gripper_goal_spread_s[0-9]*.csv" \
  "sparse reward (ceiling)=docs/runs/sweep_ceiling/longstick_from_gripper_reward_s[0-9]*.csv"
figure sweep_goal_median_longstick "Longstick from Gripper: the goal at the median of the final states" "score (fraction of blocks in the zone)" \
  "mean goal (XIRL's)=docs/runs/sweep_ceiling/longstick_from_gripper_goal_s[0-9]*.csv" \
  "median goal=docs/runs/sweep_median/longstick_from_gripper_goal_median_s[0-9]*.csv" \
  "mean goal, final-spread weighting=docs/runs/sweep_spread/longstick_from_gripper_goal_spread_s[0-9]*.csv" \
  "median goal, final-spread weighting=docs/runs/sweep_median/longstick_from_gripper_goal_median_spread_s[0-9]*.csv" \
  "full state, median goal, final-spread weighting=docs/runs/sweep_median/longstick_from_gripper_goal-full_median_spread_s[0-9]*.csv" \
  "sparse reward (ceiling)=docs/runs/sweep_ceiling/longstick_from_gripper_reward_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_150k_init "rung 3: hopper from cheetah, D on the step alone, g starting small" "$distance" \
  "nonnegative g, every 10, standardised g inputs=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_stdg_s[0-9]*.csv" \
  "same, D on the step alone=docs/runs/rung3_150k/hopper_from_cheetah_udil_stdchange_nonneg_every10_stdg_s[0-9]*.csv" \
  "same D as first, g's weights start at 0.25=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every10_stdg_init025_s[0-9]*.csv" \
  "g's weights start at 0.25, every 5=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_s[0-9]*.csv"
figure sweep_final_longstick_from_gripper "Longstick from Gripper, seeds 0-5" "score (fraction of blocks in the zone)" \
  "simplified UDIL (median goal, final-spread weighting)=docs/runs/sweep_final/longstick_from_gripper_goal_median_spread_s[0-9]*.csv" \
  "XIRL-style full-state baseline=docs/runs/sweep_final/longstick_from_gripper_goal-full_s[0-9]*.csv" \
  "sparse reward (ceiling)=docs/runs/sweep_final/longstick_from_gripper_reward_s[0-9]*.csv" \
  "simplified UDIL, discount 0.95=docs/runs/sweep_final/longstick_from_gripper_goal_median_spread_discount0.95_s[0-9]*.csv" \
  "XIRL-style baseline, discount 0.95=docs/runs/sweep_final/longstick_from_gripper_goal-full_discount0.95_s[0-9]*.csv" \
  "sparse reward (ceiling), discount 0.95=docs/runs/sweep_final/longstick_from_gripper_reward_discount0.95_s[0-9]*.csv" \
  "adversarial UDIL, learned g (the toy's D and g)=docs/runs/sweep_final/longstick_from_gripper_udil_toyd_s[0-9]*.csv" \
  "adversarial UDIL, oracle g (the Longstick's block entries)=docs/runs/sweep_final/longstick_from_gripper_udil-oracle_toyd_s[0-9]*.csv" \
  "adversarial UDIL, g a learned scale per entry (--encoder-support counterpart)=docs/runs/sweep_final/longstick_from_gripper_udil_toyd_counterpart_s[0-9]*.csv"
figure sweep_discount_longstick "Longstick from Gripper, simplified UDIL, the policy learner's discount, seeds 103-108" \
  "score (fraction of blocks in the zone)" \
  "discount 0.99 (DAC)=docs/runs/sweep_discount/longstick_from_gripper_goal_median_spread_s[0-9]*.csv" \
  "discount 0.95=docs/runs/sweep_discount/longstick_from_gripper_goal_median_spread_discount0.95_s[0-9]*.csv"
# The appendix pairs: each learner from the two other sticks' demonstrations.
for pair in "longstick|150k, seeds 0-5" "gripper|500k, seeds 0-2"; do
  learner="${pair%%|*}"
  series=()
  for expert in shortstick mediumstick; do
    run="docs/runs/sweep_appendix/${learner}_from_${expert}"
    series+=("from ${expert^}: simplified UDIL (median goal, final-spread weighting)=${run}_goal_median_spread_s[0-9]*.csv"
             "from ${expert^}: XIRL-style full-state baseline=${run}_goal-full_s[0-9]*.csv")
  done
  figure "sweep_appendix_$learner" "${learner^} from Shortstick and Mediumstick, ${pair#*|}" \
    "score (fraction of blocks in the zone)" "${series[@]}"
done
figure sweep_gripper_ceiling "Gripper on its own dense reward: TD3 and SAC, 64 and 256 wide" "score (fraction of blocks in the zone)" \
  "TD3 (DAC's settings)=docs/runs/sweep_gripper_ceiling/gripper_reward-dense_td3_s[0-9]*.csv" \
  "SAC (batch 256, Adam 3e-4)=docs/runs/sweep_gripper_ceiling/gripper_reward-dense_sac_s[0-9]*.csv" \
  "SAC, 256 wide=docs/runs/sweep_gripper_ceiling/gripper_reward-dense_sac256_s[0-9]*.csv"
n=docs/runs/sweep_narrow_bodies
figure sweep_narrow_bodies "100-step bodies, own dense reward, TD3 64 wide, discount 0.99 / 0.95" \
  "score (fraction of blocks in the zone)" \
  "Shortstick, 0.99 (DAC)=$n/shortstick_reward-dense_td3_s[0-9]*.csv" \
  "Shortstick, 0.95=$n/shortstick_reward-dense_td3_discount0.95_s[0-9]*.csv" \
  "Gripper, 0.99 (DAC)=docs/runs/sweep_gripper_ceiling/gripper_reward-dense_td3_s[0-9]*.csv" \
  "Gripper, 0.95=$n/gripper_reward-dense_td3_discount0.95_s[0-9]*.csv" \
  "Gripper, 0.95, to 1M=$n/gripper_reward-dense_td3_discount0.95_1m_s[0-9]*.csv" \
  "Mediumstick, 0.99 (DAC)=$n/mediumstick_reward-dense_td3_s[0-9]*.csv" \
  "Longstick, 0.99 (DAC)=$n/longstick_reward-dense_td3_s[0-9]*.csv"
for group in "settings|actor-lr-constant noise0.3 noise0.05 batch256 256wide 1m" "discount|discount0.98 discount0.95 discount0.9 discount0.8"; do
  series=("none (DAC's TD3)=$n/shortstick_reward-dense_td3_s100.csv")
  for change in ${group#*|}; do series+=("$change=$n/shortstick_reward-dense_td3_${change}_s100.csv"); done
  [[ ${group%%|*} == settings ]] &&
    series+=("SAC=$n/shortstick_reward-dense_sac_s100.csv" "SAC, 256 wide=$n/shortstick_reward-dense_sac_256wide_s100.csv"
             "sparse reward=$n/shortstick_reward_td3_s100.csv")
  figure "sweep_shortstick_${group%%|*}" "Shortstick on its own dense reward, one change each (${group%%|*}), seed 100" \
    "score (fraction of blocks in the zone)" "${series[@]}"
done
figure rung3_cheetah_from_hopper_150k "rung 3: cheetah from hopper, g's inputs" "$distance" \
  "standardised g inputs, every 10=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every10_stdg_s[0-9]*.csv" \
  "raw g inputs, g from 0.25, every 5=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every5_rawg_init025_s[0-9]*.csv" \
  "standardised g inputs, g from 0.25, every 5, embedding 2=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_d2_s[0-9]*.csv" \
  "standardised g inputs, g from 0.25, every 5, logit bound 5=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_lb5_s[0-9]*.csv" \
  "uncentred g inputs, g from 0.25, every 5=docs/runs/rung3_150k/cheetah_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_unc_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_150k_logits "rung 3: hopper from cheetah, g's logit bound and uncentred inputs" "$distance" \
  "g from 0.25, every 5 (session 6)=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_s[0-9]*.csv" \
  "same, logit bound 5=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_lb5_s[0-9]*.csv" \
  "same as first, uncentred g inputs=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_unc_s[0-9]*.csv"
figure walker_1m_hopper_from_cheetah "hopper from cheetah, 1M env steps, seeds 0-5" "$distance" \
  "UDIL (standardized-difference D, nonnegative g from 0.25, every 5, standardised g inputs, 64 wide)=docs/runs/walker_1m/hopper_from_cheetah_udil_s[0-9]*.csv"
figure ladder_rung2_hopper_from_cheetah "rung 2: hopper from cheetah, oracle g (torso_x) against the learned g" "$distance" \
  "oracle g (torso_x), standardized-difference D=docs/runs/ladder_rung2/hopper_from_cheetah_oracle_s[0-9]*.csv" \
  "learned g (the recipe: nonnegative from 0.25, every 5, standardised inputs)=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_s[0-9]*.csv"
figure ladder_rung2_cheetah_from_hopper "rung 2: cheetah from hopper, oracle g (torso_x)" "$distance" \
  "oracle g (torso_x), standardized-difference D=docs/runs/ladder_rung2/cheetah_from_hopper_oracle_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_150k_session8 "rung 3: hopper from cheetah, what g fits and what D sees" "$distance" \
  "the recipe=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_s[0-9]*.csv" \
  "g through the change only=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_fitchange_s[0-9]*.csv" \
  "step-scaled g inputs=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_stepscale_s[0-9]*.csv" \
  "D sees the time=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv" \
  "g every D step=docs/runs/rung3_150k/hopper_from_cheetah_udil_stddiff_nonneg_every1_stdg_init025_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_time_1m "rung 3: hopper from cheetah, D sees the time, 1M env steps (tuning seeds 100-102)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s10[0-2].csv"
figure rung3_hopper_from_cheetah_encoder_start_1m "rung 3: hopper from cheetah, g waits 100k env steps, 1M (tuning seeds)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv" \
  "same, g waits 100k env steps=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_encstart100k_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_decorrelation_1m "rung 3: hopper from cheetah, a price on g's output correlation, 1M (tuning seeds)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv" \
  "same + decorrelation 1=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_dec1_s[0-9]*.csv" \
  "same + decorrelation 1, g every D step=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every1_stdg_init025_time_dec1_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_uncentred_1m "rung 3: hopper from cheetah, uncentred g inputs, 1M (tuning seeds)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s10[01].csv" \
  "same, uncentred g inputs=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_uncentred_s[0-9]*.csv"
figure rung3_cheetah_from_hopper_200k_bias "rung 3: cheetah from hopper without g's bias, 200k (tuning seeds)" "$distance" \
  "the recipe + D sees the time, no bias=docs/runs/cheetah_200k/cheetah_from_hopper_udil_time_nobias_s[0-9]*.csv" \
  "same, embedding 2=docs/runs/cheetah_200k/cheetah_from_hopper_udil_time_nobias_e2_s[0-9]*.csv" \
  "same as first, uncentred g inputs=docs/runs/cheetah_200k/cheetah_from_hopper_udil_time_nobias_uncentred_s[0-9]*.csv"
figure rung3_walker_pairs_1m "rung 3: the walker pairs with the recipe + D sees the time, 1M (tuning seed)" "$distance" \
  "walker from hopper=docs/runs/rung3_long/walker_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv" \
  "hopper from walker=docs/runs/rung3_long/hopper_from_walker_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv"
figure rung3_walker_from_hopper_fallen_1m "rung 3: walker from hopper, training episodes end at a fall, 1M (tuning seed)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/walker_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_time_s[0-9]*.csv" \
  "same, episodes end at a fall (absorbing state)=docs/runs/rung3_long/walker_from_hopper_udil_stddiff_nonneg_every5_stdg_init025_time_fallen_s[0-9]*.csv"
figure sweep_adversarial_longstick_from_gripper "Longstick from Gripper: the adversarial UDIL (tuning seeds)" "score (fraction of blocks in the zone)" \
  "UDIL, the toy's D and g=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_s[0-9]*.csv" \
  "same, oracle g (the Longstick's block entries)=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_s[0-9]*.csv" \
  "oracle g, transitions over one expert step's span=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_rescaled_s[0-9]*.csv" \
  "learned g, transitions over one expert step's span=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_s[0-9]*.csv"
figure sweep_adversarial_learned_g "Longstick from Gripper: the learned g, one change at a time (tuning seeds)" "score (fraction of blocks in the zone)" \
  "learned g (session 14)=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_s[0-9]*.csv" \
  "non-saturating g loss=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nonsat_s[0-9]*.csv" \
  "no decorrelation price=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nodec_s[0-9]*.csv" \
  "no price, the walkers' g=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nodec_walkerg_s[0-9]*.csv" \
  "no price, g step 1e-2=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nodec_lr01_s[0-9]*.csv" \
  "no price, raw difference D=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nodec_rawdiff_s[0-9]*.csv" \
  "no price, g step 1e-2, g waits 50k=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_nodec_lr01_wait50k_s[0-9]*.csv" \
  "oracle g=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_rescaled_s[0-9]*.csv"
figure sweep_adversarial_encoder_from_oracle "Longstick from Gripper: g started at the true map (tuning seeds)" "score (fraction of blocks in the zone)" \
  "oracle g, fixed=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_rescaled_s[0-9]*.csv" \
  "g from the oracle, a g step per D step=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_fromoracle_s[0-9]*.csv" \
  "g from the oracle, a g step per 10 D steps=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_fromoracle_every10_s[0-9]*.csv" \
  "g from the oracle, a g step per 100 D steps=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_fromoracle_every100_s[0-9]*.csv" \
  "g from a random start, a g step per 10 D steps=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_every10_s[0-9]*.csv" \
  "g from a random start, a g step per 100 D steps=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled_every100_s[0-9]*.csv"
g_from=docs/runs/sweep_adversarial/longstick_from_gripper_udil_toyd_rescaled
figure sweep_adversarial_g_held "Longstick from Gripper: what moves g off the true map (seed 100)" "score (fraction of blocks in the zone)" \
  "g from the oracle, a g step per 100 D steps=${g_from}_fromoracle_every100_s100.csv" \
  "same, D 64-64=${g_from}_fromoracle_every100_d64_s[0-9]*.csv" \
  "g from a random start, every 100, D 64-64=${g_from}_every100_d64_s[0-9]*.csv" \
  "g from the oracle, a g step per D step=${g_from}_fromoracle_s100.csv" \
  "same, 200 demonstrations=${g_from}_fromoracle_demos200_s[0-9]*.csv" \
  "same, 200 demonstrations, g's gradient masked to t/T < 0.1=${g_from}_fromoracle_demos200_masked0.1_s[0-9]*.csv" \
  "g against its own D of t/T < 0.1, g step 1e-4=${g_from}_fromoracle_window0.1_lr1e-4_s[0-9]*.csv" \
  "no price, g against its own D of t/T < 0.1=${g_from}_fromoracle_nodec_window0.1_s[0-9]*.csv" \
  "no price=${g_from}_fromoracle_nodec_s[0-9]*.csv"
figure sweep_adversarial_g_kept "Longstick from Gripper: g's step proportional to its gradient (tuning seeds)" "score (fraction of blocks in the zone)" \
  "oracle g, fixed=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_rescaled_s[0-9]*.csv" \
  "g from the oracle, no price, its own D of t/T < 0.1, epsilon 1=${g_from}_fromoracle_nodec_window0.1_eps1_s[0-9]*.csv" \
  "same, epsilon 10=${g_from}_fromoracle_nodec_window0.1_eps10_s[0-9]*.csv" \
  "g from the oracle, epsilon 1 alone=${g_from}_fromoracle_eps1_s[0-9]*.csv" \
  "g from the oracle, no price, epsilon 1=${g_from}_fromoracle_nodec_eps1_s[0-9]*.csv" \
  "g from a random start, no price, its own D of t/T < 0.1, epsilon 1=${g_from}_nodec_window0.1_eps1_s[0-9]*.csv"
figure sweep_adversarial_g_support "Longstick from Gripper: which learner entries g may weigh (tuning seeds)" "score (fraction of blocks in the zone)" \
  "oracle g, fixed=docs/runs/sweep_adversarial/longstick_from_gripper_udil-oracle_toyd_rescaled_s[0-9]*.csv" \
  "every entry (the paper)=${g_from}_s[0-9]*.csv" \
  "each entry's counterpart, symmetric range=${g_from}_counterpart_s[0-9]*.csv" \
  "each entry's counterpart, nonnegative range=${g_from}_counterpart_nonneg_s[0-9]*.csv" \
  "each entry's counterpart, g every 10=${g_from}_counterpart_every10_s[0-9]*.csv" \
  "each entry's counterpart, D 64-64=${g_from}_counterpart_d64_s[0-9]*.csv" \
  "each entry's counterpart, gradient penalty 1=${g_from}_counterpart_gp1_s[0-9]*.csv" \
  "each entry's counterpart, g against its own D of t/T < 0.1=${g_from}_counterpart_window0.1_s[0-9]*.csv" \
  "the nine embedded entries=${g_from}_embedded_s[0-9]*.csv"
figure sweep_adversarial_counterpart_learner "Longstick from Gripper, g a scale per entry: the policy learner and D (tuning seeds)" \
  "score (fraction of blocks in the zone)" \
  "each entry's counterpart (session 17)=${g_from}_counterpart_s10[0-2].csv" \
  "same, discount 0.95=${g_from}_counterpart_discount0.95_s[0-9]*.csv" \
  "same, D on single states (--method udil-states)=docs/runs/sweep_adversarial/longstick_from_gripper_udil-states_toyd_rescaled_counterpart_s[0-9]*.csv"
figure rung3_hopper_from_cheetah_epsilon_1m "hopper from cheetah, 1M: Adam's epsilon 1 for g (tuning seeds)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_s10[01].csv" \
  "same, Adam's epsilon 1 for g=docs/runs/rung3_long/hopper_from_cheetah_udil_stddiff_nonneg_every5_stdg_init025_time_eps1_s[0-9]*.csv"
figure walker_1m_time_hopper_from_cheetah "hopper from cheetah, 1M env steps, seeds 0-5 (the recipe + D sees the time)" "$distance" \
  "UDIL (the recipe + D sees the time, 64 wide)=docs/runs/walker_1m_time/hopper_from_cheetah_udil_s[0-9]*.csv" \
  "g frozen=docs/runs/walker_1m_time/hopper_from_cheetah_frozen_s[0-9]*.csv" \
  "D on single states=docs/runs/walker_1m_time/hopper_from_cheetah_states_s[0-9]*.csv" \
  "GWIL (64 wide)=docs/runs/walker_1m_time/hopper_from_cheetah_gwil_s[0-9]*.csv"
figure walker_1m_time_cheetah_from_hopper "cheetah from hopper, 1M env steps (the recipe + D sees the time)" "$distance" \
  "UDIL (64 wide)=docs/runs/walker_1m_time/cheetah_from_hopper_udil_s[0-9]*.csv"
figure rung3_recenter_200k "rung 3: hopper from cheetah, g's inputs centred on the replay buffer (tuning seeds 100, 101, 103)" "$distance" \
  "the recipe + D sees the time, this binary=docs/runs/rung3_recenter/hopper_from_cheetah_udil_recipe_time_s10[013].csv" \
  "same, g's inputs recentred every 1000 D updates (seed 103 to 1M)=docs/runs/rung3_recenter/hopper_from_cheetah_udil_recipe_time_recenter1000_s10[013].csv"
figure walker_1m_time_walker_pairs "the walker pairs, 1M env steps (the recipe + D sees the time)" "$distance" \
  "hopper from walker (UDIL, 64 wide)=docs/runs/walker_1m_time/hopper_from_walker_udil_s[0-9]*.csv" \
  "walker from hopper (UDIL, 64 wide)=docs/runs/walker_1m_time/walker_from_hopper_udil_s[0-9]*.csv"
for pair in hopper_from_walker walker_from_hopper; do
  figure "rung2_$pair" "${pair//_/ }, 200k: oracle g against learned g (seeds 100-102)" "$distance" \
    "oracle g (torso_x)=docs/runs/walker_pairs_200k/${pair}_oracle_embedding1_s10[0-2].csv" \
    "learned g, embedding cut to torso_x=docs/runs/walker_pairs_200k/${pair}_udil_embedding1_s10[0-2].csv" \
    "learned g, the elbow's embedding (the recipe)=docs/runs/walker_pairs_200k/${pair}_udil_s10[0-2].csv"
done
figure rung3_g_scale_hopper_from_cheetah "hopper from cheetah, 200k: g's Adam, g's weight decay (seeds 100, 101, 103)" "$distance" \
  "the recipe + D sees the time=docs/runs/rung3_recenter/hopper_from_cheetah_udil_recipe_time_s10[013].csv" \
  "same, one second moment for all of g=docs/runs/rung3_g_scale/hopper_from_cheetah_udil_shared_second_moment_s10[013].csv" \
  "same, g's weight decay 0.01=docs/runs/rung3_g_scale/hopper_from_cheetah_udil_weight_decay0.01_s10[013].csv" \
  "same, g's bound 3=docs/runs/rung3_g_scale/hopper_from_cheetah_udil_bound3_s10[013].csv"
figure rung3_g_scale_hopper_from_walker_1m "hopper from walker, embedding torso_x, 1M (seeds 100-102)" "$distance" \
  "learned g=docs/runs/rung3_g_scale_1m/hopper_from_walker_udil_embedding1_s10[0-2].csv" \
  "same, g's weight decay 0.01=docs/runs/rung3_g_scale_1m/hopper_from_walker_udil_embedding1_weight_decay0.01_s10[0-2].csv"
figure rung3_g_scale_walker_pairs "walker pairs, 200k, embedding torso_x: g's weight decay (seeds 100-102)" "$distance" \
  "hopper from walker=docs/runs/walker_pairs_200k/hopper_from_walker_udil_embedding1_s10[0-2].csv" \
  "hopper from walker, g's weight decay 0.01=docs/runs/rung3_g_scale/hopper_from_walker_udil_embedding1_weight_decay0.01_s10[0-2].csv" \
  "walker from hopper=docs/runs/walker_pairs_200k/walker_from_hopper_udil_embedding1_s10[0-2].csv" \
  "walker from hopper, g's weight decay 0.01=docs/runs/rung3_g_scale/walker_from_hopper_udil_embedding1_weight_decay0.01_s10[0-2].csv" \
  "walker from hopper, g's weight decay 0.1 (seeds 100-101)=docs/runs/rung3_g_scale/walker_from_hopper_udil_embedding1_weight_decay0.1_s10[01].csv"
figure walker_1m_price_hopper_from_walker "hopper from walker, 1M env steps, final seeds 0-5" "$distance" \
  "UDIL, embedding torso_x, g's weight decay 0.01=docs/runs/walker_1m_price/hopper_from_walker_udil_embedding1_weight_decay0.01_s[0-5].csv" \
  "the grid's recipe (seeds 0-2)=docs/runs/walker_1m_time/hopper_from_walker_udil_s[0-2].csv"
figure rung3_early_decision "hopper from walker, 200k, torso_x, weight decay 0.01: seeds, changes" "$distance" \
  "seeds 100-105=docs/runs/rung3_g_scale/hopper_from_walker_udil_embedding1_weight_decay0.01_s10[0-2].csv docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_s10[3-5].csv" \
  "seeds 106-108=docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_s10[6-8].csv" \
  "seeds 6-8=docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_s[6-8].csv" \
  "g waits 50k (seeds 100-105)=docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_encoder_start50000_s10[0-5].csv" \
  "g's bound 0.5 (seeds 100-102)=docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_bound0.5_s10[0-2].csv" \
  "ten random warm-up episodes (seeds 100, 106, 107)=docs/runs/rung3_early_decision/hopper_from_walker_udil_embedding1_weight_decay0.01_random_steps10000_s10[0-8].csv"
figure rung2_cheetah_from_hopper "cheetah from hopper, 200k: oracle g against learned g (seeds 100-102)" "$distance" \
  "oracle g (torso_x)=docs/runs/walker_pairs_200k/cheetah_from_hopper_oracle_embedding1_s10[0-2].csv" \
  "learned g, embedding torso_x (seed 100)=docs/runs/walker_pairs_200k/cheetah_from_hopper_udil_embedding1_s10[0-2].csv" \
  "same, g's weight decay 0.01 (seeds 100-101)=docs/runs/walker_pairs_200k/cheetah_from_hopper_udil_embedding1_weight_decay0.01_s10[0-2].csv"
figure toy_rotated_decorrelation "rotated point-mass toy, seeds 0-5 (30k env steps)" "task metric (expert 1.00)" \
  "learned g, price on its outputs' correlation (the toy's default)=docs/runs/toy_rotated/rotated_decorrelation1_s[0-9]*.csv" \
  "learned g, no price=docs/runs/toy_rotated/rotated_nodecorrelation_s[0-9]*.csv" \
  "g frozen=docs/runs/toy_rotated/rotated_frozen_s[0-9]*.csv"
hfw=hopper_from_walker_udil_embedding1
setting=${hfw}_weight_decay0.01
figure rung3_hopper_from_walker_l1_change "hopper from walker, 200k, tuning seeds: an L1 price on g, g fitting z' - z alone" "$distance" \
  "the setting (seeds 100-107)=docs/runs/rung3_g_scale/${setting}_s10[0-2].csv docs/runs/rung3_early_decision/${setting}_s10[3-7].csv" \
  "+ L1 price 0.05 on g (seeds 100-107)=docs/runs/rung3_g_l1_change/${setting}_l1_0.05_s10[0-7].csv" \
  "+ g fits z' - z alone (seeds 100-103)=docs/runs/rung3_g_l1_change/${setting}_fits_change_only_s10[0-3].csv" \
  "the setting on the same seeds 100-103=docs/runs/rung3_g_scale/${setting}_s10[0-2].csv docs/runs/rung3_early_decision/${setting}_s103.csv"
figure rung3_hopper_from_walker_price "hopper from walker, 200k, tuning seeds: the squared price on g from the start" "$distance" \
  "price 0.01, the setting (seeds 100-107)=docs/runs/rung3_g_scale/${setting}_s10[0-2].csv docs/runs/rung3_early_decision/${setting}_s10[3-7].csv" \
  "price 0.05 (seeds 100-107)=docs/runs/rung3_g_l1_change/${hfw}_weight_decay0.05_s10[0-7].csv" \
  "price 0.1 (seeds 100-105)=docs/runs/rung3_g_l1_change/${hfw}_weight_decay0.1_s10[0-5].csv"
figure rung3_hopper_from_walker_price_1m "hopper from walker, 1M, tuning seeds: the squared price on g 0.01 or 0.05" "$distance" \
  "price 0.01 (seeds 100-102)=docs/runs/rung3_g_scale_1m/${setting}_s10[0-2].csv" \
  "price 0.05 (seeds 100-103)=docs/runs/rung3_g_scale_1m/${hfw}_weight_decay0.05_s10[0-9].csv"
figure rung3_hopper_from_walker_price_probe "hopper from walker, L1 price 0.05: the squared price 0.01 or 0.05 from 200k (seeds 103, 105)" "$distance" \
  "squared price 0.01 throughout=docs/runs/rung3_g_l1_change/${setting}_l1_0.05_to400k_s10[35].csv" \
  "squared price 0.05 from 200k=docs/runs/rung3_g_l1_change/${hfw}_weight_decay0.05_from200k_l1_0.05_to400k_s10[35].csv"
figure rung3_walker_from_hopper_l1 "walker from hopper, 200k, tuning seeds 100-102: an L1 price on g" "$distance" \
  "the setting (--embedding 1 --encoder-weight-decay 0.01)=docs/runs/rung3_g_scale/walker_from_hopper_udil_embedding1_weight_decay0.01_s10[0-2].csv" \
  "+ L1 price 0.05 on g=docs/runs/rung3_g_l1_change/walker_from_hopper_udil_embedding1_weight_decay0.01_l1_0.05_s10[0-2].csv"
# The chosen candidate trains 900k of the 1M env steps (the two others had 50k each).
price=docs/runs/walker_1m_price/hopper_from_walker_udil_embedding1_weight_decay0.01
best=docs/runs/walker_1m_candidates/hopper_from_walker_udil_embedding1_weight_decay0.01_candidates3
UP_TO=900000 figure walker_1m_candidates_hopper_from_walker "hopper from walker, final seeds 0-5: best of three starts (1M in all)" "$distance" \
  "best of three starts at 50k (candidate 0 chosen for seeds 1 and 5)=${best}_s0.csv ${price}_s1.csv ${best}_s[2-4].csv ${price}_s5.csv" \
  "single start (session 23), to 900k=${price}_s[0-5].csv"
# Five candidates: the chosen one trains 800k of the 1M env steps (the four others had 50k each).
five=docs/runs/walker_1m_candidates5/hopper_from_walker_udil_embedding1_weight_decay0.01_candidates5
UP_TO=800000 figure walker_1m_candidates5_hopper_from_walker "hopper from walker, final seeds 0-5: best of five starts (1M in all)" "$distance" \
  "best of five starts at 50k=${five}_s0.csv ${price}_s1.csv ${best}_s2.csv ${five}_s3.csv ${best}_s4.csv ${five}_s5.csv" \
  "best of three starts at 50k (session 24), to 800k=${best}_s0.csv ${price}_s1.csv ${best}_s[2-4].csv ${price}_s5.csv" \
  "single start (session 23), to 800k=${price}_s[0-5].csv"
# The squared price 0.05 on the final seeds (session 26): candidate k of seed s is p05c_s<s>.candidate<k>.
p05=docs/runs/walker_1m_price05/hopper_from_walker_udil_embedding1_weight_decay0.05
p05c=${p05}_candidates5
UP_TO=800000 figure walker_1m_price05_hopper_from_walker "hopper from walker, seeds 0-5: price 0.05, best of five (1M in all)" "$distance" \
  "price 0.05, best of five starts at 50k=${p05c}_s0.candidate1.csv ${p05}_s1.csv ${p05c}_s2.candidate1.csv ${p05c}_s3.candidate2.csv ${p05}_s4.csv ${p05}_s5.csv" \
  "price 0.01, best of five starts at 50k (session 25)=${five}_s0.csv ${price}_s1.csv ${best}_s2.csv ${five}_s3.csv ${best}_s4.csv ${five}_s5.csv" \
  "price 0.05, single start, to 800k=${p05}_s[0-5].csv"
figure walker_1m_price05_single "hopper from walker, seeds 0-5: a single start, price 0.05 or 0.01" "$distance" \
  "price 0.05=${p05}_s[0-5].csv" \
  "price 0.01 (session 23)=${price}_s[0-5].csv"
# Hopper from cheetah on the final seeds (session 27): candidate k of seed s is hfc_s<s>.candidate<k>.
hfc=docs/runs/hopper_from_cheetah_candidates5/hopper_from_cheetah_udil_candidates5
UP_TO=800000 figure hopper_from_cheetah_candidates5 "hopper from cheetah, seeds 0-5: best of five starts (1M in all)" "$distance" \
  "best of five starts at 50k=${hfc}_s0.candidate1.csv ${hfc}_s1.candidate1.csv ${hfc}_s2.candidate0.csv ${hfc}_s3.candidate1.csv ${hfc}_s4.candidate0.csv ${hfc}_s5.candidate2.csv" \
  "single start, to 800k=${hfc}_s[0-5].candidate0.csv"
figure hopper_from_cheetah_single "hopper from cheetah, seeds 0-5: a single start, this build or the 1M table's" "$distance" \
  "single start (session 27)=${hfc}_s[0-5].candidate0.csv" \
  "the 1M table's UDIL (sessions 9-10)=docs/runs/walker_1m_time/hopper_from_cheetah_udil_s[0-5].csv"
rebuilt=docs/runs/hopper_from_cheetah_rebuilt_baselines/hopper_from_cheetah
figure hopper_from_cheetah_rebuilt_baselines "hopper from cheetah, 1M, one build: UDIL and the baselines" "$distance" \
  "UDIL, a single start=${hfc}_s[0-5].candidate0.csv" \
  "states-only D=${rebuilt}_states_s[0-5].csv" \
  "g frozen at its start=${rebuilt}_frozen_s[0-5].csv" \
  "GWIL=${rebuilt}_gwil_s[0-5].csv"
notime=docs/runs/hopper_from_cheetah_no_time/hopper_from_cheetah
figure hopper_from_cheetah_no_time "hopper from cheetah, 1M, one build: D with and without the time" "$distance" \
  "UDIL with D's time, a single start=${hfc}_s[0-5].candidate0.csv" \
  "states-only D with D's time=${rebuilt}_states_s[0-5].csv" \
  "UDIL without D's time=${notime}_udil_s[0-5].csv" \
  "states-only D without D's time (the paper's ablation)=${notime}_states_s[0-5].csv"
# Walker from hopper, what g's failure is (session 27, tuning seeds, 200k).
wfh=docs/runs/walker_from_hopper_probes/walker_from_hopper
figure walker_from_hopper_probes "walker from hopper, 200k, tuning seeds 100-102: g's part in the failure" "$distance" \
  "oracle g (rung 2, session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_oracle_embedding1_s10[0-2].csv" \
  "learned g (session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_udil_embedding1_s10[0-2].csv" \
  "g frozen at its start=${wfh}_frozen_embedding1_s10[0-2].csv" \
  "one second moment for g=${wfh}_udil_embedding1_shared_second_moment_s10[0-2].csv" \
  "g on same-kind entries=${wfh}_udil_embedding1_same_kind_support_s10[0-2].csv" \
  "g's inputs centred on the replay buffer=${wfh}_udil_embedding1_recentering1000_s10[0-2].csv" \
  "g on torso_x alone (a learned scale)=${wfh}_udil_embedding1_counterpart_support_s10[0-2].csv"
# Walker from hopper: changes to g's start, price and gradient path (session 28, tuning seeds, 200k).
figure walker_from_hopper_g_start "walker from hopper, 200k, tuning seeds 100-102: g's start, price and gradient path" "$distance" \
  "learned g (session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_udil_embedding1_s10[0-2].csv" \
  "g's squared price 0.05=${wfh}_udil_embedding1_weight_decay0.05_s10[0-2].csv" \
  "g from 0.05=${wfh}_udil_embedding1_init0.05_s10[0-2].csv" \
  "g from 0.05, Adam step 1e-3=${wfh}_udil_embedding1_init0.05_lr1e-3_s10[0-2].csv" \
  "g fits D through z' - z alone=${wfh}_udil_embedding1_change_only_s10[0-2].csv" \
  "g fits z' - z alone on step-scaled inputs=${wfh}_udil_embedding1_change_only_step_scaled_s10[0-2].csv" \
  "g on raw positions and angles=${wfh}_udil_embedding1_raw_same_kind_support_s10[0-2].csv" \
  "D on standardised [z; z']=${wfh}_udil_embedding1_standardized_d_s10[0-2].csv" \
  "states-only D=${wfh}_states_embedding1_s10[0-2].csv" \
  "g on torso_x alone (a learned scale)=${wfh}_udil_embedding1_counterpart_support_s10[0-2].csv"
# Walker from hopper: strides, g's absolute price, a smaller start (session 29, tuning seeds, 200k).
figure walker_from_hopper_strides "walker from hopper, 200k, seeds 100-102: strides, g's L1 price, g from 0.01" "$distance" \
  "learned g (session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_udil_embedding1_s10[0-2].csv" \
  "g against a D of 50-step strides=${wfh}_udil_embedding1_stride50_s10[0-2].csv" \
  "the same, g fits the stride's change alone=${wfh}_udil_embedding1_stride50_change_only_s10[0-2].csv" \
  "D compares and rewards 50-step strides=${wfh}_udil_embedding1_discriminator_stride50_s10[0-2].csv" \
  "g's absolute price 0.05=${wfh}_udil_embedding1_l1_0.05_s10[0-2].csv" \
  "g's absolute price 0.2=${wfh}_udil_embedding1_l1_0.2_s10[0-2].csv" \
  "g from 0.01=${wfh}_udil_embedding1_init0.01_s10[0-2].csv" \
  "g on torso_x alone (a learned scale)=${wfh}_udil_embedding1_counterpart_support_s10[0-2].csv"
# Walker from hopper: g's entries compete, or g is pruned to its strongest (session 30, tuning seeds, 200k).
UP_TO=200000 figure walker_from_hopper_competition "walker from hopper, 200k, seeds 100-102: g's entries compete or are pruned" "$distance" \
  "learned g (session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_udil_embedding1_s10[0-2].csv" \
  "g's rows on the simplex=${wfh}_udil_embedding1_simplex_s10[0-2].csv" \
  "the same, g's Adam step 1e-3=${wfh}_udil_embedding1_simplex_lr1e-3_s10[0-2].csv" \
  "g's Adam step 1e-3 alone=${wfh}_udil_embedding1_lr1e-3_s10[0-2].csv" \
  "the simplex, step 3e-3=${wfh}_udil_embedding1_simplex_lr3e-3_s10[0-2].csv" \
  "g pruned to its strongest entry at 100k=${wfh}_udil_embedding1_prune100k_s10[0-2].csv" \
  "the simplex, step 1e-3, pruned at 20k=${wfh}_udil_embedding1_simplex_lr1e-3_prune20k_s10[0-2].csv" \
  "the same with g's squared price 0.05=${wfh}_udil_embedding1_simplex_lr1e-3_prune20k_weight_decay0.05_s10[0-2].csv" \
  "the simplex pruned at 20k=${wfh}_udil_embedding1_simplex_prune20k_s10[0-2].csv" \
  "g on torso_x alone (a learned scale)=${wfh}_udil_embedding1_counterpart_support_s10[0-2].csv"
# Walker from hopper: the prune on six seeds and at 10k (session 31, tuning seeds, 200k).
UP_TO=200000 figure walker_from_hopper_prune "walker from hopper, 200k, tuning seeds: g pruned to its leader" "$distance" \
  "g on torso_x alone (a learned scale), seeds 100-105=${wfh}_udil_embedding1_counterpart_support_s10[0-5].csv" \
  "the simplex (step 1e-4) pruned at 20k=${wfh}_udil_embedding1_simplex_prune20k_s10[0-5].csv" \
  "the simplex, step 1e-3, pruned at 20k=${wfh}_udil_embedding1_simplex_lr1e-3_prune20k_s10[0-2].csv" \
  "the simplex, step 1e-3, pruned at 10k=${wfh}_udil_embedding1_simplex_lr1e-3_prune10k_s10[0-2].csv" \
  "the simplex, step 1e-3, pruned at 20k to unit gain=${wfh}_udil_embedding1_simplex_lr1e-3_prune20k_unit_gain_s10[0-2].csv" \
  "oracle g (torso_x at unit scale, session 22)=docs/runs/walker_pairs_200k/walker_from_hopper_oracle_embedding1_s10[0-2].csv"
# Cheetah from hopper: g's simplex rows pruned at 20k (session 31): tuning seeds at 200k, final seeds at 1M.
cfh=docs/runs/cheetah_from_hopper_prune/cheetah_from_hopper_udil_embedding1
figure cheetah_from_hopper_prune "cheetah from hopper, 200k, tuning seeds 100-102: g pruned to its leader" "$distance" \
  "oracle g (torso_x at unit scale, session 22)=docs/runs/walker_pairs_200k/cheetah_from_hopper_oracle_embedding1_s10[0-2].csv" \
  "learned g (session 22)=docs/runs/walker_pairs_200k/cheetah_from_hopper_udil_embedding1_s100.csv" \
  "the simplex pruned at 20k=${cfh}_simplex_lr1e-3_prune20k_s10[0-2].csv"
cfhf=docs/runs/cheetah_from_hopper_prune_final/cheetah_from_hopper
figure cheetah_from_hopper_prune_final "cheetah from hopper, 1M, final seeds: g's simplex rows pruned at 20k" "$distance" \
  "UDIL=${cfhf}_udil_embedding1_simplex_lr1e-3_prune20k_s[0-5].csv" \
  "states-only D, the same g=${cfhf}_states_embedding1_simplex_lr1e-3_prune20k_s[0-5].csv" \
  "g frozen at its start=${cfhf}_frozen_embedding1_simplex_lr1e-3_s[0-5].csv" \
  "GWIL=${cfhf}_gwil_s[0-5].csv" \
  "the 1M table's UDIL (the elbow's embedding, session 10)=docs/runs/walker_1m_time/cheetah_from_hopper_udil_s0.csv"
wfhf=docs/runs/walker_from_hopper_unit_gain_final/walker_from_hopper_udil_embedding1
figure walker_from_hopper_unit_gain_final "walker from hopper, 1M, final seeds: the pruned g at unit gain" "$distance" \
  "UDIL, g's simplex rows pruned at 20k to unit gain=${wfhf}_simplex_lr1e-3_prune20k_unit_gain_s[0-5].csv" \
  "the same, the prune pooled over 9 starts (session 32)=docs/runs/walker_from_hopper_pool_final/walker_from_hopper_udil_embedding1_simplex_lr1e-3_prune20k_unit_gain_pool9_s[0-5].csv" \
  "the 1M table's UDIL (the elbow's embedding, sessions 20-21)=docs/runs/walker_1m_time/walker_from_hopper_udil_s[0-5].csv"
hpf=docs/runs/hopper_from_cheetah_pool_final/hopper_from_cheetah
figure hopper_from_cheetah_pool_final "hopper from cheetah, 1M, final seeds: g pruned at 20k, pool of 9" "$distance" \
  "UDIL=${hpf}_udil_recipe_time_prune20k_pool9_s[0-5].csv" \
  "states-only D, the same g=${hpf}_states_recipe_time_prune20k_pool9_s[0-5].csv" \
  "UDIL unpruned, a single start (session 27)=${hfc}_s[0-5].candidate0.csv" \
  "states-only D unpruned (session 28)=${rebuilt}_states_s[0-5].csv"
# The walker table: every pair's 1M finals on seeds 0-5, the baselines and margins.
python3 scripts/walker_table.py > docs/tables/walker_table.md
echo "docs/tables/walker_table.md"
# ... and its copy in docs/results.md, between the two marker lines there.
python3 - <<'SPLICE'
begin, end = "<!-- walker_table.md: scripts/results.sh writes it here -->", "<!-- end of walker_table.md -->"
text = open("docs/results.md").read()
if text.count(begin) != 1 or text.count(end) != 1:
    raise SystemExit(f"results.sh: docs/results.md needs one '{begin}' and one '{end}' line")
head, rest = text.split(begin)
table = open("docs/tables/walker_table.md").read()
open("docs/results.md", "w").write(head + begin + "\n" + table + end + rest.split(end)[1])
SPLICE
echo "docs/results.md (the walker table)"
