#pragma once
/// @file
/// The expert encoder f: keeps the task-relevant dimensions of an expert state.

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil {

/// f: R^input_dim -> R^output_dim, z = the selected dimensions of the state, in increasing order.
class ExpertEncoder {
 public:
  /// An encoder of width 0 (nothing selected yet).
  ExpertEncoder() = default;

  /// Keeps `dims` (distinct, each in [0, input_dim)) of states of `input_dim` dimensions.
  ExpertEncoder(Eigen::Index input_dim, std::vector<Eigen::Index> dims)
      : input_dim_(input_dim), dims_(std::move(dims)) {
    std::sort(dims_.begin(), dims_.end());
    for (std::size_t i = 0; i < dims_.size(); ++i) {
      if (dims_[i] < 0 || dims_[i] >= input_dim_)
        throw InvalidArgument("udil::ExpertEncoder: dimension " + std::to_string(dims_[i]) +
                              " is outside a state of " + std::to_string(input_dim_) +
                              " dimensions");
      if (i > 0 && dims_[i] == dims_[i - 1])
        throw InvalidArgument("udil::ExpertEncoder: dimension " + std::to_string(dims_[i]) +
                              " is selected twice");
    }
  }

  /// z = f(state) for one state (a column vector of input_dim()).
  Eigen::VectorXd operator()(const Eigen::Ref<const Eigen::VectorXd>& state) const {
    if (state.size() != input_dim_)
      throw InvalidArgument("udil::ExpertEncoder: the state has " + std::to_string(state.size()) +
                            " dimensions, the encoder expects " + std::to_string(input_dim_));
    Eigen::VectorXd z(output_dim());
    for (Eigen::Index j = 0; j < output_dim(); ++j)
      z[j] = state[dims_[static_cast<std::size_t>(j)]];
    return z;
  }

  /// f applied to every row of `states` (rows = samples): a rows x output_dim() matrix.
  Eigen::MatrixXd encode(const Eigen::Ref<const Eigen::MatrixXd>& states) const {
    if (states.cols() != input_dim_)
      throw InvalidArgument("udil::ExpertEncoder::encode: the states have " +
                            std::to_string(states.cols()) + " columns, the encoder expects " +
                            std::to_string(input_dim_));
    Eigen::MatrixXd z(states.rows(), output_dim());
    for (Eigen::Index j = 0; j < output_dim(); ++j)
      z.col(j) = states.col(dims_[static_cast<std::size_t>(j)]);
    return z;
  }

  /// The kept state dimensions, increasing.
  const std::vector<Eigen::Index>& dims() const noexcept { return dims_; }
  /// The dimension of z.
  Eigen::Index output_dim() const noexcept { return static_cast<Eigen::Index>(dims_.size()); }
  /// The dimension of the expert state.
  Eigen::Index input_dim() const noexcept { return input_dim_; }

 private:
  Eigen::Index input_dim_ = 0;
  std::vector<Eigen::Index> dims_;
};

}  // namespace udil
