#pragma once
/// @file
/// Weight initialisers for dense layers: PyTorch's nn.Linear default, orthogonal with gain (DAC),
/// Xavier/Glorot uniform. All draw from an explicit udil::Rng.

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>

namespace udil::nn {

/// How a dense layer's weights and biases are drawn.
enum class Init {
  pytorch_default,  ///< W, b ~ U(-1/sqrt(fan_in), 1/sqrt(fan_in)) (torch.nn.Linear's reset_parameters)
  orthogonal,       ///< W = gain * (semi-)orthogonal matrix from the QR of a Gaussian, b = 0 (DAC)
  xavier_uniform    ///< W ~ U(-a, a), a = gain * sqrt(6 / (fan_in + fan_out)), b = 0 (Glorot 2010)
};

/// Fills a weight matrix (fan_out x fan_in) and bias (fan_out) according to `init`.
template <class WeightDerived, class BiasDerived>
void initialize_layer(Eigen::MatrixBase<WeightDerived>& weights, Eigen::MatrixBase<BiasDerived>& bias,
                      Init init, double gain, Rng& rng) {
  using Scalar = typename WeightDerived::Scalar;
  const Eigen::Index rows = weights.rows(), cols = weights.cols();
  if (rows != bias.size()) {
    throw InvalidArgument("udil::nn::initialize_layer: bias has " + std::to_string(bias.size()) +
                          " entries but the weight matrix has " + std::to_string(rows) + " rows");
  }
  switch (init) {
    case Init::pytorch_default: {
      const double bound = 1.0 / std::sqrt(static_cast<double>(cols));
      // Column-major draw order (W then b) is part of the determinism contract.
      for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i)
          weights(i, j) = static_cast<Scalar>(rng.uniform(-bound, bound));
      for (Eigen::Index i = 0; i < rows; ++i) bias(i) = static_cast<Scalar>(rng.uniform(-bound, bound));
      return;
    }
    case Init::xavier_uniform: {
      const double bound = gain * std::sqrt(6.0 / static_cast<double>(rows + cols));
      for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i)
          weights(i, j) = static_cast<Scalar>(rng.uniform(-bound, bound));
      bias.setZero();
      return;
    }
    case Init::orthogonal: {
      // QR of a tall Gaussian matrix; multiplying Q's columns by sign(diag(R)) makes the result
      // uniformly distributed over orthogonal matrices (Mezzadri 2007), as torch and TF do.
      const Eigen::Index tall = std::max(rows, cols), wide = std::min(rows, cols);
      Eigen::MatrixXd gaussian(tall, wide);
      for (Eigen::Index j = 0; j < wide; ++j)
        for (Eigen::Index i = 0; i < tall; ++i) gaussian(i, j) = rng.normal();
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian);
      Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, wide);
      for (Eigen::Index j = 0; j < wide; ++j)
        if (qr.matrixQR()(j, j) < 0.0) q.col(j) = -q.col(j);
      if (rows >= cols) {
        weights = (gain * q).template cast<Scalar>();
      } else {
        weights = (gain * q.transpose()).template cast<Scalar>();
      }
      bias.setZero();
      return;
    }
  }
}

}  // namespace udil::nn
