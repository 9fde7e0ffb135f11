#pragma once
/// @file
/// Training an off-policy agent (`Td3`, `Sac`) on an environment's own reward: the `OffPolicyAgent`
/// requirements, the training run `run_agent` (followed through a `RunObserver`), the run
/// checkpoint (`save_run_checkpoint` / `load_run_checkpoint`, so a run stops and continues bit for
/// bit) and `train_agent`, the one-call entry point (e.g. for experts).

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/io/settings_record.hpp>
#include <udil/rl/detail/episode_loop.hpp>
#include <udil/rl/detail/learner_checkpoint.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <string>
#include <vector>

namespace udil {

/// What `run_agent` needs of an agent: its settings (`random_steps`, `batch_size`,
/// `updates_per_step`, `buffer_capacity`, and `record` for the run checkpoint), exploration, one
/// update per minibatch, and saving under the prefix `checkpoint_prefix` names.
template <class A>
concept OffPolicyAgent = requires(A& agent, const A& const_agent,
                                  const Eigen::VectorXd& observation, Rng& rng,
                                  const TransitionBatch<typename A::ScalarType>& batch,
                                  Checkpoint& out, const Checkpoint& in, const std::string& prefix,
                                  SettingsRecord& settings) {
  typename A::Config;
  const_agent.config().record(settings);
  { const_agent.config().random_steps } -> std::convertible_to<std::uint64_t>;
  { const_agent.config().batch_size } -> std::convertible_to<Eigen::Index>;
  { const_agent.config().updates_per_step } -> std::convertible_to<int>;
  { const_agent.config().buffer_capacity } -> std::convertible_to<Eigen::Index>;
  { const_agent.observation_dim() } -> std::convertible_to<Eigen::Index>;
  { const_agent.action_dim() } -> std::convertible_to<Eigen::Index>;
  { const_agent.explore(observation, rng) } -> std::convertible_to<Eigen::VectorXd>;
  agent.update(batch, rng);
  const_agent.save(out, prefix);
  agent.load(in, prefix);
  { A::checkpoint_prefix } -> std::convertible_to<std::string>;
};

/// Run `agent` on `env` for `steps` env steps, storing transitions in `buffer` and updating after
/// every step (`updates_per_step` updates once `random_steps` have passed). Episodes end on
/// termination (stored as terminal), truncation or `schedule.max_episode_steps` (bootstrapped);
/// each reset takes a seed drawn from `rng`. `observer` hears of every episode, of each
/// `schedule.evaluation_interval` env steps (at exact multiples: evaluating is the hook's) and of
/// each checkpoint time (see `RunObserver`). `steps_done` is the number of env steps already taken
/// with this agent (for the random phase, a learning-rate schedule and the checkpoint times); the
/// new total is returned. A run continued from a checkpoint (see `load_run_checkpoint`) with the
/// same `env`, schedule and end takes exactly the steps the uninterrupted run took, provided
/// `env.reset(seed)` makes the episode depend on its seed alone.
template <class Env, OffPolicyAgent Agent>
std::uint64_t run_agent(Env& env, Agent& agent, ReplayBuffer<typename Agent::ScalarType>& buffer,
                        std::uint64_t steps, Rng& rng, const RunSchedule& schedule = {},
                        const RunObserver& observer = {}, std::uint64_t steps_done = 0) {
  static_assert(check_environment<Env>());  // a sentence naming the missing requirement
  if constexpr (!Environment<Env>) {
    return steps_done;  // the assertion above has said what is missing
  } else {
    if (env.observation_dim() != agent.observation_dim() || env.action_dim() != agent.action_dim())
      throw InvalidArgument("run_agent: the environment's dimensions (" +
                            std::to_string(env.observation_dim()) + ", " +
                            std::to_string(env.action_dim()) + ") differ from the agent's (" +
                            std::to_string(agent.observation_dim()) + ", " +
                            std::to_string(agent.action_dim()) + ")");
    schedule.validate_schedule("run_agent: RunSchedule");
    const auto& config = agent.config();
    TransitionBatch<typename Agent::ScalarType> batch;
    const std::uint64_t end = steps_done + steps;
    std::uint64_t t = steps_done;
    // The first multiple of the interval after `steps_done`: a resumed run checkpoints where the
    // uninterrupted one did.
    const std::uint64_t every = schedule.checkpoint_interval;
    std::uint64_t next_checkpoint = every > 0 ? (steps_done / every + 1) * every : 0;
    const auto explore = [&](const auto& observation, std::int64_t) {
      return agent.explore(observation, rng);
    };
    const auto store = [&](const auto& observation, const auto& action, const auto& s,
                           std::int64_t) {
      buffer.add(observation, action, s.reward, s.observation, s.terminated);
    };
    const auto after_step = [&] {
      if (t >= config.random_steps) {
        if constexpr (requires { agent.apply_learning_rate_schedule(t); })
          agent.apply_learning_rate_schedule(t);
        for (int u = 0; u < config.updates_per_step; ++u) {
          buffer.sample(config.batch_size, rng, batch);
          agent.update(batch, rng);
        }
      }
      if (observer.on_evaluation && schedule.evaluation_interval > 0 &&
          t % schedule.evaluation_interval == 0)
        observer.on_evaluation(t);
    };
    while (t < end) {
      const detail::EpisodeEnd episode =
          detail::run_episode(env, rng, t, {config.random_steps, schedule.max_episode_steps, end},
                              explore, store, after_step);
      if (!episode.ended) break;
      if (observer.on_episode) observer.on_episode(t, episode.episode_return);
      // Not at the end: a checkpoint there would continue a finished run into the same end again.
      if (t < end && detail::event_due(t, every, next_checkpoint) && observer.on_checkpoint)
        observer.on_checkpoint(t);
    }
    return t;
  }
}

/// Save what a `run_agent` run needs to continue exactly (the agent, its replay buffer, the run's
/// generator and its env steps so far) to `path`, atomically, with the agent's settings; call it
/// from `RunObserver::on_checkpoint`, i.e. at an episode end.
template <OffPolicyAgent Agent>
void save_run_checkpoint(const std::string& path, const Agent& agent,
                         const ReplayBuffer<typename Agent::ScalarType>& buffer, const Rng& rng,
                         std::uint64_t env_steps) {
  Checkpoint c;
  detail::put_settings(c, agent.config());
  agent.save(c, Agent::checkpoint_prefix);
  buffer.save(c, "buffer/");
  c.put_rng("rng", rng);
  c.put_integer("env_steps", env_steps);
  c.save(path);
}

/// What `load_run_checkpoint` restored.
struct RunResume {
  std::uint64_t env_steps = 0;  ///< The `steps_done` with which `run_agent` continues the run.
  /// With `ChangedSettings::allow`, how the agent's settings differ from the checkpoint's.
  std::vector<std::string> changed_settings;
};

/// Restore a run saved by `save_run_checkpoint` into an agent and buffer built with the same
/// settings. An agent whose settings (`Config::record`) differ refuses it before touching any
/// state (`ChangedSettingsError`), or with `ChangedSettings::allow` continues and lists them.
template <OffPolicyAgent Agent>
RunResume load_run_checkpoint(const std::string& path, Agent& agent,
                              ReplayBuffer<typename Agent::ScalarType>& buffer, Rng& rng,
                              ChangedSettings on_change = ChangedSettings::refuse) {
  const Checkpoint c = Checkpoint::load(path);
  RunResume resume;
  resume.changed_settings = detail::check_settings(c, agent.config(), on_change);
  agent.load(c, Agent::checkpoint_prefix);
  buffer.load(c, "buffer/");
  c.get_rng("rng", rng);
  resume.env_steps = c.integer("env_steps");
  return resume;
}

/// Train a new agent on `env`'s own reward for `steps` env steps; the simple entry point for
/// training experts (`schedule` and `observer` as for `run_agent`). Example:
///
///     udil::Rng rng(0);
///     auto agent = udil::train_agent<udil::Td3<>>(env, {.batch_size = 256}, 100000, rng);
template <OffPolicyAgent Agent, class Env>
Agent train_agent(Env& env, const typename Agent::Config& config, std::uint64_t steps, Rng& rng,
                  const RunSchedule& schedule = {}, const RunObserver& observer = {}) {
  static_assert(check_environment<Env>());  // a sentence naming the missing requirement
  Agent agent(env.observation_dim(), env.action_dim(), config, rng);
  ReplayBuffer<typename Agent::ScalarType> buffer(
      env.observation_dim(), env.action_dim(),
      std::min<Eigen::Index>(config.buffer_capacity, static_cast<Eigen::Index>(steps) + 1));
  run_agent(env, agent, buffer, steps, rng, schedule, observer);
  return agent;
}

}  // namespace udil
