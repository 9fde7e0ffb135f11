// Must not compile: evaluating a policy on a type without reset(seed); the diagnostic names the
// requirement, as class templates' do.
#include <udil/rl/evaluation.hpp>

#include "no_reset_environment.hpp"

udil::Evaluation score(NoReset& env) {
  return udil::evaluate(env, [](const Eigen::Vector2d& o) { return o; }, 1, 0);
}
