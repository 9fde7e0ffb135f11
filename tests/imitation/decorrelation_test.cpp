#include <gtest/gtest.h>

#include <udil/core/random.hpp>
#include <udil/imitation/decorrelation.hpp>

#include <cmath>

#include "../nn/gradient_check.hpp"

namespace {

using udil::correlation_log_det_price;
using Matrix = Eigen::MatrixXd;

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, udil::Rng& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = rng.normal();
  return m;
}

double price(const Matrix& z) {
  Matrix unused;
  return correlation_log_det_price<double>(z, unused);
}

TEST(CorrelationLogDetPrice, GradientMatchesFiniteDifferences) {
  udil::Rng rng(3);
  Matrix z = random_matrix(3, 8, rng);
  z.row(1) += 0.8 * z.row(0);  // correlated, so the gradient is far from zero
  Matrix gradient;
  correlation_log_det_price<double>(z, gradient);
  const Eigen::VectorXd flat = z.reshaped();
  const Eigen::VectorXd numeric = udil::test::numerical_gradient(
      [&](const Eigen::VectorXd& x) { return price(x.reshaped(z.rows(), z.cols())); }, flat);
  EXPECT_LT(udil::test::relative_error(gradient.reshaped(), numeric), 1e-5);
}

TEST(CorrelationLogDetPrice, MatchesTheClosedFormForTwoOutputs) {
  // For two outputs R's determinant is 1 - rho^2.
  udil::Rng rng(5);
  Matrix z = random_matrix(2, 50, rng);
  z.row(1) = 0.6 * z.row(0) + 0.8 * z.row(1);
  const Eigen::VectorXd a = z.row(0).transpose().array() - z.row(0).mean();
  const Eigen::VectorXd b = z.row(1).transpose().array() - z.row(1).mean();
  const double rho = a.dot(b) / (a.norm() * b.norm());
  EXPECT_NEAR(price(z), -std::log(1 - rho * rho), 1e-4);
}

TEST(CorrelationLogDetPrice, IgnoresEachOutputsScaleAndMean) {
  udil::Rng rng(7);
  Matrix z = random_matrix(3, 20, rng);
  Matrix moved = z;
  moved.row(0) = 40.0 * moved.row(0).array() + 3.0;
  moved.row(2) = 0.01 * moved.row(2).array() - 7.0;
  EXPECT_NEAR(price(z), price(moved), 1e-6);
}

TEST(CorrelationLogDetPrice, GrowsAsTwoOutputsBecomeDependent) {
  udil::Rng rng(9);
  const Matrix base = random_matrix(2, 40, rng);
  double previous = -1;
  for (const double noise : {1.0, 0.3, 0.1, 0.01, 0.0}) {
    Matrix z = base;
    z.row(1) = base.row(0) + noise * base.row(1);
    const double p = price(z);
    EXPECT_TRUE(std::isfinite(p)) << "noise " << noise;
    EXPECT_GT(p, previous) << "noise " << noise;
    previous = p;
  }
  EXPECT_GT(previous, 10.0);  // exactly dependent: large, from the ridge alone
}

TEST(CorrelationLogDetPrice, OneOutputCostsNothingAndOneColumnIsRejected) {
  udil::Rng rng(11);
  Matrix gradient;
  EXPECT_EQ(correlation_log_det_price<double>(random_matrix(1, 10, rng), gradient), 0.0);
  EXPECT_TRUE(gradient.isZero());
  EXPECT_THROW(correlation_log_det_price<double>(random_matrix(3, 1, rng), gradient),
               udil::InvalidArgument);
}

}  // namespace
