#pragma once
/// @file
/// Synthetic demonstrations with known task-relevant dimensions, for the udil-embedding example
/// and the embedding tests: 13-D states where dimensions 2, 7 and 11 follow each trajectory's own
/// smooth path over time (a start drawn per trajectory plus steady progress) and the other 10 are
/// i.i.d. noise around a value that is the same for every trajectory.

#include <udil/core/demonstrations.hpp>
#include <udil/core/random.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace udil::examples {

/// The dimensions of `synthetic_demonstrations` that carry the task.
inline constexpr Eigen::Index synthetic_relevant_dimensions[] = {2, 7, 11};

/// `trajectories` trajectories of `steps` 13-D states each, drawn from `seed`.
inline Demonstrations synthetic_demonstrations(int trajectories, int steps, std::uint64_t seed) {
  Rng rng(seed);
  Demonstrations demos;
  demos.source = "synthetic demonstrations";
  for (int t = 0; t < trajectories; ++t) {
    Trajectory traj;
    traj.states.resize(steps, 13);
    const double start = rng.uniform(-1.0, 1.0), phase = rng.uniform(0.0, 1.0);
    for (int i = 0; i < steps; ++i) {
      const double time = static_cast<double>(i) / steps;
      for (Eigen::Index d = 0; d < 13; ++d)
        traj.states(i, d) = rng.normal(0.5 * static_cast<double>(d), 1.0);
      traj.states(i, 2) = start + 3.0 * time + 0.01 * rng.normal();
      traj.states(i, 7) = std::sin(std::numbers::pi * (time + phase)) + 0.01 * rng.normal();
      traj.states(i, 11) = -2.0 * time * time + 0.5 * start + 0.01 * rng.normal();
    }
    demos.trajectories.push_back(std::move(traj));
  }
  return demos;
}

}  // namespace udil::examples
