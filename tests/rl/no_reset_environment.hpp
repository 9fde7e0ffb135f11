#pragma once
// A type that has everything udil::Environment asks for except reset(seed), for the compile-fail
// tests: the diagnostic must name that requirement.
#include <udil/core/environment.hpp>

struct NoReset {
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Vector2d;
  Eigen::Index observation_dim() const { return 2; }
  Eigen::Index action_dim() const { return 2; }
  udil::Step<Observation> step(const Action&) { return {}; }
};
