#pragma once
/// @file
/// The Kneedle knee/elbow detector (Satopaa et al. 2011), following the Python package kneed:
/// normalise, transform to the concave-increasing case, walk the difference curve with thresholds.
/// Depends on Eigen only.

#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil {

/// The shape of the curve around its knee.
enum class Curve { concave, convex };

/// Whether y grows or shrinks with x.
enum class Direction { increasing, decreasing };

/// Settings of the Kneedle detector (kneed's defaults).
struct ElbowOptions {
  double sensitivity = 1.0;      ///< S: how far the difference curve must drop below a maximum, in
                                 ///< units of the mean x step (kneed: 1).
  Curve curve = Curve::concave;  ///< The curve's shape (kneed: concave).
  Direction direction = Direction::increasing;  ///< The curve's direction (kneed: increasing).
  bool online = false;  ///< false: return the first knee; true: keep walking and return the last
                        ///< (kneed's `online`).
  int smoothing_degree = 0;  ///< 0: no smoothing; d > 0: least-squares polynomial of degree d first
                             ///< (kneed's "polynomial" uses 7).
};

/// Finds the knee (concave) or elbow (convex) of a curve given by points (x_i, y_i).
class ElbowSelector {
 public:
  /// A selector with the given options (validated here).
  explicit ElbowSelector(const ElbowOptions& options = {}) : options_(options) {
    if (!std::isfinite(options.sensitivity) || options.sensitivity < 0.0)
      throw InvalidArgument("udil::ElbowSelector: sensitivity must be finite and >= 0, got " +
                            std::to_string(options.sensitivity));
    if (options.smoothing_degree < 0)
      throw InvalidArgument("udil::ElbowSelector: smoothing_degree must be >= 0, got " +
                            std::to_string(options.smoothing_degree));
  }

  /// The options in use.
  const ElbowOptions& options() const noexcept { return options_; }

  /// The index into `x` of the knee, or nullopt when the curve has none (flat y, fewer than two
  /// points, no drop below a threshold). `x` must be strictly increasing; both finite, same size.
  template <class DX, class DY>
  std::optional<Eigen::Index> find(const Eigen::MatrixBase<DX>& x,
                                   const Eigen::MatrixBase<DY>& y) const {
    static_assert(DX::IsVectorAtCompileTime && DY::IsVectorAtCompileTime,
                  "udil::ElbowSelector::find: x and y must be vectors");
    if (x.size() != y.size())
      throw InvalidArgument("udil::ElbowSelector::find: x has " + std::to_string(x.size()) +
                            " points but y has " + std::to_string(y.size()));
    const Eigen::Index n = x.size();
    const Eigen::VectorXd xv = x.template cast<double>();
    Eigen::VectorXd yv = y.template cast<double>();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!std::isfinite(xv[i]) || !std::isfinite(yv[i]))
        throw InvalidArgument("udil::ElbowSelector::find: point " + std::to_string(i) +
                              " is not finite");
      if (i > 0 && !(xv[i] > xv[i - 1]))
        throw InvalidArgument("udil::ElbowSelector::find: x must be strictly increasing, but x[" +
                              std::to_string(i) + "] <= x[" + std::to_string(i - 1) + "]");
    }
    if (n < 2) return std::nullopt;
    if (options_.smoothing_degree > 0) yv = polynomial_fit(xv, yv, options_.smoothing_degree);

    // Normalise to [0, 1]; a flat y has no knee.
    const double y_min = yv.minCoeff(), y_max = yv.maxCoeff();
    if (!(y_max > y_min)) return std::nullopt;
    const Eigen::VectorXd xn = (xv.array() - xv[0]) / (xv[n - 1] - xv[0]);
    Eigen::VectorXd yn = (yv.array() - y_min) / (y_max - y_min);

    // Transform every case to concave increasing; the reversed ones mirror the index back.
    const bool concave = options_.curve == Curve::concave;
    const bool increasing = options_.direction == Direction::increasing;
    bool mirrored = false;
    if (concave && !increasing) {
      yn.reverseInPlace();
      mirrored = true;
    } else if (!concave && !increasing) {
      yn = (yn.maxCoeff() - yn.array()).matrix();
    } else if (!concave && increasing) {
      yn = (yn.maxCoeff() - yn.array()).matrix().reverse().eval();
      mirrored = true;
    }
    const Eigen::VectorXd yd = yn - xn;

    // Local extrema against both neighbours (an endpoint compares with itself), plateaus included.
    std::vector<bool> is_max(static_cast<std::size_t>(n)), is_min(static_cast<std::size_t>(n));
    Eigen::Index first_max = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double prev = yd[i > 0 ? i - 1 : i], next = yd[i + 1 < n ? i + 1 : i];
      is_max[static_cast<std::size_t>(i)] = yd[i] >= prev && yd[i] >= next;
      is_min[static_cast<std::size_t>(i)] = yd[i] <= prev && yd[i] <= next;
      if (is_max[static_cast<std::size_t>(i)] && first_max < 0) first_max = i;
    }
    if (first_max < 0) return std::nullopt;
    const double step = (xn.tail(n - 1) - xn.head(n - 1)).mean();

    std::optional<Eigen::Index> knee;
    double threshold = 0.0;
    Eigen::Index threshold_index = first_max;
    for (Eigen::Index i = first_max; i + 1 < n; ++i) {
      if (is_max[static_cast<std::size_t>(i)]) {
        threshold = yd[i] - options_.sensitivity * std::abs(step);
        threshold_index = i;
      }
      if (is_min[static_cast<std::size_t>(i)]) threshold = 0.0;
      if (yd[i + 1] < threshold) {
        knee = mirrored ? n - 1 - threshold_index : threshold_index;
        if (!options_.online) return knee;
      }
    }
    return knee;
  }

 private:
  // Least-squares polynomial of the given degree through (x, y), evaluated at x. x is mapped to
  // [-1, 1] first for conditioning (the fitted values are the same).
  static Eigen::VectorXd polynomial_fit(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                        int degree) {
    const Eigen::Index n = x.size();
    const Eigen::VectorXd t = (2.0 * (x.array() - x[0]) / (x[n - 1] - x[0]) - 1.0).matrix();
    Eigen::MatrixXd vandermonde(n, degree + 1);
    vandermonde.col(0).setOnes();
    for (int d = 1; d <= degree; ++d) vandermonde.col(d) = vandermonde.col(d - 1).cwiseProduct(t);
    const Eigen::VectorXd coeffs = vandermonde.colPivHouseholderQr().solve(y);
    return vandermonde * coeffs;
  }

  ElbowOptions options_;
};

}  // namespace udil
