#pragma once
/// @file
/// The state observation of the sweep arena, in X-Magical's order:
/// robot x, y | block x0, y0, x1, y1, x2, y2 | cos, sin of the heading |
/// 3 x |robot - block_i| / D_MAX | 3 x |y_i - 1| / D_MAX | (Gripper) finger opening.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sweep/arena.hpp"

namespace udil::sweep {

/// Indices of the observation's entries (the same for every body; `finger_opening` only exists
/// for the Gripper).
namespace obs_index {
inline constexpr int robot_x = 0;      ///< Robot x.
inline constexpr int robot_y = 1;      ///< Robot y.
inline constexpr int block_x0 = 2;     ///< Block i's x is at block_x0 + 2 i, its y one further.
inline constexpr int cos_heading = 8;  ///< cos(theta).
inline constexpr int sin_heading = 9;  ///< sin(theta).
inline constexpr int robot_block_dist0 = 10;  ///< |robot - block_i| / D_MAX at 10 + i.
inline constexpr int goal_dist0 = 13;         ///< |y_i - 1| / D_MAX at 13 + i.
inline constexpr int finger_opening = 16;     ///< Gripper: clip(deg(theta_L - theta_R) / 45, 0, 1).
}  // namespace obs_index

/// Writes the observation of `state` into `out` (16 entries, or 17 when `with_fingers`).
template <class Derived>
void write_observation(const ArenaState& state, bool with_fingers,
                       Eigen::MatrixBase<Derived>& out) {
  const Eigen::Vector2d& r = state.robot.position;
  out(obs_index::robot_x) = r.x();
  out(obs_index::robot_y) = r.y();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& b = state.blocks[i].position;
    out(obs_index::block_x0 + 2 * i) = b.x();
    out(obs_index::block_x0 + 2 * i + 1) = b.y();
    out(obs_index::robot_block_dist0 + i) = (r - b).norm() / arena::d_max;
    out(obs_index::goal_dist0 + i) = std::abs(b.y() - arena::dense_goal_y) / arena::d_max;
  }
  out(obs_index::cos_heading) = std::cos(state.robot.angle);
  out(obs_index::sin_heading) = std::sin(state.robot.angle);
  if (with_fingers) {
    const double degrees = (state.finger_left - state.finger_right) * 180.0 / std::numbers::pi;
    out(obs_index::finger_opening) = std::clamp(degrees / 45.0, 0.0, 1.0);
  }
}

}  // namespace udil::sweep
