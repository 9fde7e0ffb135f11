#!/usr/bin/env bash
# Regenerates the shipped walker experts, their demonstrations and the embedding report:
#   examples/walker/make_experts.sh [build-dir]     (default: build)
# Seeded (TD3 seed 0, demonstration reset seeds 0-19): rerunning with the same binary gives the
# same files. The shipped files came from a Release build with -DUDIL_NATIVE_ARCH=ON on the
# development machine, before the tiled AVX-512 products (configure such a build with
# -DCMAKE_CXX_FLAGS=-DUDIL_NO_TILED_PRODUCTS to repeat them); another build or CPU gives slightly
# different floats, hence other files.
# The three bodies train in parallel; the walker's 256-wide networks take the longest (48 min
# while sharing two cores with another run; hopper 41 s, cheetah 37 s alone).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
walker="$build/examples/walker/udil-walker"
data="$here/data"
mkdir -p "$data"

train() {  # body steps random_steps width batch [more train-expert options]
  local body="$1" steps="$2" random="$3" width="$4" batch="$5"
  shift 5
  "$walker" train-expert --body "$body" --steps "$steps" --random-steps "$random" \
    --hidden "$width" "$width" --batch "$batch" --seed 0 "$@" \
    --out "$data/${body}_expert.ckpt" --log "$data/${body}_training.csv" \
    > "$data/${body}_training.out"
}
train hopper 200000 5000 64 100 &
# Episodes end at the first fall while training (docs/walker.md): without that the walker
# learns to fall forward and paddle.
train walker 500000 10000 256 256 --end-when-fallen &
train cheetah 150000 10000 64 100 &
wait

for body in hopper walker cheetah; do
  "$walker" demos --body "$body" --expert "$data/${body}_expert.ckpt" --count 20 --seed 0 \
    --out "$data/${body}_demos.npz"
  "$walker" embedding --body "$body" --demos "$data/${body}_demos.npz" > "$data/${body}_embedding.txt"
  "$walker" render --body "$body" --expert "$data/${body}_expert.ckpt" --steps 1000 --frame-every 5 \
    --out "$data/${body}_expert.png"
done
