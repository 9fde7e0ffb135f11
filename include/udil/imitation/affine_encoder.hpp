#pragma once
/// @file
/// The learner encoder g of UDIL: an affine map z = W s + b from the learner state to the expert's
/// Dim-dimensional task-relevant embedding, with every entry of W (and b) bounded in magnitude by a
/// sigmoid squashing of raw parameters (paper, appendix "Learner Encoder": at most 5).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/nn/mlp.hpp>
#include <utility>
#include <vector>

namespace udil {

/// The interval every entry of W and b lies in, and how W is made of raw parameters.
enum class WeightRange {
  symmetric,    ///< (-M, M): M (2 sigmoid(theta) - 1)
  nonnegative,  ///< (0, M): M sigmoid(theta), the paper's "sigmoid that scales the weights" read
                ///< literally; fixes the sign of every weight, so g cannot mirror an axis
  /// Row i of W is a_i p_i: a scale a_i = M sigmoid(theta_a_i) in (0, M) times a point p_i of the
  /// probability simplex over the row's entries (a softmax of the row's raw parameters), so the
  /// entries compete for the row's weight: one grows only as the others shrink. b as nonnegative.
  simplex
};

/// Settings of an AffineEncoder.
struct AffineEncoderConfig {
  Eigen::Index input_dim = 0;                ///< learner state size (> 0)
  Eigen::Index output_dim = Eigen::Dynamic;  ///< embedding size; required when Dim is
                                             ///< Eigen::Dynamic, else Dim or left unset
  bool use_bias = false;       ///< learn b too (paper: HalfCheetah yes, Hopper and Walker no)
  double max_magnitude = 5.0;  ///< bound M on |W_ij| and |b_i| (paper: 5)
  WeightRange range = WeightRange::symmetric;  ///< (-M, M) or (0, M)
  /// Raw parameters start ~ U(-a, a) with a = init_scale / sqrt(input_dim), i.e. PyTorch's
  /// nn.Linear default for init_scale = 1; W then starts near M/2 times that.
  double init_scale = 1.0;
  /// Where W's entries start: the raw weights spread by init_scale around this value's preimage
  /// (strictly inside the range). Unset: the range's centre, 0 (symmetric) or M / 2 (nonnegative),
  /// where a nonnegative g starts by mixing every state entry into every embedding entry at about
  /// M / 2. b always starts near the centre.
  std::optional<double> initial_weight{};
  /// Bound c on the raw parameters, |theta| <= c, kept by `clamp_to_logit_bound` after each
  /// optimiser step: W stays within [squash(-c), squash(c)], so an entry pushed to an end of its
  /// range does not drift deep into the flat part of the squashing and returns sooner when the
  /// gradient turns. Unset: unbounded (the paper).
  std::optional<double> logit_bound{};
  /// Which entries of W may be nonzero (output_dim x input_dim; every row with at least one): the
  /// others are held at 0 and never trained, so embedding entry k mixes only the learner entries
  /// its row allows (e.g. its own counterpart, when the bodies share a state layout). Empty: every
  /// entry (the paper).
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> support{};
};

/// z = W s + b per column, W = M (2 sigmoid(theta_W) - 1), b = M (2 sigmoid(theta_b) - 1), so
/// |W_ij|, |b_i| < M (WeightRange::nonnegative: W = M sigmoid(theta_W), b likewise;
/// WeightRange::simplex: W_ij = a_i softmax_j(theta_W_i.), a_i = M sigmoid(theta_a_i)). After
/// `standardize_inputs`, s is replaced by (s - mean) / sd of the learner states given there, so W
/// is in units of each entry's spread. Dim is the embedding size (fixed, or Eigen::Dynamic). The
/// selection form (selection()) copies chosen state entries and has no trainable parameters.
template <int Dim, class Scalar = float>
class AffineEncoder {
  static_assert(Dim == Eigen::Dynamic || Dim > 0,
                "udil::AffineEncoder<Dim>: Dim must be positive or Eigen::Dynamic");
  static_assert(std::is_floating_point_v<Scalar>,
                "udil::AffineEncoder: Scalar must be float or double");

