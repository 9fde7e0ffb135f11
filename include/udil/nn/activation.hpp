#pragma once
/// @file
/// Element-wise activations of udil's networks, with first and second derivatives expressed through
/// the activation's output (so backward passes need only the cached outputs).

#include <Eigen/Core>
#include <string_view>

namespace udil::nn {

/// The element-wise nonlinearity applied after a dense layer.
enum class Activation { identity, relu, tanh, sigmoid };

/// The activation's name as written in configs and docs ("identity", "relu", "tanh", "sigmoid").
constexpr std::string_view to_string(Activation activation) noexcept {
  switch (activation) {
    case Activation::identity: return "identity";
    case Activation::relu: return "relu";
    case Activation::tanh: return "tanh";
    case Activation::sigmoid: return "sigmoid";
  }
  return "unknown";
}

namespace detail {

/// y = activation(y + bias per column), in one pass over y (bias add fused with the nonlinearity).
template <class Derived, class BiasDerived>
void add_bias_and_activate(Eigen::MatrixBase<Derived>& y, const Eigen::MatrixBase<BiasDerived>& bias,
                           Activation activation) {
  using Scalar = typename Derived::Scalar;
  switch (activation) {
    case Activation::identity: y.colwise() += bias; break;
    case Activation::relu: y = (y.colwise() + bias).cwiseMax(Scalar(0)); break;
    case Activation::tanh: y = (y.colwise() + bias).array().tanh().matrix(); break;
    case Activation::sigmoid: y = (y.colwise() + bias).array().logistic().matrix(); break;
  }
}

/// y = activation(y) in place.
template <class Derived>
void activate(Eigen::MatrixBase<Derived>& y, Activation activation) {
  using Scalar = typename Derived::Scalar;
  switch (activation) {
    case Activation::identity: break;
    case Activation::relu: y = y.cwiseMax(Scalar(0)); break;
    case Activation::tanh: y = y.array().tanh().matrix(); break;
    case Activation::sigmoid: y = y.array().logistic().matrix(); break;
  }
}

/// delta *= activation'(pre-activation), with the derivative computed from the output h.
template <class DeltaDerived, class OutputDerived>
void multiply_by_derivative(Eigen::MatrixBase<DeltaDerived>& delta,
                            const Eigen::MatrixBase<OutputDerived>& h, Activation activation) {
  using Scalar = typename DeltaDerived::Scalar;
  switch (activation) {
    case Activation::identity: break;
    case Activation::relu:
      delta = (h.array() > Scalar(0)).select(delta.array(), Scalar(0)).matrix();
      break;
    case Activation::tanh: delta.array() *= Scalar(1) - h.array().square(); break;
    case Activation::sigmoid: delta.array() *= h.array() * (Scalar(1) - h.array()); break;
  }
}

/// The derivative activation'(a) as a function of the output h = activation(a), element-wise.
template <class Scalar>
Scalar derivative_from_output(Scalar h, Activation activation) noexcept {
  switch (activation) {
    case Activation::identity: return Scalar(1);
    case Activation::relu: return h > Scalar(0) ? Scalar(1) : Scalar(0);
    case Activation::tanh: return Scalar(1) - h * h;
    case Activation::sigmoid: return h * (Scalar(1) - h);
  }
  return Scalar(0);
}

/// The second derivative activation''(a) as a function of the output h (relu: 0 almost everywhere).
template <class Scalar>
Scalar second_derivative_from_output(Scalar h, Activation activation) noexcept {
  switch (activation) {
    case Activation::identity:
    case Activation::relu: return Scalar(0);
    case Activation::tanh: return Scalar(-2) * h * (Scalar(1) - h * h);
    case Activation::sigmoid: return h * (Scalar(1) - h) * (Scalar(1) - Scalar(2) * h);
  }
  return Scalar(0);
}

}  // namespace detail
}  // namespace udil::nn
