#pragma once
/// @file
/// Rollouts of the sweep arena: policies (scripted expert, uniform random), recorded
/// demonstrations and scores.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>

#include <udil/core/demonstrations.hpp>
#include <udil/core/random.hpp>

#include "sweep/environment.hpp"
#include "sweep/experts.hpp"

namespace udil::sweep {

/// Uniform random actions in [-1, 1]^n from a seeded generator.
template <class Body>
class RandomPolicy {
 public:
  using Action = typename SweepEnvironment<Body>::Action;  ///< As the environment's.
  /// A policy whose action stream is fixed by `seed`.
  explicit RandomPolicy(std::uint64_t seed) : rng_(seed) {}
  /// Does nothing (the stream continues across episodes).
  void reset() {}
  /// A fresh random action (the state is ignored).
  Action act(const ArenaState&) {
    return Action(udil::random_action(Action::SizeAtCompileTime, rng_));
  }

 private:
  Rng rng_;
};

/// Adapts any observation -> action callable (e.g. a trained actor network) to the policy
/// interface of `run_episode` and `udil-sweep`'s rendering (`reset()`, `act(ArenaState)`).
template <class Body, class F>
class ObservationPolicy {
 public:
  using Action = typename SweepEnvironment<Body>::Action;  ///< As the environment's.
  /// Wraps `f`, called as `f(observation)` and returning something convertible to Action.
  explicit ObservationPolicy(F f) : f_(std::move(f)) {}
  /// Does nothing (the callable holds no episode state).
  void reset() {}
  /// The callable's action for the observation of `state`.
  Action act(const ArenaState& state) {
    return Action(f_(SweepEnvironment<Body>::observation(state)));
  }

 private:
  F f_;
};

/// Runs one episode of `policy` from `reset(seed)` and returns its trajectory: T + 1 observations
/// (the first included), T actions and T rewards.
template <class Body, class Policy>
Trajectory run_episode(SweepEnvironment<Body>& env, Policy& policy, std::uint64_t seed) {
  constexpr int T = Body::horizon;
  Trajectory t;
  t.states.resize(T + 1, Body::observation_dim);
  t.actions.resize(T, Body::action_dim);
  t.rewards.resize(T);
  t.states.row(0) = env.reset(seed).transpose();
  policy.reset();
  for (int k = 0; k < T; ++k) {
    const auto action = policy.act(env.state());
    const auto step = env.step(action);
    t.actions.row(k) = action.transpose();
    t.rewards(k) = step.reward;
    t.states.row(k + 1) = step.observation.transpose();
  }
  return t;
}

/// `count` scripted-expert demonstrations; episode i starts from `reset(seed + i)`.
template <class Body>
Demonstrations record_demonstrations(int count, std::uint64_t seed, SweepConfig config = {}) {
  SweepEnvironment<Body> env(config);
  ScriptedExpert<Body> expert;
  Demonstrations demos;
  demos.source = "udil-sweep scripted " + std::string(Body::name) + " expert, " +
                 to_string(config.layout) + " layout, seeds " + std::to_string(seed) + ".." +
                 std::to_string(seed + count - 1);
  for (int i = 0; i < count; ++i)
    demos.trajectories.push_back(run_episode(env, expert, seed + static_cast<std::uint64_t>(i)));
  return demos;
}

/// Mean final score of the scripted expert over seeds seed .. seed + count - 1.
template <class Body>
double scripted_score(int count, std::uint64_t seed, SweepConfig config = {}) {
  SweepEnvironment<Body> env(config);
  ScriptedExpert<Body> expert;
  double total = 0.0;
  for (int i = 0; i < count; ++i) {
    run_episode(env, expert, seed + static_cast<std::uint64_t>(i));
    total += env.task_metric();
  }
  return total / count;
}

}  // namespace udil::sweep
