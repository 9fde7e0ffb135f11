#pragma once
/// @file
/// Entropic Gromov-Wasserstein (GW) coupling between two metric spaces given by their distance
/// matrices, as GWIL (Fickinger et al. 2021) uses it to compare an expert's and a learner's
/// trajectories that live in different spaces: intra-domain distance matrices, the coupling with
/// the square loss and uniform marginals (Peyre, Cuturi and Solomon 2016, the scheme of POT's
/// `ot.gromov.entropic_gromov_wasserstein`), the GW loss, and GWIL's per-step pseudo-rewards.
/// Tensor products use the square-loss decomposition (O(n^2 m + n m^2)), never the 4-D tensor.

#include <udil/core/errors.hpp>
#include <udil/io/settings_record.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace udil {

/// Settings of `entropic_gromov_wasserstein`. Defaults: POT 0.8 and GWIL.
struct GromovWassersteinConfig {
  /// Entropic regularisation of each Sinkhorn step, whose cost is the GW gradient 2 (L (x) T)
  /// (POT's `epsilon`, same convention; GWIL: 5e-3). Costs are in units of the normalised squared
  /// distances (at most 1 each).
  double epsilon = 5e-3;
  int max_iterations = 1000;  ///< Outer (projected-gradient) iterations at most (POT, GWIL: 1000).
  /// Stop when the Frobenius norm of the change of the coupling between outer iterations is below
  /// this (POT, GWIL: 1e-9; POT checks it every 10th iteration, udil every iteration).
  double tolerance = 1e-9;
  int sinkhorn_max_iterations = 1000;  ///< Sinkhorn iterations per outer step at most (POT: 1000).
  /// Sinkhorn stops when the 2-norm of the column-marginal error is below this (POT: 1e-9);
  /// checked every 10 iterations as in POT.
  double sinkhorn_tolerance = 1e-9;

  /// Adds every field to `r` (kept in step with the fields: a resume compares them).
  void record(SettingsRecord& r) const {
    r.add("epsilon", epsilon);
    r.add("max_iterations", max_iterations);
    r.add("tolerance", tolerance);
    r.add("sinkhorn_max_iterations", sinkhorn_max_iterations);
    r.add("sinkhorn_tolerance", sinkhorn_tolerance);
  }

  /// Throws `InvalidArgument` naming the first bad field.
  void validate() const {
    const auto fail = [](const std::string& what) {
      throw InvalidArgument("GromovWassersteinConfig::" + what);
    };
    if (!(epsilon > 0) || !std::isfinite(epsilon))
      fail("epsilon: must be finite and > 0, got " + std::to_string(epsilon));
    if (max_iterations < 1) fail("max_iterations: must be >= 1");
    if (!(tolerance >= 0)) fail("tolerance: must be >= 0");
    if (sinkhorn_max_iterations < 1) fail("sinkhorn_max_iterations: must be >= 1");
    if (!(sinkhorn_tolerance >= 0)) fail("sinkhorn_tolerance: must be >= 0");
  }
};

/// What `entropic_gromov_wasserstein` found. Not converging within `max_iterations` is a status,
/// not an error: at small epsilon the iteration can cycle, and POT returns the last iterate too.
struct GromovWassersteinResult {
  Eigen::MatrixXd coupling;  ///< T, n x m; rows sum to 1/n, columns to 1/m (to tolerance).
  double loss = 0.0;         ///< sum_ijkl (C1_ik - C2_jl)^2 T_ij T_kl at the returned T.
  int iterations = 0;        ///< Outer iterations run.
  bool converged = false;    ///< Whether the change of T fell below `tolerance`.
};