 public:
  /// The embedding size fixed at compile time (Eigen::Dynamic if chosen at run time).
  static constexpr int output_size = Dim;
  /// The scalar type of states, embeddings and parameters.
  using ScalarType = Scalar;
  /// A batch of embeddings (Dim x batch).
  using OutputMatrix = Eigen::Matrix<Scalar, Dim, Eigen::Dynamic>;
  /// The effective weight matrix (Dim x input_dim).
  using WeightMatrix = Eigen::Matrix<Scalar, Dim, Eigen::Dynamic>;
  /// The effective bias (Dim).
  using BiasVector = Eigen::Matrix<Scalar, Dim, 1>;

  /// A trainable encoder with raw parameters drawn from `rng` (theta_W column-major, then theta_b,
  /// then, for WeightRange::simplex, the rows' scales theta_a).
  AffineEncoder(const AffineEncoderConfig& config, Rng& rng) : config_(config) {
    validate();
    const Eigen::Index out = config_.output_dim, in = config_.input_dim;
    const bool simplex = config_.range == WeightRange::simplex;
    parameters_.resize(out * in + (config_.use_bias ? out : 0) + (simplex ? out : 0));
    const double bound = config_.init_scale / std::sqrt(static_cast<double>(in));
    // A simplex row starts near uniform shares; a squashed entry at initial_weight's preimage.
    const double centre =
        config_.initial_weight && !simplex ? preimage(*config_.initial_weight) : 0.0;
    const Eigen::Index spread = out * in + (config_.use_bias ? out : 0);
    for (Eigen::Index i = 0; i < spread; ++i)
      parameters_(i) = static_cast<Scalar>((i < out * in ? centre : 0.0) + rng.uniform(-bound, bound));
    for (Eigen::Index i = 0; i < (simplex ? out : 0); ++i)
      parameters_(spread + i) = static_cast<Scalar>(preimage(
          config_.initial_weight ? *config_.initial_weight * static_cast<double>(allowed(i))
                                 : config_.max_magnitude / 2));
    gradients_.setZero(parameters_.size());
    if (config_.support.size()) support_mask_ = config_.support.template cast<Scalar>().matrix();
    weights_.setZero(out, in);
    bias_.setZero(out);
  }

  /// The fixed selection form z_k = s_{dims[k]} (for domains that share a state layout): no
  /// parameters, backward() does nothing.
  static AffineEncoder selection(Eigen::Index input_dim, const std::vector<Eigen::Index>& dims) {
    if (Dim != Eigen::Dynamic && static_cast<Eigen::Index>(dims.size()) != Dim)
      throw InvalidArgument("udil::AffineEncoder::selection: " + std::to_string(dims.size()) +
                            " dimensions selected but the encoder's Dim is " + std::to_string(Dim));
    if (dims.empty())
      throw InvalidArgument("udil::AffineEncoder::selection: no dimensions selected");
    AffineEncoder encoder;
    encoder.config_.input_dim = input_dim;
    encoder.config_.output_dim = static_cast<Eigen::Index>(dims.size());
    encoder.weights_.setZero(encoder.config_.output_dim, input_dim);
    encoder.bias_.setZero(encoder.config_.output_dim);
    for (std::size_t k = 0; k < dims.size(); ++k) {
      if (dims[k] < 0 || dims[k] >= input_dim)
        throw InvalidArgument("udil::AffineEncoder::selection: dims[" + std::to_string(k) +
                              "] = " + std::to_string(dims[k]) + " is outside the state of size " +
                              std::to_string(input_dim));
      encoder.weights_(static_cast<Eigen::Index>(k), dims[k]) = Scalar(1);
    }
    encoder.selection_ = true;
    return encoder;
  }

  /// The configuration (for the selection form: input and output sizes only).
  const AffineEncoderConfig& config() const noexcept { return config_; }
  /// Learner state size.
  Eigen::Index input_dim() const noexcept { return config_.input_dim; }
  /// Embedding size.
  Eigen::Index output_dim() const noexcept { return config_.output_dim; }
  /// Number of raw parameters (0 for the selection form).
  Eigen::Index parameter_count() const noexcept { return parameters_.size(); }
  /// Whether this encoder learns (false for the selection form).
  bool trainable() const noexcept { return !selection_; }

