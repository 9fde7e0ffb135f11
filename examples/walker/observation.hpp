#pragma once
/// @file
/// The walkers' observation layout: torso x, torso height, torso angle, the joint angles, then the
/// velocities of the same coordinates in the same order (hopper 12, walker and cheetah 18 values).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "walker/bodies.hpp"

namespace udil::walker {

/// Where each quantity sits in an observation of a body with `joints` actuated joints.
struct ObservationLayout {
  int joints = 0;  ///< Number of actuated joints.

  static constexpr int torso_x = 0;       ///< Torso reference point x, m.
  static constexpr int torso_height = 1;  ///< Torso reference point height above the ground, m.
  static constexpr int torso_angle = 2;   ///< Torso angle, rad, CCW-positive (0 in the nominal pose).
  /// Angle of joint `j` relative to its nominal pose, rad.
  int joint_angle(int j) const { return 3 + j; }
  /// Number of position coordinates (3 + joints).
  int position_dim() const { return 3 + joints; }
  /// Index of the velocity of position coordinate `i` (m/s or rad/s).
  int velocity(int i) const { return position_dim() + i; }
  /// The observation's length (2 * position_dim()).
  int size() const { return 2 * position_dim(); }
};

/// One name per observation entry, e.g. "torso_x", "thigh_angle", "torso_x_velocity".
inline std::vector<std::string> observation_names(const BodySpec& spec) {
  std::vector<std::string> positions = {"torso_x", "torso_height", "torso_angle"};
  for (std::size_t i = 1; i < spec.links.size(); ++i) positions.push_back(spec.links[i].name + "_angle");
  std::vector<std::string> names = positions;
  for (const std::string& p : positions) names.push_back(p + "_velocity");
  return names;
}

/// Whether an entry of `observation_names` is a velocity (its name ends in "_velocity").
inline bool is_velocity_name(const std::string& name) {
  const std::string suffix = "_velocity";
  return name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// g's support (`AffineEncoderConfig::support`: embedding entries x learner entries) in which each
/// embedding entry weighs only the learner's entries of its own kind: a velocity the learner's
/// velocities, a position or angle its positions and angles. Which entry corresponds to which is
/// still g's to learn; only the kinematic kind, which the entries' names give, is fixed.
inline Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> same_kind_support(
    const std::vector<std::string>& learner_names, const std::vector<std::string>& embedded) {
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> support(
      static_cast<Eigen::Index>(embedded.size()), static_cast<Eigen::Index>(learner_names.size()));
  for (std::size_t k = 0; k < embedded.size(); ++k)
    for (std::size_t j = 0; j < learner_names.size(); ++j)
      support(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          is_velocity_name(embedded[k]) == is_velocity_name(learner_names[j]);
  return support;
}

}  // namespace udil::walker
