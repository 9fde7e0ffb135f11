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

/// d = activation'(a) and dd = activation''(a) element-wise, both from the output h (vectorised).
template <class H, class D, class DD>
void derivatives_from_output(const Eigen::MatrixBase<H>& h, Activation activation,
                             Eigen::PlainObjectBase<D>& d, Eigen::PlainObjectBase<DD>& dd) {
  using Scalar = typename H::Scalar;
  d.resize(h.rows(), h.cols());
  dd.resize(h.rows(), h.cols());
  switch (activation) {
    case Activation::identity:
      d.setOnes();
      dd.setZero();
      break;
    case Activation::relu:
      d = (h.array() > Scalar(0)).template cast<Scalar>().matrix();
      dd.setZero();
      break;
    case Activation::tanh:
      d = (Scalar(1) - h.array().square()).matrix();
      dd = (Scalar(-2) * h.array() * d.array()).matrix();
      break;
    case Activation::sigmoid:
      d = (h.array() * (Scalar(1) - h.array())).matrix();
      dd = (d.array() * (Scalar(1) - Scalar(2) * h.array())).matrix();
      break;
  }
}

}  // namespace detail
}  // namespace udil::nn
