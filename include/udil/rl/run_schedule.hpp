#pragma once
/// @file
/// What the learners that run their own episodes (`DacLearner`, `GwilLearner`) share in their
/// configurations: the episode guard, the evaluation schedule and the checkpoint file.

#include <udil/core/errors.hpp>

#include <cstdint>
#include <string>

namespace udil {

/// The run settings of `DacConfig` and `GwilConfig` (both derive from it).
struct RunSchedule {
  std::int64_t max_episode_steps = 100'000;  ///< Guard against episodes that never end.
  /// Env steps between evaluations (checked at episode ends; 0 = never).
  std::uint64_t evaluation_interval = 10'000;
  int evaluation_episodes = 10;  ///< Deterministic episodes per evaluation.
  /// Evaluation episode i is reset with seed evaluation_seed + i.
  std::uint64_t evaluation_seed = 1'000'000;
  std::string checkpoint_path;  ///< Checkpoint file (empty = none), written atomically ...
  /// ... at the first episode end after every this many env steps (0 = never).
  std::uint64_t checkpoint_interval = 0;

  /// Throws `InvalidArgument` naming `owner` (e.g. "DacConfig") and the first bad field.
  void validate_schedule(const std::string& owner) const {
    const auto fail = [&owner](const std::string& what) {
      throw InvalidArgument(owner + "::" + what);
    };
    if (max_episode_steps < 1) fail("max_episode_steps: must be >= 1");
    if (evaluation_episodes < 1) fail("evaluation_episodes: must be >= 1");
    if (checkpoint_interval > 0 && checkpoint_path.empty())
      fail("checkpoint_path: needed when checkpoint_interval > 0");
  }
};

}  // namespace udil
