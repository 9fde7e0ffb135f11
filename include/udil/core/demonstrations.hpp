#pragma once
/// @file
/// Expert demonstrations: trajectories of states, with optional actions and rewards.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace udil {

/// One trajectory. `states` has one row per time step (rows = time, columns = state dimensions).
struct Trajectory {
  Eigen::MatrixXd states;   ///< T x state_dim.
  Eigen::MatrixXd actions;  ///< T x action_dim (or T-1 x action_dim), or empty when not recorded.
  Eigen::VectorXd rewards;  ///< One per action, or empty when not recorded.
};

/// A set of demonstration trajectories of one expert, all with the same state dimension.
struct Demonstrations {
  std::vector<Trajectory> trajectories;
  std::string source;  ///< The file they were read from, or a description; used in error messages.

  /// The state dimension (0 when there are no trajectories).
  Eigen::Index state_dim() const {
    return trajectories.empty() ? 0 : trajectories.front().states.cols();
  }
  /// The total number of states over all trajectories.
  Eigen::Index total_states() const {
    Eigen::Index n = 0;
    for (const auto& t : trajectories) n += t.states.rows();
    return n;
  }
};

}  // namespace udil
