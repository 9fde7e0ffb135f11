// Must not compile: the goal-distance reward around a type without reset(seed); the diagnostic
// names the requirement.
#include <udil/baselines/goal_distance.hpp>

#include "../rl/no_reset_environment.hpp"

struct Identity {
  Eigen::VectorXd operator()(const Eigen::Vector2d& o) const { return o; }
};

std::size_t size_of_wrapper() { return sizeof(udil::GoalDistanceEnvironment<NoReset, Identity>); }
