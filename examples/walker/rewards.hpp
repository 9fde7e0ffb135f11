#pragma once
/// @file
/// The expert-training reward of the walkers (issue 6): forward velocity of the torso, minus a
/// control cost, plus a healthy bonus while upright (hopper and walker).

#include <Eigen/Core>
#include <cmath>

#include "walker/bodies.hpp"

namespace udil::walker {

/// The terms of one step's reward; `total()` is what `step` returns.
struct RewardTerms {
  double forward_velocity = 0.0;  ///< (x after - x before) / control_step, m/s.
  double control_cost = 0.0;      ///< control_cost * |a|^2 (a already clipped to [-1, 1]).
  double healthy_bonus = 0.0;     ///< healthy_bonus when upright after the step, else 0.
  /// forward_velocity - control_cost + healthy_bonus.
  double total() const { return forward_velocity - control_cost + healthy_bonus; }
};

/// Whether a torso height (m) and angle (rad) count as upright.
inline bool is_upright(const HealthyRange& range, double height, double angle) {
  return height > range.min_height && height < range.max_height && std::abs(angle) < range.max_angle;
}

/// The reward of one step from the torso x before and after it, the (clipped) action and the
/// torso height and angle after it.
template <class Derived>
RewardTerms expert_reward(const BodySpec& spec, double x_before, double x_after,
                          const Eigen::MatrixBase<Derived>& action, double height_after,
                          double angle_after) {
  RewardTerms r;
  r.forward_velocity = (x_after - x_before) / spec.control_step;
  r.control_cost = spec.control_cost * action.squaredNorm();
  r.healthy_bonus =
      is_upright(spec.healthy, height_after, angle_after) ? spec.healthy_bonus : 0.0;
  return r;
}

}  // namespace udil::walker
