#pragma once
/// @file
/// The twin Q networks on [s; a] that TD3 and SAC share: two critics with soft-updated targets and
/// their Adam states, the clipped double-Q target min(Q1', Q2'), and one squared-TD-error step.

#include <udil/nn/serialization.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace udil::detail {

/// target <- tau * online + (1 - tau) * target.
template <class Scalar>
void soft_update(nn::Mlp<Scalar>& target, const nn::Mlp<Scalar>& online, double tau) {
  const auto t = static_cast<Scalar>(tau);
  target.parameters() = t * online.parameters() + (Scalar(1) - t) * target.parameters();
}

template <class Scalar>
class TwinCritics {
 public:
  using Matrix = nn::Matrix<Scalar>;

  /// Two ReLU critics of `input_dim` = observation + action size (first, then second drawn from
  /// `rng`, PyTorch's default initialisation); targets start as copies.
  TwinCritics(Eigen::Index input_dim, const std::vector<Eigen::Index>& hidden, double learning_rate,
              Rng& rng)
      : first_(network(input_dim, hidden), rng),
        second_(network(input_dim, hidden), rng),
        first_target_(first_),
        second_target_(second_),
        first_adam_({.learning_rate = learning_rate}, first_.parameter_count()),
        second_adam_({.learning_rate = learning_rate}, second_.parameter_count()) {}

  /// min(Q1', Q2') of the targets at each column of `state_action` into `out` (1 x B).
  void target_minimum(const Eigen::Ref<const Matrix>& state_action, Matrix& out) {
    first_target_.predict(state_action, q1_);
    second_target_.predict(state_action, q2_);
    out = q1_.cwiseMin(q2_);
  }

  /// mean (Q1 - y)^2 + mean (Q2 - y)^2 at `state_action` against `target` (1 x B), keeping the
  /// gradients for `step`; no parameter changes, so a caller can refuse a non-finite loss first.
  double squared_error(const Eigen::Ref<const Matrix>& state_action, const Matrix& target) {
    const Scalar inv_b = Scalar(1) / static_cast<Scalar>(state_action.cols());
    error1_ = first_.forward(state_action) - target;
    error2_ = second_.forward(state_action) - target;
    first_.zero_gradients();
    second_.zero_gradients();
    first_.accumulate_gradients(error1_ * (Scalar(2) * inv_b));
    second_.accumulate_gradients(error2_ * (Scalar(2) * inv_b));
    return static_cast<double>((error1_.squaredNorm() + error2_.squaredNorm()) * inv_b);
  }

  /// One Adam step of both critics on the gradients of the last `squared_error`.
  void step() {
    first_adam_.step(first_.parameters(), first_.gradients());
    second_adam_.step(second_.parameters(), second_.gradients());
  }

  /// target <- tau * online + (1 - tau) * target for both.
  void soft_update(double tau) {
    detail::soft_update(first_target_, first_, tau);
    detail::soft_update(second_target_, second_, tau);
  }

  /// Entries critic1, critic2, critic1_target, critic2_target, critic1_adam, critic2_adam.
  void save(Checkpoint& c, const std::string& prefix) const {
    c.put(prefix + "critic1", first_.parameters());
    c.put(prefix + "critic2", second_.parameters());
    c.put(prefix + "critic1_target", first_target_.parameters());
    c.put(prefix + "critic2_target", second_target_.parameters());
    nn::save_adam_state(c, prefix + "critic1_adam", first_adam_);
    nn::save_adam_state(c, prefix + "critic2_adam", second_adam_);
  }

  void load(const Checkpoint& c, const std::string& prefix) {
    c.get(prefix + "critic1", first_.parameters());
    c.get(prefix + "critic2", second_.parameters());
    c.get(prefix + "critic1_target", first_target_.parameters());
    c.get(prefix + "critic2_target", second_target_.parameters());
    nn::load_adam_state(c, prefix + "critic1_adam", first_adam_);
    nn::load_adam_state(c, prefix + "critic2_adam", second_adam_);
  }

  nn::Mlp<Scalar>& first() { return first_; }
  nn::Mlp<Scalar>& second() { return second_; }
  const nn::Mlp<Scalar>& first() const { return first_; }
  const nn::Mlp<Scalar>& second() const { return second_; }

 private:
  static nn::MlpConfig network(Eigen::Index input_dim, const std::vector<Eigen::Index>& hidden) {
    nn::MlpConfig m;
    m.sizes.push_back(input_dim);
    m.sizes.insert(m.sizes.end(), hidden.begin(), hidden.end());
    m.sizes.push_back(1);
    m.hidden = nn::Activation::relu;
    return m;
  }

  nn::Mlp<Scalar> first_, second_, first_target_, second_target_;
  nn::Adam<Scalar> first_adam_, second_adam_;
  Matrix q1_, q2_, error1_, error2_;
};

}  // namespace udil::detail
