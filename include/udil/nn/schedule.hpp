#pragma once
/// @file
/// Learning-rate schedules: value(step) gives the rate to pass to Adam::set_learning_rate.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <udil/core/errors.hpp>

namespace udil::nn {

/// A schedule maps a step count (env steps or updates, as the caller decides) to a learning rate.
template <class S>
concept LearningRateSchedule = requires(const S& s, std::int64_t step) {
  { s.value(step) } -> std::convertible_to<double>;
};

/// The same rate at every step.
struct ConstantSchedule {
  double rate = 1e-3;  ///< the learning rate
  /// The rate at `step` (always `rate`).
  double value(std::int64_t /*step*/) const noexcept { return rate; }
};

/// rate = initial * factor^floor(step / interval) (DAC halves the actor's rate every 1e5 env steps).
struct StepDecaySchedule {
  double initial = 1e-3;           ///< rate before the first decay
  double factor = 0.5;             ///< multiplier per interval (DAC: 0.5)
  std::int64_t interval = 100000;  ///< steps between decays (DAC: 1e5 env steps), > 0
  /// The rate at `step` (negative steps count as 0).
  double value(std::int64_t step) const {
    if (interval <= 0)
      throw InvalidArgument("udil::nn::StepDecaySchedule::interval: must be > 0, got " + std::to_string(interval));
    return initial * std::pow(factor, static_cast<double>(std::max<std::int64_t>(step, 0) / interval));
  }
};

/// Linear interpolation from `initial` at step 0 to `final` at `duration`, constant afterwards.
struct LinearSchedule {
  double initial = 1e-3;           ///< rate at step 0
  double final = 0.0;              ///< rate from `duration` on
  std::int64_t duration = 1000000; ///< steps of the ramp, > 0
  /// The rate at `step`.
  double value(std::int64_t step) const {
    if (duration <= 0)
      throw InvalidArgument("udil::nn::LinearSchedule::duration: must be > 0, got " + std::to_string(duration));
    const double t = std::clamp(static_cast<double>(step) / static_cast<double>(duration), 0.0, 1.0);
    return initial + t * (final - initial);
  }
};

}  // namespace udil::nn
