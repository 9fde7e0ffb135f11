#pragma once
/// @file
/// The cross-domain toy: the same point-mass task, but the learner observes the expert's state
/// permuted, negated and scaled, interleaved with distractor dimensions that it cannot influence:
/// observation = (-2 y, d1, 0.5 x, d2), where d1, d2 follow independent AR(1) processes. An
/// imitation learner must find the map back to the expert's (x, y) to use its demonstrations.

#include "point_mass.hpp"

#include <udil/core/environment.hpp>
#include <udil/core/random.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace udil::toy {

/// The cross-domain toy's task: point-mass reaching with the goal at (1, 1).
inline PointMass::Config off_origin_point_mass() {
  PointMass::Config c;
  c.goal = Eigen::Vector2d(1.0, 1.0);
  return c;
}

/// Point-mass reaching seen through a permuted, negated, scaled observation with distractors.
class CrossDomainPointMass {
 public:
  using Observation = Eigen::Vector4d;
  using Action = Eigen::Vector2d;

  /// Distractor dynamics: d' = persistence * d + noise * N(0, 1).
  struct Config {
    /// The underlying reaching task. Its goal is off the origin so that a collapsed encoder
    /// (g = 0) lands outside the expert's support instead of on its goal.
    PointMass::Config task = off_origin_point_mass();
    double persistence = 0.8;  ///< AR(1) coefficient of the distractors.
    double noise = 0.4;        ///< AR(1) innovation standard deviation of the distractors.
  };

  /// A task with the default settings.
  CrossDomainPointMass() = default;
  /// A task with the given settings.
  explicit CrossDomainPointMass(const Config& config) : config_(config), env_(config.task) {}

  /// 4.
  Eigen::Index observation_dim() const { return 4; }
  /// 2.
  Eigen::Index action_dim() const { return 2; }

  /// Start an episode (position and distractors drawn from `seed`).
  Observation reset(std::uint64_t seed) {
    const auto p = env_.reset(seed);
    rng_.reseed(seed ^ 0x5bd1e995u);
    const double stationary =
        config_.noise / std::sqrt(1.0 - config_.persistence * config_.persistence);
    d_ = Eigen::Vector2d(stationary * rng_.normal(), stationary * rng_.normal());
    return observe(p);
  }

  /// Step the underlying task and the distractors.
  Step<Observation> step(const Action& action) {
    const auto s = env_.step(action);
    d_ = config_.persistence * d_ + config_.noise * Eigen::Vector2d(rng_.normal(), rng_.normal());
    return {observe(s.observation), s.reward, s.terminated, s.truncated};
  }

  /// The underlying task's metric.
  double task_metric() const { return env_.task_metric(); }

  /// The learner's view of an expert state (x, y) with given distractors.
  static Observation observe(const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
    return Observation(-2.0 * p.y(), d.x(), 0.5 * p.x(), d.y());
  }

  /// The underlying task (its position is the expert-domain state).
  const PointMass& task() const { return env_; }

 private:
  Observation observe(const Eigen::Vector2d& p) const { return observe(p, d_); }

  Config config_;
  PointMass env_{config_.task};
  Rng rng_;
  Eigen::Vector2d d_ = Eigen::Vector2d::Zero();
};

static_assert(check_environment<CrossDomainPointMass>());

}  // namespace udil::toy
