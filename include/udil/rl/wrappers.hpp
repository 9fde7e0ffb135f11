#pragma once
/// @file
/// Environment wrappers for imitation: a fixed horizon (seals: every episode runs the full horizon,
/// so its length leaks no reward information) and DAC's absorbing state (a terminal state becomes
/// an extra "absorbing" state that the learner can be rewarded or penalised for). Neither ever
/// reports `terminated`: a time-limit end is a truncation, and learners bootstrap through it.

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <utility>

namespace udil {

/// What `FixedHorizon` does when the wrapped environment terminates before the horizon.
enum class OnTermination {
  hold,      ///< Repeat the terminal observation with reward 0 until the horizon (seals' default).
  continue_  ///< Keep stepping the wrapped environment (for environments that can go on).
};

/// Runs every episode for exactly `horizon` steps; the last one is reported as truncated.
template <class Env>
class FixedHorizon {
  static_assert(check_environment<Env>(),
                "udil::FixedHorizon<Env>: Env must be a udil::Environment.");

 public:
  using Observation = typename Env::Observation;
  using Action = typename Env::Action;

  /// Wrap `env` with the given horizon (steps per episode, > 0).
  FixedHorizon(Env env, std::int64_t horizon, OnTermination on_termination = OnTermination::hold)
      : env_(std::move(env)), horizon_(horizon), on_termination_(on_termination) {
    if (horizon <= 0)
      throw InvalidArgument("FixedHorizon: the horizon must be positive, got " +
                            std::to_string(horizon));
  }

  /// Observation size (unchanged).
  Eigen::Index observation_dim() const { return env_.observation_dim(); }
  /// Action size (unchanged).
  Eigen::Index action_dim() const { return env_.action_dim(); }

  /// Start an episode.
  Observation reset(std::uint64_t seed) {
    t_ = 0;
    held_ = false;
    last_ = env_.reset(seed);
    return last_;
  }

  /// Advance one step; `terminated` is always false, `truncated` is true exactly at the horizon.
  Step<Observation> step(const Action& action) {
    Step<Observation> s;
    if (held_) {
      s.observation = last_;
      s.reward = 0.0;
    } else {
      s = env_.step(action);
      last_ = s.observation;
      if (s.terminated && on_termination_ == OnTermination::hold) held_ = true;
    }
    ++t_;
    s.terminated = false;
    s.truncated = t_ >= horizon_;
    return s;
  }

  /// The task metric of the wrapped environment (when it has one).
  double task_metric() const requires EnvironmentWithMetric<Env> { return env_.task_metric(); }

  /// Steps per episode.
  std::int64_t horizon() const { return horizon_; }
  /// The wrapped environment.
  Env& inner() { return env_; }
  /// The wrapped environment.
  const Env& inner() const { return env_; }

 private:
  Env env_;
  std::int64_t horizon_;
  OnTermination on_termination_;
  std::int64_t t_ = 0;
  bool held_ = false;
  Observation last_;
};

/// DAC's absorbing state: the observation gains one indicator dimension (0 for real states). When
/// the wrapped environment terminates, the next observation is the absorbing state (all zeros with
/// indicator 1); the episode then stays there, reward 0, until `horizon` steps (then truncated).
/// So expert data recorded through the same wrapper has the same absorbing tail as the learner's.
template <class Env>
class AbsorbingState {
  static_assert(check_environment<Env>(),
                "udil::AbsorbingState<Env>: Env must be a udil::Environment.");

 public:
  using Observation = Eigen::Matrix<double, Eigen::Dynamic, 1>;
  using Action = typename Env::Action;

  /// Wrap `env`; every episode lasts `horizon` steps unless the wrapped environment truncates
  /// first.
  AbsorbingState(Env env, std::int64_t horizon) : env_(std::move(env)), horizon_(horizon) {
    if (horizon <= 0)
      throw InvalidArgument("AbsorbingState: the horizon must be positive, got " +
                            std::to_string(horizon));
  }

  /// Observation size: the wrapped one plus the indicator.
  Eigen::Index observation_dim() const { return env_.observation_dim() + 1; }
  /// Action size (unchanged).
  Eigen::Index action_dim() const { return env_.action_dim(); }

  /// Start an episode.
  Observation reset(std::uint64_t seed) {
    t_ = 0;
    absorbed_ = false;
    return extend(env_.reset(seed));
  }

  /// Advance one step; never `terminated`.
  Step<Observation> step(const Action& action) {
    Step<Observation> s;
    if (absorbed_) {
      s.observation = absorbing_state();
    } else {
      auto inner = env_.step(action);
      s.reward = inner.reward;
      s.truncated = inner.truncated;
      if (inner.terminated) {
        absorbed_ = true;
        s.observation = absorbing_state();
      } else {
        s.observation = extend(inner.observation);
      }
    }
    ++t_;
    s.terminated = false;
    s.truncated = s.truncated || t_ >= horizon_;
    return s;
  }

  /// The absorbing state: zeros with the indicator set.
  Observation absorbing_state() const {
    Observation o = Observation::Zero(observation_dim());
    o(observation_dim() - 1) = 1.0;
    return o;
  }

  /// Whether `observation` is the absorbing state.
  static bool is_absorbing(const Eigen::Ref<const Eigen::VectorXd>& observation) {
    return observation.size() > 0 && observation(observation.size() - 1) == 1.0;
  }

  /// The task metric of the wrapped environment (when it has one).
  double task_metric() const requires EnvironmentWithMetric<Env> { return env_.task_metric(); }

  /// The wrapped environment.
  Env& inner() { return env_; }
  /// The wrapped environment.
  const Env& inner() const { return env_; }

 private:
  Observation extend(const typename Env::Observation& o) const {
    Observation e(observation_dim());
    e.head(o.size()) = o;
    e(o.size()) = 0.0;
    return e;
  }

  Env env_;
  std::int64_t horizon_;
  std::int64_t t_ = 0;
  bool absorbed_ = false;
};

}  // namespace udil
