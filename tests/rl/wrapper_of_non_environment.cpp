// Must not compile: a wrapper of a type without reset(seed); the diagnostic names the requirement.
#include <udil/rl/wrappers.hpp>

#include "no_reset_environment.hpp"

udil::FixedHorizon<NoReset> wrapped(NoReset{}, 10);
