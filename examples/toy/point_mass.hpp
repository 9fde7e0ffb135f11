#pragma once
/// @file
/// Point-mass reaching: a small continuous-control task for fast end-to-end tests. The state is the
/// position (x, y); an action a in [-1, 1]^2 moves it by step_size * a toward a fixed goal.

#include <udil/core/environment.hpp>
#include <udil/core/random.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace udil::toy {

/// Point-mass reaching with reward -||position - goal|| after each step and a fixed episode length.
class PointMass {
 public:
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Vector2d;

  /// Settings of the task.
  struct Config {
    double step_size = 0.1;                          ///< Distance moved by a unit action per step.
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();  ///< The target position.
    double start_radius_min = 0.5;  ///< Episodes start uniformly in an annulus around the goal ...
    double start_radius_max = 1.0;  ///< ... with these radii.
    std::int64_t horizon = 15;      ///< Steps per episode (then truncated; never terminated).
  };

  /// A task with the default settings.
  PointMass() = default;
  /// A task with the given settings.
  explicit PointMass(const Config& config) : config_(config) {}

  /// 2.
  Eigen::Index observation_dim() const { return 2; }
  /// 2.
  Eigen::Index action_dim() const { return 2; }

  /// Start at a random point of the annulus around the goal, drawn from `seed`.
  Observation reset(std::uint64_t seed) {
    Rng rng(seed);
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double r2min = config_.start_radius_min * config_.start_radius_min;
    const double r2max = config_.start_radius_max * config_.start_radius_max;
    const double radius = std::sqrt(rng.uniform(r2min, r2max));
    position_ = config_.goal + Observation(radius * std::cos(angle), radius * std::sin(angle));
    initial_distance_ = radius;
    t_ = 0;
    return position_;
  }

  /// Move by step_size * clip(action, -1, 1).
  Step<Observation> step(const Action& action) {
    position_ += config_.step_size * action.cwiseMax(-1.0).cwiseMin(1.0);
    ++t_;
    return {position_, -(position_ - config_.goal).norm(), false, t_ >= config_.horizon};
  }

  /// 1 - final distance / initial distance: 1 at the goal, 0 for no progress.
  double task_metric() const { return 1.0 - (position_ - config_.goal).norm() / initial_distance_; }

  /// The current position.
  const Observation& position() const { return position_; }

  /// The scripted expert: straight toward the goal at the constant speed that arrives there at the
  /// last step (the action's norm is at most 1). It never stands still, so no expert transition
  /// has z' = z, and every part of the path is equally represented in its demonstrations; an expert
  /// that slows down near the goal fills them with nearly static transitions, which a collapsed,
  /// rank-one encoder imitates well enough to stall learning (see docs/rl.md).
  Action expert_action(const Observation& position) const {
    const auto remaining = static_cast<double>(std::max<std::int64_t>(config_.horizon - t_, 1));
    Action a = (config_.goal - position) / (config_.step_size * remaining);
    const double n = a.norm();
    if (n > 1.0) a /= n;
    return a;
  }

 private:
  Config config_;
  Observation position_ = Observation::Zero();
  double initial_distance_ = 1.0;
  std::int64_t t_ = 0;
};

static_assert(check_environment<PointMass>());
static_assert(EnvironmentWithMetric<PointMass>);

}  // namespace udil::toy