  /// From now on W acts on (s - mean) / sd, mean and sd of the columns of `states` (input_dim x n,
  /// n >= 2; e.g. the learner's warm-up states): a joint velocity with a spread of 10 and a
  /// position with a spread of 0.1 then weigh alike. An entry without spread is only centred.
  void standardize_inputs(const Eigen::Ref<const nn::Matrix<Scalar>>& states) {
    if (selection_)
      throw InvalidArgument("udil::AffineEncoder::standardize_inputs: the selection form is fixed");
    check_states(states, "standardize_inputs");
    if (states.cols() < 2 || !states.allFinite())
      throw InvalidArgument(
          "udil::AffineEncoder::standardize_inputs: needs at least 2 finite states, got " +
          std::to_string(states.cols()) + (states.allFinite() ? "" : " with non-finite entries"));
    const Eigen::MatrixXd x = states.template cast<double>();
    const Eigen::VectorXd mean = x.rowwise().mean();
    set_input_standardization(mean.cast<Scalar>(), inverse_spread(x));
  }
  /// As standardize_inputs, but each entry is divided by the sd of its change per step,
  /// `next_states - states` (pairs of consecutive states, one per column): every entry's step then
  /// has unit spread, so an entry that drifts slowly but steadily (a torso's x) weighs as much per
  /// step in z as one that jumps every step (a velocity).
  void standardize_inputs_by_steps(const Eigen::Ref<const nn::Matrix<Scalar>>& states,
                                   const Eigen::Ref<const nn::Matrix<Scalar>>& next_states) {
    if (selection_)
      throw InvalidArgument(
          "udil::AffineEncoder::standardize_inputs_by_steps: the selection form is fixed");
    check_states(states, "standardize_inputs_by_steps");
    check_states(next_states, "standardize_inputs_by_steps");
    if (states.cols() < 2 || next_states.cols() != states.cols() || !states.allFinite() ||
        !next_states.allFinite())
      throw InvalidArgument(
          "udil::AffineEncoder::standardize_inputs_by_steps: needs at least 2 finite pairs of "
          "states, got " + std::to_string(states.cols()) + " and " +
          std::to_string(next_states.cols()) + " states");
    const Eigen::MatrixXd x = states.template cast<double>();
    const Eigen::VectorXd mean = x.rowwise().mean();
    set_input_standardization(mean.cast<Scalar>(),
                              inverse_spread(next_states.template cast<double>() - x));
  }
  /// Sets the standardisation directly (e.g. from a checkpoint): inputs become
  /// (s - shift) .* inverse_scale.
  void set_input_standardization(const nn::Vector<Scalar>& shift,
                                 const nn::Vector<Scalar>& inverse_scale) {
    if (shift.size() != input_dim() || inverse_scale.size() != input_dim())
      throw InvalidArgument("udil::AffineEncoder::set_input_standardization: sizes " +
                            std::to_string(shift.size()) + " and " +
                            std::to_string(inverse_scale.size()) + ", expected " +
                            std::to_string(input_dim()));
    input_shift_ = shift;
    input_inverse_scale_ = inverse_scale;
  }
  /// Whether inputs are standardised (standardize_inputs or set_input_standardization was called).
  bool standardizes_inputs() const noexcept { return input_shift_.size() != 0; }
  /// The standardisation's mean (empty when inputs are not standardised).
  const nn::Vector<Scalar>& input_shift() const noexcept { return input_shift_; }
  /// The standardisation's 1 / sd (empty when inputs are not standardised).
  const nn::Vector<Scalar>& input_inverse_scale() const noexcept { return input_inverse_scale_; }

  /// z = W s + b for a batch of states (input_dim x batch); z becomes (output_dim x batch).
  template <class OutDerived>
  void forward(const Eigen::Ref<const nn::Matrix<Scalar>>& states,
               Eigen::PlainObjectBase<OutDerived>& z) {
    check_states(states, "forward");
    update_effective();
    z.resize(output_dim(), states.cols());
    z.noalias() = weights_ * standardized(states);
    if (config_.use_bias && !selection_) z.colwise() += bias_;
  }

