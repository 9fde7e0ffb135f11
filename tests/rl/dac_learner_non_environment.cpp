// Must not compile: a DacLearner for a type without reset(seed); the diagnostic names the
// requirement.
#include <udil/rl/dac_learner.hpp>

#include "no_reset_environment.hpp"

std::size_t size_of_learner() { return sizeof(udil::DacLearner<NoReset>); }
