#pragma once
/// @file
/// The paper's appendix example on time invariance. Expert transitions (z, z') are uniform on
/// [0, 1]^2 with z' < z; learner transitions (s, s') are uniform with s' > s. A map applied to the
/// pair, g(s, s') = (a s + b, c s' + d), can send every learner pair into the expert's support
/// while ignoring its input (a = c = 0, b > d): a degenerate constant map. A time-invariant map
/// applies the same g'(s) = a s + b at both steps; with a = 0 it gives z' = z, outside the support,
/// so the only way in is a < 0 (negating the input).

#include <udil/core/random.hpp>

#include <Eigen/Core>

namespace udil::toy {

/// n expert pairs, one per row (z, z'), uniform on [0, 1]^2 subject to z' < z (rejection sampling).
inline Eigen::MatrixX2d sample_expert_pairs(Eigen::Index n, Rng& rng) {
  Eigen::MatrixX2d p(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    double z = 0.0, z_next = 0.0;
    do {
      z = rng.uniform();
      z_next = rng.uniform();
    } while (!(z_next < z));
    p(i, 0) = z;
    p(i, 1) = z_next;
  }
  return p;
}

/// n learner pairs, one per row (s, s'), uniform on [0, 1]^2 subject to s' > s.
inline Eigen::MatrixX2d sample_learner_pairs(Eigen::Index n, Rng& rng) {
  Eigen::MatrixX2d p = sample_expert_pairs(n, rng);
  p.col(0).swap(p.col(1));
  return p;
}

/// The general affine pair map g(s, s') = (a s + b, c s' + d); time-invariant when c = a and d = b.
struct PairMap {
  double a = 1.0;  ///< Weight on s.
  double b = 0.0;  ///< Bias of the first output.
  double c = 1.0;  ///< Weight on s'.
  double d = 0.0;  ///< Bias of the second output.

  /// The time-invariant map g'(s) = a s + b applied at both steps.
  static PairMap invariant(double a, double b) { return {a, b, a, b}; }

  /// Map pairs (one per row).
  Eigen::MatrixX2d operator()(const Eigen::MatrixX2d& pairs) const {
    Eigen::MatrixX2d out(pairs.rows(), 2);
    out.col(0) = (a * pairs.col(0)).array() + b;
    out.col(1) = (c * pairs.col(1)).array() + d;
    return out;
  }
};

/// Fraction of pairs (rows) inside the expert's support {(z, z') in [0, 1]^2 : z' < z}.
inline double fraction_in_expert_support(const Eigen::MatrixX2d& pairs) {
  Eigen::Index inside = 0;
  for (Eigen::Index i = 0; i < pairs.rows(); ++i) {
    const double z = pairs(i, 0), z_next = pairs(i, 1);
    if (z_next < z && z >= 0.0 && z <= 1.0 && z_next >= 0.0 && z_next <= 1.0) ++inside;
  }
  return static_cast<double>(inside) / static_cast<double>(pairs.rows());
}

}  // namespace udil::toy