namespace detail {

inline void check_cost_matrix(const Eigen::Ref<const Eigen::MatrixXd>& c, const char* where,
                              const char* name) {
  if (c.rows() == 0 || c.rows() != c.cols())
    throw InvalidArgument(std::string(where) + ": " + name + " must be square and non-empty, got " +
                          std::to_string(c.rows()) + "x" + std::to_string(c.cols()));
  if (!c.allFinite())
    throw InvalidArgument(std::string(where) + ": " + name + " has a NaN or infinite entry");
}

inline void check_coupling(const Eigen::Ref<const Eigen::MatrixXd>& c1,
                           const Eigen::Ref<const Eigen::MatrixXd>& c2,
                           const Eigen::Ref<const Eigen::MatrixXd>& t, const char* where) {
  check_cost_matrix(c1, where, "C1");
  check_cost_matrix(c2, where, "C2");
  if (t.rows() != c1.rows() || t.cols() != c2.rows())
    throw InvalidArgument(std::string(where) + ": the coupling is " + std::to_string(t.rows()) +
                          "x" + std::to_string(t.cols()) + ", expected " +
                          std::to_string(c1.rows()) + "x" + std::to_string(c2.rows()));
  if (!t.allFinite())
    throw InvalidArgument(std::string(where) + ": the coupling has a NaN or infinite entry");
}

// L (x) T for the square loss without checks: sum_k C1_ik^2 r_k + sum_l C2_jl^2 c_l
// - 2 (C1 T C2^T)_ij with r, c the row and column sums of T (exact for any T).
inline void tensor_product(const Eigen::Ref<const Eigen::MatrixXd>& c1,
                           const Eigen::Ref<const Eigen::MatrixXd>& c2,
                           const Eigen::Ref<const Eigen::MatrixXd>& t, Eigen::MatrixXd& out,
                           Eigen::MatrixXd& workspace) {
  const Eigen::VectorXd a = c1.cwiseAbs2() * t.rowwise().sum();
  const Eigen::RowVectorXd b = (c2.cwiseAbs2() * t.colwise().sum().transpose()).transpose();
  workspace.noalias() = c1 * t;
  out.noalias() = -2.0 * workspace * c2.transpose();
  out.colwise() += a;
  out.rowwise() += b;
}

// Entropic OT between uniform marginals for `cost` (n x m) and regularisation eps, Sinkhorn in
// the stabilised form (Schmitzer 2019): the kernel K = exp((f_i + g_j - cost_ij) / eps) carries
// dual potentials f, g, and the scalings u, v are absorbed into them before they leave
// [1/bound, bound], so small eps never underflows a whole row. Each call starts with one
// log-domain Sinkhorn iteration from the previous call's g (0 on the first call), a warm start
// that cannot underflow, and absorbs through another one. Leaves diag(u) K diag(v) in `plan`: rows
// exact, columns to tolerance.
class StabilisedSinkhorn {
 public:
  void solve(const Eigen::MatrixXd& cost, double eps, int max_iterations, double tolerance,
             Eigen::MatrixXd& plan) {
    const Eigen::Index n = cost.rows(), m = cost.cols();
    const double p = 1.0 / static_cast<double>(n), q = 1.0 / static_cast<double>(m);
    if (g_.size() != m) g_ = Eigen::VectorXd::Zero(m);
    log_domain_iteration(cost, eps, p, q);
    u_.setOnes(n);
    v_.setOnes(m);
    for (int it = 0; it < max_iterations; ++it) {
      v_ = q * (kernel_.transpose() * u_).cwiseInverse();
      u_ = p * (kernel_ * v_).cwiseInverse();
      if (out_of_range(u_) || out_of_range(v_)) {
        // Keep v's progress when it is usable, then rebuild f and g in the log domain (exact,
        // so a row or column of K that underflowed is recovered).
        if (v_.allFinite() && v_.minCoeff() > 0) g_ += eps * v_.array().log().matrix();
        log_domain_iteration(cost, eps, p, q);
        u_.setOnes();
        v_.setOnes();
        continue;
      }
      if (it % 10 == 0) {
        const double err = (v_.cwiseProduct(kernel_.transpose() * u_).array() - q).matrix().norm();
        if (err < tolerance) break;
      }
    }
    plan = u_.asDiagonal() * kernel_ * v_.asDiagonal();
    // Keep the scalings in the potentials for the next call's warm start.
    f_ += eps * u_.array().log().matrix();
    g_ += eps * v_.array().log().matrix();
  }

 private:
  static constexpr double bound = 1e30;
  static bool out_of_range(const Eigen::VectorXd& x) {
    // Also catches 0 and infinity (a row or column of K that underflowed).
    return !(x.maxCoeff() < bound) || !(x.minCoeff() > 1.0 / bound);
  }
  // f_i = eps log p - eps logsumexp_j (g_j - cost_ij) / eps, then the same for g from f; then K.
  void log_domain_iteration(const Eigen::MatrixXd& cost, double eps, double p, double q) {
    kernel_ = ((-cost).rowwise() + g_.transpose()) / eps;
    const Eigen::VectorXd row_max = kernel_.rowwise().maxCoeff();
    f_ = eps * (std::log(p) - row_max.array() -
                (kernel_.colwise() - row_max).array().exp().rowwise().sum().log());
    kernel_ = ((-cost).colwise() + f_) / eps;
    const Eigen::RowVectorXd col_max = kernel_.colwise().maxCoeff();
    g_ = eps * (std::log(q) - col_max.array() -
                (kernel_.rowwise() - col_max).array().exp().colwise().sum().log())
                   .transpose();
    absorb_into_kernel(cost, eps);
  }
  void absorb_into_kernel(const Eigen::MatrixXd& cost, double eps) {
    kernel_ = ((-cost).colwise() + f_).rowwise() + g_.transpose();
    kernel_ = (kernel_ / eps).array().exp().matrix();
  }

