#pragma once
/// @file
/// The Adam optimiser (Kingma and Ba 2015) on a flat parameter vector, with the PyTorch and the
/// TensorFlow epsilon conventions, L2 or decoupled weight decay and global-norm gradient clipping.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <udil/core/errors.hpp>
#include <udil/io/settings_record.hpp>

namespace udil::nn {

/// Adam's hyperparameters (defaults: PyTorch's torch.optim.Adam).
struct AdamConfig {
  double learning_rate = 1e-3;  ///< step size alpha (DAC: 1e-3 for D, actor and critics)
  double beta1 = 0.9;           ///< decay of the first-moment estimate, in [0, 1)
  double beta2 = 0.999;         ///< decay of the second-moment estimate, in [0, 1)
  /// Added to sqrt(v_hat) (PyTorch convention); with tensorflow_epsilon, added to sqrt(v) and
  /// so equal to TF's epsilon-hat (TF/Keras default 1e-7).
  double epsilon = 1e-8;
  double weight_decay = 0.0;    ///< L2 coefficient added to the gradient (torch Adam), or decoupled (AdamW)
  double max_grad_norm = 0.0;   ///< clip the gradient's global L2 norm to this value; 0 = no clipping
  bool tensorflow_epsilon = false;      ///< use TF's update lr*sqrt(1-b2^t)/(1-b1^t) * m / (sqrt(v) + eps)
  bool decoupled_weight_decay = false;  ///< AdamW: p -= lr * weight_decay * p instead of L2 in the gradient
  /// Divide every entry's step by the root of the mean of v over the whole vector instead of its
  /// own v, so entries move in proportion to their first moments (their ratio kept) while the
  /// vector's step stays about lr; per-entry Adam moves an entry with a small but steady gradient
  /// as fast as the one with the large gradient.
  bool shared_second_moment = false;

  /// Adds every field to `r` (kept in step with the fields: a resume compares them).
  void record(SettingsRecord& r) const {
    r.add("learning_rate", learning_rate);
    r.add("beta1", beta1);
    r.add("beta2", beta2);
    r.add("epsilon", epsilon);
    r.add("weight_decay", weight_decay);
    r.add("max_grad_norm", max_grad_norm);
    r.add("tensorflow_epsilon", tensorflow_epsilon);
    r.add("decoupled_weight_decay", decoupled_weight_decay);
    r.add("shared_second_moment", shared_second_moment);
  }

  /// Throws udil::InvalidArgument naming the bad field.
  void validate() const {
    auto fail = [](const std::string& what) { throw InvalidArgument("udil::nn::AdamConfig::" + what); };
    if (!(learning_rate >= 0.0)) fail("learning_rate: must be >= 0, got " + std::to_string(learning_rate));
    if (!(beta1 >= 0.0 && beta1 < 1.0)) fail("beta1: must be in [0, 1), got " + std::to_string(beta1));
    if (!(beta2 >= 0.0 && beta2 < 1.0)) fail("beta2: must be in [0, 1), got " + std::to_string(beta2));
    if (!(epsilon > 0.0)) fail("epsilon: must be > 0, got " + std::to_string(epsilon));
    if (!(weight_decay >= 0.0)) fail("weight_decay: must be >= 0, got " + std::to_string(weight_decay));
    if (!(max_grad_norm >= 0.0)) fail("max_grad_norm: must be >= 0, got " + std::to_string(max_grad_norm));
  }
};

/// Adam state (first and second moments, step count) for one flat parameter vector. Steps do not
/// allocate. The coefficients are computed in double, the element-wise update in Scalar.
template <class Scalar>
class Adam {
 public:
  using VectorType = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// An optimiser for `parameter_count` parameters, moments zero.
  Adam(const AdamConfig& config, Eigen::Index parameter_count) : config_(config) {
    config_.validate();
    if (parameter_count < 0)
      throw InvalidArgument("udil::nn::Adam: parameter_count must be >= 0, got " +
                            std::to_string(parameter_count));
    m_.setZero(parameter_count);
    v_.setZero(parameter_count);
  }

