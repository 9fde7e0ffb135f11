// Must not compile: running an agent on a type without reset(seed); the diagnostic names the
// requirement, as class templates' do.
#include <udil/rl/off_policy.hpp>
#include <udil/rl/td3.hpp>

#include "no_reset_environment.hpp"

std::uint64_t run(NoReset& env, udil::Td3<>& agent, udil::ReplayBuffer<float>& buffer,
                  udil::Rng& rng) {
  return udil::run_agent(env, agent, buffer, 100, rng);
}
