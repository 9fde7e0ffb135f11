#pragma once
/// @file
/// The training loop `run_agent`, `DacLearner` and `GwilLearner` share: one episode with the
/// warm-up and the episode guard (`run_episode`), and the periodic events (evaluations,
/// checkpoints) with their observer calls.

#include <udil/core/environment.hpp>
#include <udil/core/random.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>

#include <cstdint>
#include <limits>
#include <utility>

namespace udil::detail {

/// True when `env_steps` has reached `next` (an event every `interval` env steps, 0 = never); then
/// `next` moves to the first multiple of `interval` after `env_steps` (a long episode that passes
/// several multiples makes one event, not several).
inline bool event_due(std::uint64_t env_steps, std::uint64_t interval, std::uint64_t& next) {
  if (interval == 0 || env_steps < next) return false;
  while (next <= env_steps) next += interval;
  return true;
}

/// How an episode of `run_episode` went.
struct EpisodeEnd {
  std::int64_t steps = 0;       ///< Env steps taken in it.
  double episode_return = 0.0;  ///< Sum of the environment's own rewards.
  /// It terminated, was truncated or hit the guard (false: stopped at stop_at).
  bool ended = false;
};

/// `EpisodeLimits::stop_at` of learners that train whole episodes only.
inline constexpr std::uint64_t no_stop = std::numeric_limits<std::uint64_t>::max();

/// Where an episode of `run_episode` stops early, and the warm-up.
struct EpisodeLimits {
  std::uint64_t random_steps = 0;  ///< Uniform random actions while env_steps is below this.
  std::int64_t max_steps = 0;      ///< The episode guard.
  std::uint64_t stop_at = 0;       ///< The run's end: the episode stops there, mid-way if need be.
};

/// One training episode on `env`: a reset with a seed drawn from `rng`, then at each step t the
/// warm-up's uniform random action (while `env_steps` < `random_steps`) or `explore(observation,
/// t)`, the env step, `store(observation, action, result, t)`, `env_steps` counted, and
/// `after_step()` (the per-step updates). So every learner draws from `rng` in one order (the reset
/// seed, then per step the action's draws and the updates'), which keeps its runs and resumed runs
/// bit for bit.
template <class Env, class Explore, class Store, class AfterStep>
EpisodeEnd run_episode(Env& env, Rng& rng, std::uint64_t& env_steps, const EpisodeLimits& limits,
                       Explore&& explore, Store&& store, AfterStep&& after_step) {
  EpisodeEnd episode;
  typename Env::Observation observation = env.reset(rng());
  while (env_steps < limits.stop_at) {
    const typename Env::Action action =
        env_steps < limits.random_steps
            ? typename Env::Action(random_action(env.action_dim(), rng))
            : typename Env::Action(explore(std::as_const(observation), episode.steps));
    auto result = env.step(action);
    store(std::as_const(observation), action, std::as_const(result), episode.steps);
    episode.episode_return += result.reward;
    observation = std::move(result.observation);
    ++episode.steps;
    ++env_steps;
    episode.ended = result.terminated || result.truncated || episode.steps >= limits.max_steps;
    after_step();
    if (episode.ended) break;
  }
  return episode;
}

/// The learners' evaluation and checkpoint times, both at episode ends (stored in their
/// checkpoints, so a resumed run keeps them).
struct LearnerEvents {
  std::uint64_t next_evaluation = 0, next_checkpoint = 0;

  explicit LearnerEvents(const RunSchedule& schedule)
      : next_evaluation(schedule.evaluation_interval),
        next_checkpoint(schedule.checkpoint_interval) {}

  /// After an episode that ended at `env_steps`: tells `observer` of it, then evaluates with
  /// `record_evaluation()` and tells the observer if an evaluation is due, then tells it of a due
  /// checkpoint time.
  template <class RecordEvaluation>
  void at_episode_end(std::uint64_t env_steps, double episode_return, const RunSchedule& schedule,
                      const RunObserver& observer, RecordEvaluation&& record_evaluation) {
    if (observer.on_episode) observer.on_episode(env_steps, episode_return);
    if (event_due(env_steps, schedule.evaluation_interval, next_evaluation)) {
      record_evaluation();
      if (observer.on_evaluation) observer.on_evaluation(env_steps);
    }
    if (event_due(env_steps, schedule.checkpoint_interval, next_checkpoint) &&
        observer.on_checkpoint)
      observer.on_checkpoint(env_steps);
  }
};

}  // namespace udil::detail