  Eigen::VectorXd f_, g_, u_, v_;
  Eigen::MatrixXd kernel_;
};

}  // namespace detail

/// The Euclidean distance matrix between the rows of `points` (one point per row, e.g. the states
/// of one trajectory), divided by its largest entry when `normalise` (GWIL), so that trajectories
/// of different scales are compared by shape. A matrix of zeros (all points equal) stays zero.
inline Eigen::MatrixXd intra_domain_distances(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                              bool normalise = true) {
  if (points.rows() == 0 || points.cols() == 0)
    throw InvalidArgument("intra_domain_distances: no points (" + std::to_string(points.rows()) +
                          "x" + std::to_string(points.cols()) + ")");
  if (!points.allFinite())
    throw InvalidArgument("intra_domain_distances: a point has a NaN or infinite coordinate");
  const Eigen::Index n = points.rows();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  // Differences, not the |x|^2 + |y|^2 - 2 x.y expansion, so isometric copies give equal matrices
  // to rounding.
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      d(i, j) = d(j, i) = (points.row(i) - points.row(j)).norm();
  const double largest = d.maxCoeff();
  if (normalise && largest > 0) d /= largest;
  return d;
}

/// (L (x) T)_ij = sum_kl (C1_ik - C2_jl)^2 T_kl for square cost matrices C1 (n x n), C2 (m x m)
/// and a coupling T (n x m), in O(n^2 m + n m^2).
inline Eigen::MatrixXd gromov_wasserstein_tensor(const Eigen::Ref<const Eigen::MatrixXd>& c1,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& c2,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& t) {
  detail::check_coupling(c1, c2, t, "gromov_wasserstein_tensor");
  Eigen::MatrixXd out, workspace;
  detail::tensor_product(c1, c2, t, out, workspace);
  return out;
}

/// The GW loss sum_ijkl (C1_ik - C2_jl)^2 T_ij T_kl of coupling T.
inline double gromov_wasserstein_loss(const Eigen::Ref<const Eigen::MatrixXd>& c1,
                                      const Eigen::Ref<const Eigen::MatrixXd>& c2,
                                      const Eigen::Ref<const Eigen::MatrixXd>& t) {
  return gromov_wasserstein_tensor(c1, c2, t).cwiseProduct(t).sum();
}

/// GWIL's pseudo-reward of each point j of the second space (the agent's):
/// r_j = -sum_i T_ij sum_kl (C1_ik - C2_jl)^2 T_kl. The rewards sum to minus the GW loss.
inline Eigen::VectorXd gwil_rewards(const Eigen::Ref<const Eigen::MatrixXd>& c1,
                                    const Eigen::Ref<const Eigen::MatrixXd>& c2,
                                    const Eigen::Ref<const Eigen::MatrixXd>& t) {
  return -gromov_wasserstein_tensor(c1, c2, t).cwiseProduct(t).colwise().sum().transpose();
}

/// The entropic GW coupling of C1 (n x n) and C2 (m x m) with the square loss and uniform
/// marginals, by POT's scheme: T starts at the product 1/(nm); each outer step solves the entropic
/// OT problem whose cost is the gradient 2 (L (x) T) (regularisation epsilon) with Sinkhorn, until
/// T changes by less than `tolerance` (Frobenius) or `max_iterations` steps have run.
inline GromovWassersteinResult entropic_gromov_wasserstein(
    const Eigen::Ref<const Eigen::MatrixXd>& c1, const Eigen::Ref<const Eigen::MatrixXd>& c2,
    const GromovWassersteinConfig& config = {}) {
  config.validate();
  detail::check_cost_matrix(c1, "entropic_gromov_wasserstein", "C1");
  detail::check_cost_matrix(c2, "entropic_gromov_wasserstein", "C2");
  const Eigen::Index n = c1.rows(), m = c2.rows();
  GromovWassersteinResult result;
  result.coupling =
      Eigen::MatrixXd::Constant(n, m, 1.0 / (static_cast<double>(n) * static_cast<double>(m)));
  Eigen::MatrixXd tensor, workspace, next;
  detail::StabilisedSinkhorn sinkhorn;
  while (result.iterations < config.max_iterations) {
    detail::tensor_product(c1, c2, result.coupling, tensor, workspace);
    tensor *= 2.0;
    sinkhorn.solve(tensor, config.epsilon, config.sinkhorn_max_iterations,
                   config.sinkhorn_tolerance, next);
    ++result.iterations;
    const double change = (next - result.coupling).norm();
    result.coupling.swap(next);
    if (change < config.tolerance) {
      result.converged = true;
      break;
    }
  }
  detail::tensor_product(c1, c2, result.coupling, tensor, workspace);
  result.loss = tensor.cwiseProduct(result.coupling).sum();
  return result;
}

}  // namespace udil
