#pragma once
/// @file
/// Side-view drawing of a walker with the shared cairo canvas (examples/common/render.hpp): the
/// ground with a 1 m grid, each capsule as a rounded bar, joints as dots.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "common/render.hpp"
#include "walker/environment.hpp"

namespace udil::walker {

/// How a walker picture is framed and sized.
struct DrawOptions {
  int width = 640;           ///< Image width, pixels.
  int height = 320;          ///< Image height, pixels.
  double view_width = 4.0;   ///< World width shown, m (centred on the torso x).
  double ground_depth = 0.3; ///< Ground shown below y = 0, m.
};

/// Draws the body in `poses` (from `link_poses()` or `forward_kinematics`) on a new canvas,
/// centred on the torso, with `caption` in the top-left corner.
inline examples::Canvas draw_walker(const BodySpec& spec, const std::vector<LinkPose>& poses,
                                    const DrawOptions& options = {}, const std::string& caption = "") {
  if (poses.size() != spec.links.size())
    throw InvalidArgument("walker::draw_walker: " + std::to_string(poses.size()) +
                          " poses for body '" + spec.name + "' with " +
                          std::to_string(spec.links.size()) + " links");
  const double cx = poses[0].origin.x();
  const double view_height = options.view_width * options.height / options.width;
  examples::Canvas canvas(options.width, options.height,
                          {cx - 0.5 * options.view_width, cx + 0.5 * options.view_width,
                           -options.ground_depth, view_height - options.ground_depth});
  canvas.clear({0.93, 0.95, 0.98});
  const double left = cx - 0.5 * options.view_width, right = cx + 0.5 * options.view_width;
  const std::vector<Eigen::Vector2d> ground = {
      {left, -options.ground_depth}, {right, -options.ground_depth}, {right, 0.0}, {left, 0.0}};
  canvas.fill_polygon(ground, {0.55, 0.5, 0.42});
  // Grid ticks every metre so motion is visible even though the view follows the torso.
  for (double x = std::ceil(left); x <= right; x += 1.0)
    canvas.line({x, 0.0}, {x, -0.5 * options.ground_depth}, {0.3, 0.27, 0.22}, 2.0);
  const examples::Color limb{0.2, 0.35, 0.7}, torso_colour{0.75, 0.25, 0.2}, joint{0.1, 0.1, 0.1};
  for (std::size_t i = 0; i < spec.links.size(); ++i) {
    for (const Capsule& c : spec.links[i].capsules) {
      const auto [a, b] = capsule_in_world(spec.links[i], poses[i], c);
      const Eigen::Vector2d d = b - a;
      const examples::Color& colour = i == 0 ? torso_colour : limb;
      canvas.fill_polygon(examples::rectangle_corners(0.5 * (a + b), d.norm(), 2.0 * c.radius,
                                                      std::atan2(d.y(), d.x())),
                          colour);
      canvas.fill_circle(a, c.radius, colour);
      canvas.fill_circle(b, c.radius, colour);
    }
    if (i > 0) canvas.fill_circle(poses[i].origin, 0.02, joint);
  }
  if (!caption.empty()) canvas.text(8.0, 20.0, caption, 14.0, {0.1, 0.1, 0.1});
  return canvas;
}

/// Draws the state in observation `o` (layout: ObservationLayout) of a body.
inline examples::Canvas draw_observation(const BodySpec& spec, const Eigen::Ref<const Eigen::VectorXd>& o,
                                         const DrawOptions& options = {}, const std::string& caption = "") {
  const ObservationLayout lay{spec.joint_count()};
  if (o.size() != lay.size())
    throw InvalidArgument("walker::draw_observation: observation of length " + std::to_string(o.size()) +
                          " for body '" + spec.name + "', expected " + std::to_string(lay.size()));
  const Eigen::VectorXd q = o.segment(3, spec.joint_count());
  return draw_walker(spec,
                     forward_kinematics(spec, o(ObservationLayout::torso_x),
                                        o(ObservationLayout::torso_height),
                                        o(ObservationLayout::torso_angle), q),
                     options, caption);
}

}  // namespace udil::walker
