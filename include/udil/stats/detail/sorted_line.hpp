#pragma once
/// @file
/// Points on a line, sorted, for counting neighbours of a 1-D variable in O(log N).

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace udil::detail {

/// A sorted copy of 1-D points answering "how many points lie strictly closer than r to q".
template <class Scalar>
class SortedLine {
 public:
  /// Copies and sorts `values`.
  explicit SortedLine(std::vector<Scalar> values) : values_(std::move(values)) {
    std::sort(values_.begin(), values_.end());
  }

  /// The number of points p with |p - q| < r. The predicates compare the rounded differences
  /// themselves (monotone in p), so the count agrees exactly with distances computed elsewhere.
  Eigen::Index count_within(Scalar q, Scalar r) const {
    const auto mid = std::lower_bound(values_.begin(), values_.end(), q);
    const auto left =
        std::partition_point(values_.begin(), mid, [&](Scalar p) { return q - p >= r; });
    const auto right =
        std::partition_point(mid, values_.end(), [&](Scalar p) { return p - q < r; });
    return static_cast<Eigen::Index>(right - left);
  }

  /// The number of points.
  Eigen::Index size() const { return static_cast<Eigen::Index>(values_.size()); }

 private:
  std::vector<Scalar> values_;
};

}  // namespace udil::detail
