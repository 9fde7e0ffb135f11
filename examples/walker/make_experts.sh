#!/usr/bin/env bash
# Regenerates the shipped walker experts, their demonstrations and the embedding report:
#   examples/walker/make_experts.sh [build-dir]     (default: build)
# Seeded (TD3 seed 0, demonstration reset seeds 0-19): rerunning with the same binary gives the
# same files. Each training run is bounded by `timeout` (an actor snapshot is saved every 10000
# steps, so a run cut short still leaves an expert); the three bodies train in parallel.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
walker="$build/examples/walker/udil-walker"
data="$here/data"
mkdir -p "$data"
budget="${UDIL_WALKER_TRAIN_SECONDS:-3600}"

train() {  # body steps random_steps
  timeout "$budget" "$walker" train-expert --body "$1" --steps "$2" --random-steps "$3" \
    --hidden 64 64 --batch 100 --seed 0 --save-every 10000 \
    --out "$data/$1_expert.ckpt" --log "$data/$1_training.csv" > "$data/$1_training.out" || true
}
train hopper 200000 5000 &
train walker 200000 5000 &
train cheetah 150000 10000 &
wait

for body in hopper walker cheetah; do
  "$walker" demos --body "$body" --expert "$data/${body}_expert.ckpt" --count 20 --seed 0 \
    --out "$data/${body}_demos.npz"
  "$walker" embedding --body "$body" --demos "$data/${body}_demos.npz" > "$data/${body}_embedding.txt"
  "$walker" render --body "$body" --expert "$data/${body}_expert.ckpt" --steps 1000 --frame-every 5 \
    --png "$data/${body}_expert.png"
done
