#pragma once
/// @file
/// Scripted experts for the sweep arena. They read the full `ArenaState` (not the observation)
/// and push the blocks into the goal zone one at a time (Longstick: all three at once).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "sweep/arena.hpp"
#include "sweep/bodies.hpp"

namespace udil::sweep {

/// Tuning of the scripted experts (arena units).
struct ExpertConfig {
  double push_until_y =
      0.93;  ///< A block counts as delivered once its centre is above this (zone: 0.866).
  double margin = 0.06;    ///< Clearance kept between the robot and blocks it drives past.
  double standoff = 0.06;  ///< Gap between robot and block where the robot turns to face the block.
  double align_tolerance = 0.08;  ///< Heading error (rad) accepted before pushing.
  bool low_travel = false;        ///< Travel sideways low enough to clear the row in any heading.
  bool reverse_outward =
      false;         ///< Drive backward toward a side wall (keeps the Gripper's fingers off it).
  bool grip = true;  ///< Gripper: close the fingers while pushing.
};

/// The tuned configuration for each body (chosen on seeds 0-99 of TestLayout; docs/sweep.md).
template <class Body>
constexpr ExpertConfig default_expert_config() {
  if constexpr (Body::has_fingers) {
    return {.push_until_y = 0.88,
            .margin = 0.03,
            .standoff = 0.22,
            .align_tolerance = 0.08,
            .low_travel = true,
            .reverse_outward = true,
            .grip = true};
  } else if constexpr (Body::width < 0.5) {
    return {.push_until_y = 0.88,
            .margin = 0.03,
            .standoff = 0.06,
            .align_tolerance = 0.08,
            .low_travel = false,
            .grip = false};
  } else if constexpr (Body::width < 1.0) {
    return {.push_until_y = 0.88,
            .margin = 0.14,
            .standoff = 0.14,
            .align_tolerance = 0.08,
            .low_travel = false,
            .grip = false};
  } else {
    return {.push_until_y = 0.93,
            .margin = 0.06,
            .standoff = 0.06,
            .align_tolerance = 0.08,
            .low_travel = false,
            .grip = false};
  }
}

namespace detail {

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a <= 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

/// The heading angle (0 = +y) that points along `d`.
inline double heading_of(const Eigen::Vector2d& d) { return std::atan2(-d.x(), d.y()); }

/// Which way the robot may drive toward a target.
enum class Gear {
  forward,  ///< Forward only.
  either,   ///< Forward or backward, whichever needs less turning.
  reverse,  ///< Backward only (keeps the front, e.g. the Gripper's fingers, away from a wall).
};

/// (a0, a1) for driving toward `target` in `gear`. Turning comes first: the robot only drives
/// when roughly facing its direction of travel.
inline std::array<double, 2> drive_to(const Pose& robot, const Eigen::Vector2d& target, Gear gear) {
  const Eigen::Vector2d d = target - robot.position;
  const double distance = d.norm();
  double error = wrap_angle(heading_of(d) - robot.angle);
  double direction = 1.0;
  if (gear == Gear::reverse || (gear == Gear::either && std::abs(error) > 0.5 * std::numbers::pi)) {
    error = wrap_angle(error + std::numbers::pi);
    direction = -1.0;
  }
  // a1 is a relative target angle reached in one env step (bodies.hpp): steer by the error.
  const double turn = std::clamp(error, -1.0, 1.0);
  const double alignment = std::max(0.0, std::cos(error));
  const double speed = std::abs(error) > 0.9
                           ? 0.0
                           : std::min(drive::max_speed, 8.0 * distance) * alignment * alignment;
  return {direction * speed, turn};
}

/// (a0, a1) for turning on the spot to `angle`.
inline std::array<double, 2> turn_to(const Pose& robot, double angle) {
  return {0.0, std::clamp(wrap_angle(angle - robot.angle), -1.0, 1.0)};
}

}  // namespace detail

/// A scripted expert for robot `Body`: `reset()` at the start of each episode, then `act(state)`
/// each step. Deterministic (no randomness).
template <class Body>
class ScriptedExpert {
 public:
  using Action =
      Eigen::Matrix<double, Body::action_dim, 1>;  ///< As SweepEnvironment<Body>::Action.