  /// Adds dL/dtheta into gradients() given dL/dz (output_dim x batch) for `states` (input_dim x
  /// batch).
  void backward(const Eigen::Ref<const nn::Matrix<Scalar>>& states,
                const Eigen::Ref<const nn::Matrix<Scalar>>& grad_z) {
    check_states(states, "backward");
    if (grad_z.rows() != output_dim() || grad_z.cols() != states.cols())
      throw InvalidArgument("udil::AffineEncoder::backward: gradient is " +
                            std::to_string(grad_z.rows()) + " x " + std::to_string(grad_z.cols()) +
                            " but the embedding batch is " + std::to_string(output_dim()) + " x " +
                            std::to_string(states.cols()));
    if (selection_) return;
    const Eigen::Index out = output_dim(), in = input_dim();
    weight_gradient_.resize(out, in);
    weight_gradient_.noalias() = grad_z * standardized(states).transpose();
    if (support_mask_.size()) weight_gradient_.array() *= support_mask_.array();
    add_weight_gradient(weight_gradient_);
    if (config_.use_bias) {
      Eigen::Map<const nn::Vector<Scalar>> theta_b(parameters_.data() + out * in, out);
      Eigen::Map<nn::Vector<Scalar>> grad_b(gradients_.data() + out * in, out);
      grad_b.array() += grad_z.rowwise().sum().array() * squash_derivative(theta_b.array());
    }
  }

  /// Adds the gradient of l2 sum_ij W_ij^2 + l1 sum_ij |W_ij| (the effective weights, not the raw
  /// parameters; the bias is not priced) into gradients(); the selection form has none.
  void add_weight_penalty_gradient(Scalar l2, Scalar l1 = Scalar(0)) {
    if (selection_) return;
    update_effective();
    if (l2 != Scalar(0)) add_weight_gradient((Scalar(2) * l2 * weights_.array()).matrix());
    if (l1 != Scalar(0)) add_weight_gradient((l1 * weights_.array().sign()).matrix());
  }

  /// The effective W (output_dim x input_dim) for the current parameters.
  const WeightMatrix& weights() {
    update_effective();
    return weights_;
  }
  /// The effective b (zero without bias) for the current parameters.
  const BiasVector& bias() {
    update_effective();
    return bias_;
  }

  /// Sets the raw parameters so that W equals `weights` (output_dim x input_dim, every entry of
  /// the support strictly inside the range and every other 0; e.g. a trainable g started at a
  /// known map, to test whether training keeps it); the bias, if any, is left as it is. Throws
  /// InvalidArgument for the selection form, another shape or an entry outside the open range.
  void set_weights(const Eigen::Ref<const nn::Matrix<Scalar>>& weights) {
    if (selection_)
      throw InvalidArgument("udil::AffineEncoder::set_weights: the selection form is fixed");
    if (weights.rows() != output_dim() || weights.cols() != input_dim())
      throw InvalidArgument("udil::AffineEncoder::set_weights: weights are " +
                            std::to_string(weights.rows()) + " x " + std::to_string(weights.cols()) +
                            ", expected " + std::to_string(output_dim()) + " x " +
                            std::to_string(input_dim()));
    const bool simplex = config_.range == WeightRange::simplex;
    const double low = config_.range == WeightRange::symmetric ? -config_.max_magnitude : 0.0;
    Eigen::Map<nn::Matrix<Scalar>> theta_w(parameters_.data(), output_dim(), input_dim());
    const auto entry = [&](Eigen::Index i, Eigen::Index j) {
      return "udil::AffineEncoder::set_weights: entry (" + std::to_string(i) + ", " +
             std::to_string(j) + ") = " + std::to_string(static_cast<double>(weights(i, j)));
    };
    for (Eigen::Index i = 0; i < weights.rows(); ++i) {
      double row_sum = 0;
      for (Eigen::Index j = 0; j < weights.cols(); ++j) {
        const double w = static_cast<double>(weights(i, j));
        if (config_.support.size() && !config_.support(i, j)) {
          if (w != 0) throw InvalidArgument(entry(i, j) + " lies outside g's support");
          continue;
        }
        if (!(w > low && w < config_.max_magnitude))
          throw InvalidArgument(entry(i, j) + " is outside the open range of g's weights");
        row_sum += w;
        if (!simplex) theta_w(i, j) = static_cast<Scalar>(preimage(w));
      }
      if (!simplex) continue;
      if (!(row_sum < config_.max_magnitude))
        throw InvalidArgument("udil::AffineEncoder::set_weights: row " + std::to_string(i) +
                              " sums to " + std::to_string(row_sum) +
                              ", not below the bound on a simplex row's scale");
      for (Eigen::Index j = 0; j < weights.cols(); ++j)
        theta_w(i, j) = static_cast<Scalar>(
            std::log(std::max(static_cast<double>(weights(i, j)) / row_sum, 1e-300)));
      parameters_(scale_offset() + i) = static_cast<Scalar>(preimage(row_sum));
    }
    update_effective();
  }

