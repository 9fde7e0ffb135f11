#pragma once
/// @file
/// Evaluation: deterministic rollouts of a policy, scored by the environment's task metric (or the
/// episode return when it has none), summarised as mean and standard error over N episodes.

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>

#include <cmath>
#include <concepts>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

namespace udil {

/// Scores of N evaluation episodes and their summary.
struct Evaluation {
  std::vector<double> values;   ///< One score per episode, in episode order.
  double mean = 0.0;            ///< Mean score.
  double standard_error = 0.0;  ///< Sample standard deviation / sqrt(N) (0 for N = 1).
};

/// One point of a learner's learning curve.
struct EvaluationPoint {
  std::uint64_t env_steps = 0;  ///< Env steps when it was taken.
  double mean = 0.0;            ///< Mean score over the evaluation episodes.
  double standard_error = 0.0;  ///< Its standard error.
  bool operator==(const EvaluationPoint&) const = default;
};

/// Mean and standard error of `values` (at least one value).
inline Evaluation summarise(std::vector<double> values) {
  if (values.empty()) throw InvalidArgument("summarise: no values");
  Evaluation e;
  const auto n = static_cast<double>(values.size());
  e.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - e.mean) * (v - e.mean);
    e.standard_error = std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  }
  e.values = std::move(values);
  return e;
}

/// A callable mapping an observation to an action.
template <class P, class Env>
concept PolicyFor = Environment<Env> && requires(P& p, const typename Env::Observation& o) {
  { p(o) } -> std::convertible_to<typename Env::Action>;
};

/// A callable mapping an observation and its step in the episode (0 at the reset) to an action:
/// a policy that sees the time.
template <class P, class Env>
concept TimedPolicyFor = Environment<Env> &&
    requires(P& p, const typename Env::Observation& o, std::int64_t t) {
  { p(o, t) } -> std::convertible_to<typename Env::Action>;
};

/// Run `episodes` episodes with the deterministic `policy`; episode i is reset with seed
/// `seed + i`. An episode ends when the environment terminates or truncates, or after `max_steps`.
/// The score is `task_metric()` at the episode's end if the environment has one, else the return.
/// A policy callable only as policy(observation, step) gets each observation's step too.
template <class Env, class Policy>
Evaluation evaluate(Env& env, Policy&& policy, int episodes, std::uint64_t seed,
                    std::int64_t max_steps = 1'000'000) {
  static_assert(check_environment<Env>());  // a sentence naming the missing requirement
  static_assert(!Environment<Env> || PolicyFor<Policy, Env> || TimedPolicyFor<Policy, Env>,
                "udil::evaluate: the policy must be callable as policy(observation) or "
                "policy(observation, step) and return something convertible to the environment's "
                "Action.");
  if constexpr (!(Environment<Env> && (PolicyFor<Policy, Env> || TimedPolicyFor<Policy, Env>))) {
    return Evaluation{};  // the assertion above has said what is missing
  } else {
    if (episodes <= 0)
      throw InvalidArgument("evaluate: episodes must be positive, got " + std::to_string(episodes));
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(episodes));
    for (int i = 0; i < episodes; ++i) {
      typename Env::Observation o = env.reset(seed + static_cast<std::uint64_t>(i));
      double episode_return = 0.0;
      for (std::int64_t t = 0; t < max_steps; ++t) {
        auto s = [&] {
          if constexpr (PolicyFor<Policy, Env>)
            return env.step(policy(o));
          else
            return env.step(policy(o, t));
        }();
        episode_return += s.reward;
        o = std::move(s.observation);
        if (s.terminated || s.truncated) break;
      }
      if constexpr (EnvironmentWithMetric<Env>)
        values.push_back(env.task_metric());
      else
        values.push_back(episode_return);
    }
    return summarise(std::move(values));
  }
}

}  // namespace udil
