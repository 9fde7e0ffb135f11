// Must not compile: training a new agent on a type without reset(seed); the diagnostic names the
// requirement.
#include <udil/rl/off_policy.hpp>
#include <udil/rl/td3.hpp>

#include "no_reset_environment.hpp"

udil::Td3<> train(NoReset& env, udil::Rng& rng) {
  return udil::train_agent<udil::Td3<>>(env, {}, 100, rng);
}
