#pragma once
/// @file
/// A price on the correlation between an encoder's outputs over a batch: -log det R, with R the
/// outputs' correlation matrix. It is 0 for uncorrelated outputs and grows without bound as two
/// outputs become linearly dependent, the collapse of a learned map onto one direction of the
/// embedding; it ignores each output's scale and mean, so it does not compete with what the
/// adversarial loss asks of them.
#include <udil/core/errors.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <string>

namespace udil {

/// -log det R of the rows of `z` (outputs x batch), and its gradient with respect to `z` into
/// `gradient` (same shape). Each output's variance is raised by the factor 1 + `ridge` (and by a
/// tiny constant), so an exactly dependent pair gives a large finite price (about -log(2 ridge))
/// and a constant output none, not a NaN, and the price stays invariant to each output's scale.
/// Throws `InvalidArgument` for fewer than two columns.
template <class Scalar>
double correlation_log_det_price(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& z,
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& gradient, double ridge = 1e-6) {
  const Eigen::Index d = z.rows(), n = z.cols();
  if (n < 2)
    throw InvalidArgument("correlation_log_det_price: needs a batch of >= 2 columns, got " +
                          std::to_string(n));
  gradient.setZero(d, n);
  if (d < 2) return 0.0;
  const Eigen::MatrixXd zd = z.template cast<double>();
  const Eigen::MatrixXd centred = zd.colwise() - zd.rowwise().mean();
  Eigen::MatrixXd c = centred * centred.transpose() / static_cast<double>(n - 1);
  c.diagonal() = c.diagonal() * (1.0 + ridge) + Eigen::VectorXd::Constant(d, 1e-30);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(c);
  // log det R = log det C - sum log C_ii; d(log det R)/dC = C^-1 - diag(1 / C_ii).
  const double log_det_r =
      ldlt.vectorD().array().log().sum() - c.diagonal().array().log().sum();
  Eigen::MatrixXd g = ldlt.solve(Eigen::MatrixXd::Identity(d, d));
  g.diagonal() -= c.diagonal().cwiseInverse();
  g.diagonal() *= 1.0 + ridge;  // through the raised variances
  // dC/dz_j contributes 2 (z_j - mean) / (n - 1); the mean's own dependence cancels.
  gradient = (-2.0 / static_cast<double>(n - 1) * g * centred).template cast<Scalar>();
  return -log_det_r;
}

}  // namespace udil
