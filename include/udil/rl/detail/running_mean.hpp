#pragma once
/// @file
/// The mean of the values seen since it was last taken, for the learners' training statistics.

#include <cmath>
#include <cstdint>

namespace udil::detail {

/// Sum and count of values; `take()` returns their mean (NaN if none) and starts over.
class RunningMean {
 public:
  /// Count `value`.
  void add(double value) noexcept {
    sum_ += value;
    ++count_;
  }
  /// The mean since the last take (NaN if nothing was added), then reset.
  double take() noexcept {
    const double mean = count_ ? sum_ / static_cast<double>(count_) : std::nan("");
    sum_ = 0.0;
    count_ = 0;
    return mean;
  }
  /// The sum so far (for checkpoints).
  double sum() const noexcept { return sum_; }
  /// The number of values so far (for checkpoints).
  std::uint64_t count() const noexcept { return count_; }
  /// Continue from a `sum` and `count` saved earlier.
  void restore(double sum, std::uint64_t count) noexcept {
    sum_ = sum;
    count_ = count;
  }

 private:
  double sum_ = 0.0;
  std::uint64_t count_ = 0;
};

}  // namespace udil::detail
