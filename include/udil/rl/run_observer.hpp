#pragma once
/// @file
/// `udil::RunObserver`: how a caller follows a training run of `run_agent`, `DacLearner` or
/// `GwilLearner` as it goes (episodes, evaluations, the moments where it can be checkpointed).
/// The settings of when these happen are in `RunSchedule`; what is done then (a run log, a
/// progress line, a checkpoint file) is the observer's.

#include <cstdint>
#include <functional>

namespace udil {

/// Hooks a run calls (all optional): the learners from `train`, `run_agent` from its loop.
struct RunObserver {
  /// After each episode that ended (terminated, truncated or at `max_episode_steps`), with the env
  /// steps so far and the episode's return on the environment's own reward.
  std::function<void(std::uint64_t env_steps, double episode_return)> on_episode{};
  /// Every `evaluation_interval` env steps. The learners call it at the first episode end past each
  /// multiple, once they have evaluated: their `learning_curve().back()` and `statistics()` are
  /// then this evaluation's. `run_agent` calls it at each exact multiple, mid-episode if need be,
  /// and leaves the evaluation to the hook (e.g. `udil::evaluate` on a second environment).
  std::function<void(std::uint64_t env_steps)> on_evaluation{};
  /// At the first episode end past every `checkpoint_interval` env steps, after `on_episode` and
  /// `on_evaluation` (`run_agent`: not at its last step): where the learner's `save_checkpoint`, or
  /// `save_run_checkpoint` for `run_agent`, writes a state that continues the run exactly.
  std::function<void(std::uint64_t env_steps)> on_checkpoint{};
};

}  // namespace udil
