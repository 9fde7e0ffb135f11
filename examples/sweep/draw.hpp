#pragma once
/// @file
/// A top-down picture of a sweep arena state on a `udil::examples::Canvas`.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "common/render.hpp"
#include "sweep/arena.hpp"
#include "sweep/bodies.hpp"

namespace udil::sweep {

/// The world rectangle that shows the arena and its walls.
inline examples::WorldView arena_view() {
  const double e = arena::wall_inner + 0.08;
  return {.x_min = -e, .x_max = e, .y_min = -e, .y_max = e};
}

namespace detail {

inline Eigen::Vector2d body_to_world(const Pose& pose, const Eigen::Vector2d& local) {
  const double c = std::cos(pose.angle), s = std::sin(pose.angle);
  return pose.position +
         Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

}  // namespace detail

/// Draws `state` for robot `Body`; `caption` (e.g. "step 12  score 0.67") goes in the top-left.
template <class Body>
void draw_state(examples::Canvas& canvas, const ArenaState& state,
                const std::string& caption = "") {
  using examples::Color;
  const Color floor{0.93, 0.93, 0.90}, wall{0.35, 0.35, 0.38}, goal{0.75, 0.90, 0.75};
  const Color block_out{0.85, 0.45, 0.25}, block_in{0.20, 0.60, 0.30}, robot{0.25, 0.40, 0.75};
  const Color outline{0.1, 0.1, 0.1};
  canvas.clear(wall);
  const double w = arena::wall_inner;
  canvas.fill_polygon(examples::rectangle_corners({0, 0}, 2 * w, 2 * w, 0.0), floor);
  canvas.fill_polygon(examples::rectangle_corners({0.0, 0.5 * (arena::goal_y_min + w)}, 2 * w,
                                                  w - arena::goal_y_min, 0.0),
                      goal);
  for (const auto& b : state.blocks) {
    const auto corners =
        examples::rectangle_corners(b.position, arena::block_side, arena::block_side, b.angle);
    canvas.fill_polygon(corners, block_in_goal(b) ? block_in : block_out);
    canvas.stroke_polygon(corners, outline, 1.0);
  }
  const Pose& r = state.robot;
  if constexpr (Body::has_fingers) {
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const Pose finger{detail::body_to_world(r, {sign * Body::root_x, Body::root_y}),
                        r.angle + (side == 0 ? state.finger_left : state.finger_right)};
      const double L = Body::upper_arm_length, F = Body::forearm_length, t = Body::forearm_tilt;
      const Eigen::Vector2d tip(-sign * std::sin(t) * F, L + std::cos(t) * F);
      const auto arm = examples::rectangle_corners(detail::body_to_world(finger, {0, 0.5 * L}),
                                                   Body::finger_width, L, finger.angle);
      const auto fore = examples::rectangle_corners(
          detail::body_to_world(finger, 0.5 * (Eigen::Vector2d(0, L) + tip)), Body::finger_width, F,
          finger.angle + sign * t);
      canvas.fill_polygon(arm, robot);
      canvas.fill_polygon(fore, robot);
      canvas.stroke_polygon(arm, outline, 1.0);
      canvas.stroke_polygon(fore, outline, 1.0);
    }
    canvas.fill_circle(r.position, Body::radius, robot);
    canvas.stroke_circle(r.position, Body::radius, outline, 1.0);
  } else {
    const auto corners = examples::rectangle_corners(r.position, Body::width, Body::depth, r.angle);
    canvas.fill_polygon(corners, robot);
    canvas.stroke_polygon(corners, outline, 1.0);
  }
  // Heading marker.
  canvas.line(r.position, r.position + 0.12 * heading_vector(r.angle), {1, 1, 1}, 2.0);
  if (!caption.empty()) canvas.text(8, 18, caption, 14, {1, 1, 1});
}

}  // namespace udil::sweep
