#pragma once
/// @file
/// Element-wise activations of udil's networks, with first and second derivatives expressed through
/// the activation's output (so backward passes need only the cached outputs).

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <string_view>
#include <type_traits>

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
/// Column by column: Eigen 3.4 gives `y.colwise() + bias` (a Replicate) no packet access, so the
/// whole-matrix form ran scalar, tanh included; each column expression is vectorised.
template <class Derived, class BiasDerived>
void add_bias_and_activate(Eigen::MatrixBase<Derived>& y, const Eigen::MatrixBase<BiasDerived>& bias,
                           Activation activation) {
  using Scalar = typename Derived::Scalar;
  const Eigen::Index cols = y.cols();
  switch (activation) {
    case Activation::identity:
      for (Eigen::Index j = 0; j < cols; ++j) y.col(j) += bias;
      break;
    case Activation::relu:
      for (Eigen::Index j = 0; j < cols; ++j) y.col(j) = (y.col(j) + bias).cwiseMax(Scalar(0));
      break;
    case Activation::tanh:
      for (Eigen::Index j = 0; j < cols; ++j) y.col(j) = (y.col(j) + bias).array().tanh().matrix();
      break;
    case Activation::sigmoid:
      for (Eigen::Index j = 0; j < cols; ++j) y.col(j) = (y.col(j) + bias).array().logistic().matrix();
      break;
  }
}

/// delta *= activation'(pre-activation), with the derivative computed from the output h.
template <class DeltaDerived, class OutputDerived>
void multiply_by_derivative(Eigen::MatrixBase<DeltaDerived>& delta,
                            const Eigen::MatrixBase<OutputDerived>& h, Activation activation) {
  using Scalar = typename DeltaDerived::Scalar;
  using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;
  static_assert(sizeof(Bits) == sizeof(Scalar), "udil::nn: activations support float and double");
  switch (activation) {
    case Activation::identity: break;
    case Activation::relu:
      // delta AND a bit mask of (h > 0): the compiler vectorises it. Eigen 3.4's select(), and
      // a conditional assignment (compiled to a conditional store), branch on a random pattern.
      for (Eigen::Index j = 0; j < delta.cols(); ++j)
        for (Eigen::Index i = 0; i < delta.rows(); ++i) {
          const Bits mask = h.coeff(i, j) > Scalar(0) ? ~Bits(0) : Bits(0);
          delta.coeffRef(i, j) = std::bit_cast<Scalar>(std::bit_cast<Bits>(delta.coeff(i, j)) & mask);
        }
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