  /// An expert with the given tuning.
  explicit ScriptedExpert(ExpertConfig config = default_expert_config<Body>()) : config_(config) {}

  /// Forget the plan (call at every env reset).
  void reset() {
    planned_ = false;
    phase_ = Phase::approach;
    current_ = 0;
  }

  /// The action for `state`.
  Action act(const ArenaState& state) {
    if (!planned_) plan(state);
    std::array<double, 2> command{0.0, 0.0};
    if constexpr (sweeps_all())
      command = act_sweep_all(state);
    else
      command = act_one_by_one(state);
    Action a;
    a(0) = command[0];
    a(1) = command[1];
    if constexpr (Body::has_fingers) a(2) = config_.grip && phase_ == Phase::push ? 1.0 : -1.0;
    return a;
  }

 private:
  enum class Phase { approach, align, push, retreat };

  // How far up the robot reaches while it turns from heading up to sideways (for clearances):
  // the Gripper's fingertips at 45 degrees, a stick's half diagonal.
  static constexpr double reach() {
    if constexpr (Body::has_fingers)
      return (Body::root_y + Body::upper_arm_length + Body::forearm_length) * std::numbers::sqrt2 /
             2.0;
    else
      return 0.5 * std::hypot(Body::width, Body::depth);
  }
  // How far the robot reaches behind or beside its centre (the front may reach further).
  static constexpr double side_reach() {
    if constexpr (Body::has_fingers)
      return Body::radius;
    else
      return 0.5 * std::hypot(Body::width, Body::depth);
  }
  // Distance from the robot's centre to the block's centre when pushing it.
  static constexpr double contact_offset() {
    if constexpr (Body::has_fingers)
      return Body::radius + 0.5 * arena::block_side;
    else
      return 0.5 * Body::depth + 0.5 * arena::block_side;
  }

  // A stick wider than the block row pushes all blocks at once.
  static constexpr bool sweeps_all() {
    if constexpr (Body::has_fingers)
      return false;
    else
      return Body::width > 1.0;
  }

  void plan(const ArenaState& state) {
    planned_ = true;
    // Visit the blocks from one end of the row to the other, starting at the end nearer the robot.
    std::array<int, 3> idx{0, 1, 2};
    std::sort(idx.begin(), idx.end(), [&](int a, int b) {
      return state.blocks[a].position.x() < state.blocks[b].position.x();
    });
    const double rx = state.robot.position.x();
    if (std::abs(state.blocks[idx[2]].position.x() - rx) <
        std::abs(state.blocks[idx[0]].position.x() - rx))
      std::reverse(idx.begin(), idx.end());
    order_ = idx;
  }

  double row_y(const ArenaState& state) const {
    double y = 10.0;
    for (const auto& b : state.blocks)
      if (b.position.y() < config_.push_until_y) y = std::min(y, b.position.y());
    return y;
  }