  /// From now on only the entries `support` allows may be nonzero (output_dim x input_dim, every
  /// row with an entry, none outside the current support): the others drop to 0 and stay there,
  /// the kept ones keep their values. E.g. to prune a learned g to its strongest entries.
  void restrict_support(const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& support) {
    if (selection_)
      throw InvalidArgument("udil::AffineEncoder::restrict_support: the selection form is fixed");
    if (config_.support.size() && support.rows() == config_.support.rows() &&
        support.cols() == config_.support.cols() && (support && !config_.support).any())
      throw InvalidArgument(
          "udil::AffineEncoder::restrict_support: allows an entry outside g's current support");
    update_effective();
    AffineEncoderConfig restricted = config_;
    restricted.support = support;
    std::swap(config_, restricted);
    try {
      validate();
    } catch (...) {
      std::swap(config_, restricted);
      throw;
    }
    // A simplex row's kept shares renormalise among themselves; its scale shrinks to their
    // weights' sum, so that each keeps its value.
    const WeightMatrix before = weights_;
    support_mask_ = config_.support.template cast<Scalar>().matrix();
    if (config_.range == WeightRange::simplex)
      for (Eigen::Index i = 0; i < output_dim(); ++i)
        parameters_(scale_offset() + i) = static_cast<Scalar>(preimage(
            static_cast<double>(config_.support.row(i).select(before.row(i).array(), 0).sum())));
    update_effective();
  }

  /// Clamps the raw parameters to +- AffineEncoderConfig::logit_bound (no-op when unset); call it
  /// after each optimiser step.
  void clamp_to_logit_bound() {
    if (!config_.logit_bound) return;
    const auto c = static_cast<Scalar>(*config_.logit_bound);
    parameters_ = parameters_.cwiseMax(-c).cwiseMin(c);
  }

  /// Raw parameters theta (theta_W column-major, then theta_b), one flat buffer.
  Eigen::Map<nn::Vector<Scalar>> parameters() noexcept {
    return {parameters_.data(), parameters_.size()};
  }
  /// Read-only raw parameters.
  Eigen::Map<const nn::Vector<Scalar>> parameters() const noexcept {
    return {parameters_.data(), parameters_.size()};
  }
  /// Accumulated dL/dtheta, same layout as parameters().
  Eigen::Map<nn::Vector<Scalar>> gradients() noexcept {
    return {gradients_.data(), gradients_.size()};
  }
  /// Read-only gradients.
  Eigen::Map<const nn::Vector<Scalar>> gradients() const noexcept {
    return {gradients_.data(), gradients_.size()};
  }
  /// Sets gradients() to zero.
  void zero_gradients() noexcept { gradients_.setZero(); }

 private:
  // 1 / sd of each row (1 where a row is constant).
  static nn::Vector<Scalar> inverse_spread(const Eigen::MatrixXd& x) {
    const Eigen::VectorXd mean = x.rowwise().mean();
    const Eigen::ArrayXd sd = (x.colwise() - mean).array().square().rowwise().mean().sqrt();
    return (sd > 1e-12).select(1.0 / sd, 1.0).cast<Scalar>().matrix();
  }
  AffineEncoder() = default;

