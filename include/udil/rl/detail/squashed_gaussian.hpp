#pragma once
/// @file
/// SAC's policy head: the actor's outputs [mean; raw log std] (2A x B) and standard normal noise
/// eps (A x B) give the action a = tanh(mean + std * eps) and its log density log pi(a | s) (1 x B),
/// with std = exp(log std) and log std = lo + (hi - lo) (tanh(raw) + 1) / 2 kept in [lo, hi]
/// smoothly (as pytorch_sac, XIRL's agent). `backward` maps dL/da and dL/dlog pi back to the
/// outputs for the reparameterised actor loss.

#include <Eigen/Core>

#include <cmath>

namespace udil::detail {

template <class Scalar>
struct SquashedGaussian {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Scalar log_std_min, log_std_max;

  Scalar log_std(Scalar raw) const {
    return log_std_min + Scalar(0.5) * (log_std_max - log_std_min) * (std::tanh(raw) + Scalar(1));
  }

  /// Actions and log densities for `outputs` and `noise`.
  void sample(const Matrix& outputs, const Matrix& noise, Matrix& actions, Matrix& log_prob) const {
    const Eigen::Index a = noise.rows(), b = noise.cols();
    actions.resize(a, b);
    log_prob.setZero(1, b);
    const Scalar half_log_two_pi = Scalar(0.5 * std::log(2.0 * 3.14159265358979323846));
    for (Eigen::Index j = 0; j < b; ++j)
      for (Eigen::Index i = 0; i < a; ++i) {
        const Scalar s = log_std(outputs(a + i, j));
        const Scalar u = outputs(i, j) + std::exp(s) * noise(i, j);
        actions(i, j) = std::tanh(u);
        // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), exact where tanh(u)^2 rounds to 1.
        const Scalar log_jacobian = Scalar(2) * (Scalar(std::log(2.0)) - u - softplus(Scalar(-2) * u));
        log_prob(0, j) += -Scalar(0.5) * noise(i, j) * noise(i, j) - s - half_log_two_pi - log_jacobian;
      }
  }

  /// dL/doutputs (2A x B) for the noise of `sample`, given dL/dactions (A x B) and dL/dlog pi (1 x B).
  void backward(const Matrix& outputs, const Matrix& noise, const Matrix& actions, const Matrix& grad_actions,
                const Matrix& grad_log_prob, Matrix& grad_outputs) const {
    const Eigen::Index a = noise.rows(), b = noise.cols();
    grad_outputs.resize(2 * a, b);
    for (Eigen::Index j = 0; j < b; ++j)
      for (Eigen::Index i = 0; i < a; ++i) {
        const Scalar t = std::tanh(outputs(a + i, j));
        const Scalar sd = std::exp(log_std(outputs(a + i, j)));
        const Scalar act = actions(i, j);
        // d log pi / du = 2 tanh(u) (from the Jacobian term); d log pi / d log std = -1 directly.
        const Scalar grad_u = grad_actions(i, j) * (Scalar(1) - act * act) + grad_log_prob(0, j) * Scalar(2) * act;
        const Scalar grad_log_std = grad_u * sd * noise(i, j) - grad_log_prob(0, j);
        grad_outputs(i, j) = grad_u;
        grad_outputs(a + i, j) = grad_log_std * Scalar(0.5) * (log_std_max - log_std_min) * (Scalar(1) - t * t);
      }
  }

 private:
  static Scalar softplus(Scalar x) { return x > Scalar(0) ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }
};

}  // namespace udil::detail
