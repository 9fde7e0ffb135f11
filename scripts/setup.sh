#!/usr/bin/env bash
# Installs udil's build dependencies (Debian), builds everything and runs the main example on a
# small default. Safe to run again: every step is idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."

sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

packages=(build-essential cmake ninja-build pkg-config git
          libeigen3-dev zlib1g-dev libgtest-dev libbenchmark-dev
          libbox2d-dev libcli11-dev libcairo2-dev libgif-dev libopenblas-serial-dev
          python3-numpy clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_if_needed apt-get update -q
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi

# UDIL_WARNINGS_AS_ERRORS=ON in the environment makes any warning in udil's own code fail the
# build (CI does this).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DUDIL_WARNINGS_AS_ERRORS="${UDIL_WARNINGS_AS_ERRORS:-OFF}"
cmake --build build

# The main example on a small default: the Longstick learns SweepToTop from the Gripper's
# demonstrations only (task-relevant embedding, then simplified UDIL with the final table's
# settings: median goal, distance weighted by the demonstrations' final-state spread, discount
# 0.95), 40,000 env steps; then the full-state baseline (XIRL's goal distance on every state
# entry) with the same budget and discount. About 20 s each.
for method in "goal --goal median --goal-weighting final-spread" goal-full; do
  # shellcheck disable=SC2086  # the method's words are separate options
  build/examples/sweep/udil-sweep-imitate --expert gripper --learner longstick --method $method \
    --discount 0.95 --steps 40000 --eval-interval 10000 --eval-episodes 10 --hidden 64
done