  std::array<double, 2> act_one_by_one(const ArenaState& state) {
    while (current_ < 3 && state.blocks[order_[current_]].position.y() >= config_.push_until_y) {
      ++current_;
      phase_ = Phase::retreat;
    }
    if (current_ >= 3) return {0.0, 0.0};
    const Pose& robot = state.robot;
    const Eigen::Vector2d block = state.blocks[order_[current_]].position;
    if (phase_ == Phase::retreat) {
      // Back down the (now empty) column until the robot clears the remaining row.
      const double clear_y = row_y(state) - 0.5 * arena::block_side - side_reach() - config_.margin;
      if (robot.position.y() > clear_y + 0.03)
        return detail::drive_to(robot, {robot.position.x(), clear_y}, detail::Gear::either);
      phase_ = Phase::approach;
    }
    if (phase_ == Phase::approach) {
      Eigen::Vector2d target(block.x(), block.y() - contact_offset() - config_.standoff);
      const double x_limit = arena::wall_inner - side_reach() - 0.02;  // room to turn beside a wall
      target.x() = std::clamp(target.x(), -x_limit, x_limit);
      // Optionally travel sideways low enough to clear the row in any heading (the Gripper's
      // fingers sweep wide when it turns); the last stretch is then straight up.
      const double clear_y = row_y(state) - 0.5 * arena::block_side - reach() - config_.margin;
      // Driving backward toward a side wall leaves the front facing the centre, free to turn up.
      const bool outward =
          std::abs(target.x()) > 0.5 && std::abs(target.x()) > std::abs(robot.position.x()) + 0.1;
      const auto gear =
          config_.reverse_outward && outward ? detail::Gear::reverse : detail::Gear::either;
      if (config_.low_travel && std::abs(target.x() - robot.position.x()) > 0.05 &&
          robot.position.y() > clear_y + 0.03)
        return detail::drive_to(robot, {target.x(), std::min(clear_y, target.y())}, gear);
      if ((target - robot.position).norm() > 0.05) return detail::drive_to(robot, target, gear);
      phase_ = Phase::align;
    }
    if (phase_ == Phase::align) {
      const double heading = detail::heading_of(block - robot.position);
      if (std::abs(detail::wrap_angle(heading - robot.angle)) > config_.align_tolerance)
        return detail::turn_to(robot, heading);
      phase_ = Phase::push;
    }
    // Push: aim above the block, so it stays in front of the robot.
    const Eigen::Vector2d aim(block.x(), block.y() + 0.3);
    const double error = detail::wrap_angle(detail::heading_of(aim - robot.position) - robot.angle);
    return {drive::max_speed, std::clamp(error, -1.0, 1.0)};
  }

  std::array<double, 2> act_sweep_all(const ArenaState& state) {
    const Pose& robot = state.robot;
    double x_min = 10.0, x_max = -10.0, y_min = 10.0;
    bool all_done = true;
    for (const auto& b : state.blocks) {
      x_min = std::min(x_min, b.position.x());
      x_max = std::max(x_max, b.position.x());
      y_min = std::min(y_min, b.position.y());
      all_done = all_done && b.position.y() >= config_.push_until_y;
    }
    if (all_done) return {0.0, 0.0};
    // Keep the stick's ends off the side walls: wall friction would twist it.
    const double x_limit = arena::wall_inner - 0.5 * Body::width - 0.22;
    const double centre_x = std::clamp(0.5 * (x_min + x_max), -x_limit, x_limit);
    if (phase_ == Phase::approach) {
      const Eigen::Vector2d target(centre_x, y_min - contact_offset() - 0.15);
      if (robot.position.y() < target.y() - 0.03 && std::abs(robot.position.x() - centre_x) > 0.03)
        return detail::drive_to(robot, target, detail::Gear::forward);
      phase_ = Phase::align;
    }
    if (phase_ == Phase::align) {
      if (std::abs(robot.angle) > config_.align_tolerance) return detail::turn_to(robot, 0.0);
      phase_ = Phase::push;
    }
    double heading = detail::heading_of(Eigen::Vector2d(centre_x - robot.position.x(), 0.8));
    // Near the top, tilt the stick so its lagging end (the side of the unfinished blocks) moves up.
    double lagging = 0.0;
    for (const auto& b : state.blocks)
      if (b.position.y() < config_.push_until_y) lagging += b.position.x() - robot.position.x();
    if (robot.position.y() > 0.5) heading += lagging < 0.0 ? -0.2 : 0.2;
    return {drive::max_speed, std::clamp(detail::wrap_angle(heading - robot.angle), -1.0, 1.0)};
  }

  ExpertConfig config_;
  bool planned_ = false;
  Phase phase_ = Phase::approach;
  int current_ = 0;
  std::array<int, 3> order_{0, 1, 2};
};

}  // namespace udil::sweep
