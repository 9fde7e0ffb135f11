#pragma once
/// @file
/// The cross-domain toy: the same point-mass task, but the learner observes the expert's state
/// through a linear view V, interleaved with distractor dimensions that it cannot influence:
/// observation = ((V p)_1, d1, (V p)_2, d2), where d1, d2 follow independent AR(1) processes, and
/// its actions reach the task through a linear map A. By default V permutes, negates and scales,
/// (-2 y, 0.5 x), and A is the identity; `rotated_view()` mixes the coordinates instead. An
/// imitation learner must find the map back to the expert's (x, y) to use its demonstrations.

#include "point_mass.hpp"

#include <udil/core/environment.hpp>
#include <udil/core/random.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <numbers>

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
    /// The learner's view V of the expert-domain position (invertible).
    Eigen::Matrix2d view = (Eigen::Matrix2d() << 0.0, -2.0, 0.5, 0.0).finished();
    /// The map A from the learner's action to the task's (the task clips the result to [-1, 1]).
    Eigen::Matrix2d action_map = Eigen::Matrix2d::Identity();
  };

  /// A view that mixes the coordinates: V = R(50 deg) diag(1.5, 0.75), and actions through
  /// R(-30 deg). No entry of V is zero, so no permutation or scaling of the axes undoes it.
  static Config rotated_view() {
    const auto rotation = [](double degrees) {
      const double r = degrees * std::numbers::pi / 180.0;
      return (Eigen::Matrix2d() << std::cos(r), -std::sin(r), std::sin(r), std::cos(r)).finished();
    };
    Config c;
    c.view = rotation(50.0) * Eigen::Vector2d(1.5, 0.75).asDiagonal();
    c.action_map = rotation(-30.0);
    return c;
  }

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
    const auto s = env_.step(config_.action_map * action);
    d_ = config_.persistence * d_ + config_.noise * Eigen::Vector2d(rng_.normal(), rng_.normal());
    return {observe(s.observation), s.reward, s.terminated, s.truncated};
  }

  /// The underlying task's metric.
  double task_metric() const { return env_.task_metric(); }

  /// The learner's view of an expert state (x, y) with given distractors.
  Observation observe(const Eigen::Vector2d& p, const Eigen::Vector2d& d) const {
    const Eigen::Vector2d v = config_.view * p;
    return Observation(v.x(), d.x(), v.y(), d.y());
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