  /// One update of `parameters` in place from `gradients` (same size as the optimiser).
  void step(Eigen::Ref<VectorType> parameters, const Eigen::Ref<const VectorType>& gradients) {
    if (parameters.size() != m_.size() || gradients.size() != m_.size())
      throw InvalidArgument("udil::nn::Adam::step: optimiser has " + std::to_string(m_.size()) +
                            " parameters but got " + std::to_string(parameters.size()) +
                            " parameters and " + std::to_string(gradients.size()) + " gradients");
    double scale = 1.0;
    last_gradient_norm_ = config_.max_grad_norm > 0.0 ? static_cast<double>(gradients.norm()) : 0.0;
    // torch.nn.utils.clip_grad_norm_: scale by max / (norm + 1e-6) when that is below 1.
    if (config_.max_grad_norm > 0.0 && last_gradient_norm_ > config_.max_grad_norm)
      scale = config_.max_grad_norm / (last_gradient_norm_ + 1e-6);
    ++step_count_;
    const double t = static_cast<double>(step_count_);
    const double correction1 = 1.0 - std::pow(config_.beta1, t);
    const double correction2 = 1.0 - std::pow(config_.beta2, t);
    const auto b1 = static_cast<Scalar>(config_.beta1), b2 = static_cast<Scalar>(config_.beta2);
    const auto g_scale = static_cast<Scalar>(scale);
    const auto l2 = static_cast<Scalar>(config_.decoupled_weight_decay ? 0.0 : config_.weight_decay);
    if (config_.decoupled_weight_decay && config_.weight_decay > 0.0)
      parameters *= static_cast<Scalar>(1.0 - config_.learning_rate * config_.weight_decay);
    const auto eps = static_cast<Scalar>(config_.epsilon);
    // PyTorch: p -= lr / c1 * m / (sqrt(v) / sqrt(c2) + eps); TF: p -= lr sqrt(c2) / c1 * m / (sqrt(v) + eps).
    const auto step_size = static_cast<Scalar>(config_.tensorflow_epsilon
                                                   ? config_.learning_rate * std::sqrt(correction2) / correction1
                                                   : config_.learning_rate / correction1);
    const auto v_scale = static_cast<Scalar>(config_.tensorflow_epsilon ? 1.0 : 1.0 / std::sqrt(correction2));
    // Chunk by chunk, so each chunk's p, g, m, v stay in L1 across the three vectorised passes
    // (one trip through memory instead of three; the same operations, so the same bits).
    constexpr Eigen::Index chunk = 1024;
    // The moments of one chunk (l2 enters them as torch's weight_decay does).
    const auto update_moments = [&](Eigen::Index start, Eigen::Index len) {
      const auto p = parameters.segment(start, len).array();
      const auto g = gradients.segment(start, len).array();
      auto m = m_.segment(start, len).array();
      auto v = v_.segment(start, len).array();
      if (l2 != Scalar(0)) {
        m = b1 * m + (Scalar(1) - b1) * (g_scale * g + l2 * p);
        v = b2 * v + (Scalar(1) - b2) * (g_scale * g + l2 * p).square();
      } else {
        m = b1 * m + (Scalar(1) - b1) * g_scale * g;
        v = b2 * v + (Scalar(1) - b2) * (g_scale * g).square();
      }
    };
    if (config_.shared_second_moment) {
      for (Eigen::Index start = 0; start < m_.size(); start += chunk)
        update_moments(start, std::min(chunk, m_.size() - start));
      const double mean_v = m_.size() > 0 ? v_.template cast<double>().mean() : 0.0;
      const auto root = static_cast<Scalar>(std::sqrt(mean_v)) * v_scale;
      parameters.array() -= step_size * m_.array() / (root + eps);
      return;
    }
    for (Eigen::Index start = 0; start < m_.size(); start += chunk) {
      const Eigen::Index len = std::min(chunk, m_.size() - start);
      update_moments(start, len);
      parameters.segment(start, len).array() -=
          step_size * m_.segment(start, len).array() /
          (v_.segment(start, len).array().sqrt() * v_scale + eps);
    }
  }

  /// As above, for a parameter view returned by value (e.g. `adam.step(mlp.parameters(), mlp.gradients())`).
  void step(Eigen::Map<VectorType> parameters, const Eigen::Ref<const VectorType>& gradients) {
    step(Eigen::Ref<VectorType>(parameters), gradients);
  }

  /// Changes the step size (for schedules); the moments are kept.
  void set_learning_rate(double lr) {
    if (!(lr >= 0.0))
      throw InvalidArgument("udil::nn::Adam::set_learning_rate: must be >= 0, got " + std::to_string(lr));
    config_.learning_rate = lr;
  }
  /// The current step size.
  double learning_rate() const noexcept { return config_.learning_rate; }
  /// The configuration (with the current learning rate).
  const AdamConfig& config() const noexcept { return config_; }
  /// Number of parameters this optimiser updates.
  Eigen::Index parameter_count() const noexcept { return m_.size(); }

  /// Number of steps taken (t in the bias corrections).
  std::int64_t step_count() const noexcept { return step_count_; }
  /// First-moment estimate m.
  const VectorType& first_moment() const noexcept { return m_; }
  /// Second-moment estimate v.
  const VectorType& second_moment() const noexcept { return v_; }
  /// The gradient's global norm before clipping at the last step (0 when clipping is off).
  double last_gradient_norm() const noexcept { return last_gradient_norm_; }
  /// Restores a checkpointed state.
  void set_state(const Eigen::Ref<const VectorType>& first_moment,
                 const Eigen::Ref<const VectorType>& second_moment, std::int64_t step_count) {
    if (first_moment.size() != m_.size() || second_moment.size() != m_.size() || step_count < 0)
      throw InvalidArgument("udil::nn::Adam::set_state: expected two moment vectors of size " +
                            std::to_string(m_.size()) + " and a step count >= 0, got sizes " +
                            std::to_string(first_moment.size()) + ", " +
                            std::to_string(second_moment.size()) + " and step count " +
                            std::to_string(step_count));
    m_ = first_moment;
    v_ = second_moment;
    step_count_ = step_count;
  }
  /// Zeroes the moments and the step count.
  void reset() noexcept {
    m_.setZero();
    v_.setZero();
    step_count_ = 0;
  }

 private:
  AdamConfig config_;
  VectorType m_, v_;
  std::int64_t step_count_ = 0;
  double last_gradient_norm_ = 0.0;
};

}  // namespace udil::nn
