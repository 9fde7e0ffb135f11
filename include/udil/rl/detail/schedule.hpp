#pragma once
/// @file
/// The learners' periodic events (evaluations, checkpoints), checked at episode ends.

#include <cstdint>

namespace udil::detail {

/// True when `env_steps` has reached `next` (an event every `interval` env steps, 0 = never); then
/// `next` moves to the first multiple of `interval` after `env_steps` (a long episode that passes
/// several multiples makes one event, not several).
inline bool event_due(std::uint64_t env_steps, std::uint64_t interval, std::uint64_t& next) {
  if (interval == 0 || env_steps < next) return false;
  while (next <= env_steps) next += interval;
  return true;
}

}  // namespace udil::detail
