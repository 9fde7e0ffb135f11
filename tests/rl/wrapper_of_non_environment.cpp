// Must not compile: a wrapper of a type without reset(seed); the diagnostic names the requirement.
#include <udil/rl/wrappers.hpp>

struct NoReset {
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Vector2d;
  Eigen::Index observation_dim() const { return 2; }
  Eigen::Index action_dim() const { return 2; }
  udil::Step<Observation> step(const Action&) { return {}; }
};

udil::FixedHorizon<NoReset> wrapped(NoReset{}, 10);