  void validate() {
    if (Dim != Eigen::Dynamic) {
      if (config_.output_dim == Eigen::Dynamic) config_.output_dim = Dim;
      if (config_.output_dim != Dim)
        throw InvalidArgument(
            "udil::AffineEncoderConfig::output_dim: " + std::to_string(config_.output_dim) +
            " disagrees with the encoder's fixed Dim " + std::to_string(Dim));
    }
    if (config_.output_dim <= 0)
      throw InvalidArgument(
          "udil::AffineEncoderConfig::output_dim: must be set (> 0) for "
          "AffineEncoder<Eigen::Dynamic>");
    if (config_.input_dim <= 0)
      throw InvalidArgument("udil::AffineEncoderConfig::input_dim: must be > 0, got " +
                            std::to_string(config_.input_dim));
    if (!(config_.max_magnitude > 0.0))
      throw InvalidArgument("udil::AffineEncoderConfig::max_magnitude: must be > 0, got " +
                            std::to_string(config_.max_magnitude));
    if (!(config_.init_scale >= 0.0))
      throw InvalidArgument("udil::AffineEncoderConfig::init_scale: must be >= 0, got " +
                            std::to_string(config_.init_scale));
    if (config_.logit_bound && !(*config_.logit_bound > 0.0 && std::isfinite(*config_.logit_bound)))
      throw InvalidArgument("udil::AffineEncoderConfig::logit_bound: must be a finite number > 0, got " +
                            std::to_string(*config_.logit_bound));
    if (config_.support.size()) {
      if (config_.support.rows() != config_.output_dim || config_.support.cols() != config_.input_dim)
        throw InvalidArgument("udil::AffineEncoderConfig::support: is " +
                              std::to_string(config_.support.rows()) + " x " +
                              std::to_string(config_.support.cols()) + ", expected " +
                              std::to_string(config_.output_dim) + " x " +
                              std::to_string(config_.input_dim));
      for (Eigen::Index i = 0; i < config_.support.rows(); ++i)
        if (!config_.support.row(i).any())
          throw InvalidArgument("udil::AffineEncoderConfig::support: row " + std::to_string(i) +
                                " allows no learner entry (embedding entry " + std::to_string(i) +
                                " would be constant)");
    }
    if (config_.initial_weight) {
      const double w = *config_.initial_weight, m = config_.max_magnitude;
      const double low = config_.range == WeightRange::symmetric ? -m : 0.0;
      if (!(w > low && w < m))
        throw InvalidArgument("udil::AffineEncoderConfig::initial_weight: must lie strictly inside (" +
                              std::to_string(low) + ", " + std::to_string(m) + "), got " +
                              std::to_string(w));
      if (config_.range == WeightRange::simplex)
        for (Eigen::Index i = 0; i < config_.output_dim; ++i)
          if (!(w * static_cast<double>(allowed(i)) < m))
            throw InvalidArgument(
                "udil::AffineEncoderConfig::initial_weight: " + std::to_string(w) +
                " on each of row " + std::to_string(i) + "'s " + std::to_string(allowed(i)) +
                " entries makes its simplex scale reach the bound " + std::to_string(m));
    }
  }

  // Entries row i of W may use.
  Eigen::Index allowed(Eigen::Index i) const {
    return config_.support.size() ? config_.support.row(i).count() : config_.input_dim;
  }
  // Where a simplex encoder's row scales start in parameters_.
  Eigen::Index scale_offset() const {
    return config_.output_dim * (config_.input_dim + (config_.use_bias ? 1 : 0));
  }
  // theta with squash(theta) = value (the value strictly inside the range).
  double preimage(double value) const {
    return 2.0 * std::atanh((value - static_cast<double>(squash_offset())) /
                            static_cast<double>(squash_scale()));
  }

  template <class Check>
  void check_states(const Check& states, const char* where) const {
    if (states.rows() != input_dim())
      throw InvalidArgument(std::string("udil::AffineEncoder::") + where + ": states have " +
                            std::to_string(states.rows()) + " rows but the encoder expects " +
                            std::to_string(input_dim()));
  }

