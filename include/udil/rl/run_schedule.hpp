#pragma once
/// @file
/// When a training run evaluates and can be checkpointed, and its episode guard: the settings
/// `run_agent`, `DacConfig` and `GwilConfig` (both derive from it) share. Settings only: what
/// happens at those times is a `RunObserver`'s.

#include <udil/core/errors.hpp>
#include <udil/io/settings_record.hpp>

#include <cstdint>
#include <string>

namespace udil {

/// The run settings of `run_agent`, `DacConfig` and `GwilConfig`.
struct RunSchedule {
  std::int64_t max_episode_steps = 100'000;  ///< Guard against episodes that never end.
  /// Env steps between evaluations (0 = never): see `RunObserver::on_evaluation`.
  std::uint64_t evaluation_interval = 10'000;
  /// Deterministic episodes per evaluation (the learners'; `run_agent` leaves evaluating to its
  /// observer).
  int evaluation_episodes = 10;
  /// Evaluation episode i is reset with seed evaluation_seed + i (as `evaluation_episodes`).
  std::uint64_t evaluation_seed = 1'000'000;
  /// Env steps between checkpoint times (0 = never): see `RunObserver::on_checkpoint`.
  std::uint64_t checkpoint_interval = 0;

  /// Adds the field that shapes training, the episode guard, to `r`: evaluations and checkpoints
  /// do not touch the training's state, so a resumed run may take them at other times.
  void record(SettingsRecord& r) const { r.add("max_episode_steps", max_episode_steps); }

  /// Throws `InvalidArgument` naming `owner` (e.g. "DacConfig") and the first bad field.
  void validate_schedule(const std::string& owner) const {
    const auto fail = [&owner](const std::string& what) {
      throw InvalidArgument(owner + "::" + what);
    };
    if (max_episode_steps < 1) fail("max_episode_steps: must be >= 1");
    if (evaluation_episodes < 1) fail("evaluation_episodes: must be >= 1");
  }
};

}  // namespace udil