  // Both ranges are c0 + c1 tanh(t / 2): M (2 sigmoid(t) - 1) = M tanh(t / 2), and
  // M sigmoid(t) = M / 2 + M / 2 tanh(t / 2).
  // A simplex encoder's scales and bias use the nonnegative squash.
  Scalar squash_offset() const {
    return config_.range == WeightRange::symmetric ? Scalar(0)
                                                   : static_cast<Scalar>(config_.max_magnitude / 2);
  }
  Scalar squash_scale() const {
    return static_cast<Scalar>(config_.range == WeightRange::symmetric ? config_.max_magnitude
                                                                       : config_.max_magnitude / 2);
  }
  template <class Array>
  auto squash(const Array& theta) const {
    return squash_offset() + squash_scale() * (Scalar(0.5) * theta).tanh();
  }
  template <class Array>
  auto squash_derivative(const Array& theta) const {
    return Scalar(0.5) * squash_scale() * (Scalar(1) - (Scalar(0.5) * theta).tanh().square());
  }

  // The states W acts on: as given, or standardised into a workspace.
  const Eigen::Ref<const nn::Matrix<Scalar>> standardized(
      const Eigen::Ref<const nn::Matrix<Scalar>>& states) {
    if (!standardizes_inputs()) return states;
    standardized_ =
        ((states.colwise() - input_shift_).array().colwise() * input_inverse_scale_.array())
            .matrix();
    return standardized_;
  }

  // Adds dL/dtheta for a given dL/dW (output_dim x input_dim, 0 outside the support).
  void add_weight_gradient(const nn::Matrix<Scalar>& grad_weights) {
    const Eigen::Index out = output_dim(), in = input_dim();
    Eigen::Map<const nn::Matrix<Scalar>> theta_w(parameters_.data(), out, in);
    Eigen::Map<nn::Matrix<Scalar>> grad_w(gradients_.data(), out, in);
    if (config_.range != WeightRange::simplex) {
      grad_w.array() += grad_weights.array() * squash_derivative(theta_w.array());
      return;
    }
    // W_ij = a_i p_ij: dL/da_i = sum_j G_ij p_ij, dL/dtheta_ij = a_i p_ij (G_ij - sum_l p_il G_il).
    update_effective();
    Eigen::Map<const nn::Vector<Scalar>> theta_a(parameters_.data() + scale_offset(), out);
    Eigen::Map<nn::Vector<Scalar>> grad_a(gradients_.data() + scale_offset(), out);
    const nn::Vector<Scalar> mean_g = (grad_weights.array() * shares_.array()).rowwise().sum();
    grad_w.array() +=
        ((grad_weights.colwise() - mean_g).array() * shares_.array()).colwise() * scales_.array();
    grad_a.array() += mean_g.array() * squash_derivative(theta_a.array());
  }

  void update_effective() {
    if (selection_) return;
    const Eigen::Index out = output_dim(), in = input_dim();
    Eigen::Map<const nn::Matrix<Scalar>> theta_w(parameters_.data(), out, in);
    if (config_.range == WeightRange::simplex) {
      Eigen::Map<const nn::Vector<Scalar>> theta_a(parameters_.data() + scale_offset(), out);
      shares_ = (theta_w.colwise() - theta_w.rowwise().maxCoeff()).array().exp().matrix();
      if (support_mask_.size()) shares_.array() *= support_mask_.array();
      shares_.array().colwise() /= shares_.array().rowwise().sum();
      scales_ = squash(theta_a.array()).matrix();
      weights_ = (shares_.array().colwise() * scales_.array()).matrix();
    } else {
      weights_.array() = squash(theta_w.array());
    }
    if (support_mask_.size()) weights_.array() *= support_mask_.array();
    if (config_.use_bias) {
      Eigen::Map<const nn::Vector<Scalar>> theta_b(parameters_.data() + out * in, out);
      bias_.array() = squash(theta_b.array());
    }
  }

  AffineEncoderConfig config_;
  nn::Vector<Scalar> parameters_, gradients_;
  WeightMatrix weights_;
  BiasVector bias_;
  nn::Matrix<Scalar> weight_gradient_, standardized_;
  nn::Matrix<Scalar> support_mask_;  // config_.support as 1 / 0 (empty: every entry)
  nn::Matrix<Scalar> shares_;        // WeightRange::simplex: each row's point p_i of the simplex
  nn::Vector<Scalar> scales_;        // WeightRange::simplex: each row's scale a_i
  nn::Vector<Scalar> input_shift_, input_inverse_scale_;  // empty: inputs used as given
  bool selection_ = false;
};

}  // namespace udil
