#pragma once
/// @file
/// The UDIL/DAC discriminator D: an MLP on embedded transitions (z, z') (the time-invariance
/// constraint) or on single embeddings z (the ablation), returning logits. Trained with sigmoid
/// cross-entropy (expert = 1, learner = 0) plus a WGAN-GP gradient penalty whose parameter
/// gradient is computed exactly (double backpropagation through the network).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/settings_record.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/products.hpp>

namespace udil {

/// How the imitation reward is formed from the discriminator logit D (DAC's two forms).
enum class RewardForm {
  airl,  ///< r = D = log sigmoid(D) - log(1 - sigmoid(D)) (DAC default)
  gail   ///< r = -log(1 - sigmoid(D) + 1e-8)
};

/// What D's network sees of a transition (z, z').
enum class TransitionFeatures {
  stacked,     ///< [z; z'] (DAC, the paper)
  /// [z; z' - z]: the same information, but a step much smaller than the spread of z (a walker's
  /// torso moves 0.02-0.25 m per step over a range of 5-250 m) is then an input of its own.
  difference,
  /// z' - z alone: D, and so the reward, cannot depend on where in z a transition lies, only on
  /// its step (a walker's progress, wherever its torso is; a body that cannot reach the expert's
  /// positions is then not told apart by them).
  change
};

/// Settings of a Discriminator (defaults: DAC).
struct DiscriminatorConfig {
  Eigen::Index embedding_dim = Eigen::Dynamic;  ///< size of z; required when Dim is Eigen::Dynamic
  bool transitions = true;                      ///< input (z, z') (paper) or z alone (ablation)
  std::vector<Eigen::Index> hidden = {256, 256};  ///< hidden widths (DAC: 256, 256)
  nn::Activation activation = nn::Activation::tanh;  ///< hidden activation (DAC: tanh)
  nn::Init init = nn::Init::orthogonal;         ///< initialiser (DAC: orthogonal)
  double gain = 1.0;                            ///< orthogonal gain (DAC: 1)
  nn::AdamConfig optimizer{};                   ///< Adam settings (DAC: lr 1e-3)
  double gradient_penalty = 10.0;               ///< WGAN-GP coefficient lambda (DAC: 10); 0 disables it
  /// What the network sees of a transition (DAC and the paper: stacked); unused on single states.
  TransitionFeatures features = TransitionFeatures::stacked;
  /// Standardise each network input by the mean and standard deviation set by `standardize`
  /// (usually the expert's), so that the penalty's unit gradient norm is measured in units of the
  /// inputs' spread rather than in the units of the states (DAC and the paper: false).
  bool standardize_inputs = false;

  /// Adds every field to `r` (kept in step with the fields: a resume compares them).
  void record(SettingsRecord& r) const {
    r.add("embedding_dim", embedding_dim);
    r.add("transitions", transitions);
    r.add("hidden", hidden);
    r.add("activation", activation);
    r.add("init", init);
    r.add("gain", gain);
    r.add_group("optimizer.", optimizer);
    r.add("gradient_penalty", gradient_penalty);
    r.add("features", features);
    r.add("standardize_inputs", standardize_inputs);
  }
};

/// The result of one discriminator loss evaluation (values before the optimiser step).
struct DiscriminatorStats {
  double loss = 0.0;             ///< cross_entropy + penalty
  double cross_entropy = 0.0;    ///< weighted mean over the expert batch + over the learner batch
  double penalty = 0.0;          ///< lambda * mean((||grad_x D(x_hat)|| - 1)^2)
  double expert_accuracy = 0.0;  ///< fraction of expert samples with D > 0
  double policy_accuracy = 0.0;  ///< fraction of learner samples with D < 0
  double accuracy = 0.0;         ///< fraction of all samples classified correctly
};

/// The stacked transition input [z; z'] (2 dim x batch) of a discriminator on transitions.
template <class A, class B, class Out>
void stack_transitions(const Eigen::MatrixBase<A>& z, const Eigen::MatrixBase<B>& z_next,
                       Eigen::PlainObjectBase<Out>& out) {
  if (z.rows() != z_next.rows() || z.cols() != z_next.cols())
    throw InvalidArgument("udil::stack_transitions: z is " + std::to_string(z.rows()) + " x " +
                          std::to_string(z.cols()) + " but z' is " + std::to_string(z_next.rows()) + " x " +
                          std::to_string(z_next.cols()));
  out.resize(2 * z.rows(), z.cols());
  out.topRows(z.rows()) = z;
  out.bottomRows(z.rows()) = z_next;
}

/// The discriminator. Inputs are (input_dim x batch) matrices, input_dim = 2 * embedding_dim on
/// transitions (use stack_transitions), embedding_dim otherwise. Dim fixes the embedding size at
/// compile time (checked against an AffineEncoder<Dim>), or is Eigen::Dynamic. The network sees
/// the inputs through a fixed affine feature map (identity by default; see
/// `DiscriminatorConfig::features` and `standardize_inputs`); the penalty is taken in feature
/// space and every input gradient is returned with respect to the inputs.
template <int Dim = Eigen::Dynamic, class Scalar = float>
class Discriminator {
  static_assert(std::is_floating_point_v<Scalar>, "udil::Discriminator: Scalar must be float or double");
  static_assert(Dim == Eigen::Dynamic || Dim > 0, "udil::Discriminator: Dim must be positive or Eigen::Dynamic");

 public:
  /// The embedding size fixed at compile time (Eigen::Dynamic if chosen at run time).
  static constexpr int embedding_size = Dim;
  /// The scalar type of inputs, logits and parameters.
  using ScalarType = Scalar;
  /// Batches: one sample per column.
  using Matrix = nn::Matrix<Scalar>;
  /// Per-sample weights.
  using Vector = nn::Vector<Scalar>;

  /// Builds the network (orthogonal init by default) and its optimiser.
  Discriminator(const DiscriminatorConfig& config, Rng& rng)
      : config_(checked(config)), network_(network_config(config_), rng),
        optimizer_(config_.optimizer, network_.parameter_count()) {}

  /// The configuration (embedding_dim filled in for a fixed Dim).
  const DiscriminatorConfig& config() const noexcept { return config_; }
  /// Size of z.
  Eigen::Index embedding_dim() const noexcept { return config_.embedding_dim; }
  /// Rows of an input batch: 2 * embedding_dim on transitions, embedding_dim otherwise.
  Eigen::Index input_dim() const noexcept {
    return config_.transitions ? 2 * config_.embedding_dim : config_.embedding_dim;
  }
  /// Rows of the feature map's output, the network's input: input_dim(), or embedding_dim for
  /// TransitionFeatures::change.
  Eigen::Index feature_dim() const noexcept { return network_.input_dim(); }

  /// Sets the standardisation of the network inputs to the mean and standard deviation of the
  /// features of `inputs` (input_dim x n, n >= 2; usually all expert inputs). Needs
  /// `standardize_inputs`; a feature without spread is only centred. Shift and scale have
  /// feature_dim() entries.
  void standardize(const Eigen::Ref<const Matrix>& inputs) {
    if (!config_.standardize_inputs)
      throw InvalidArgument("udil::Discriminator::standardize: DiscriminatorConfig::standardize_inputs is off");
    if (inputs.rows() != input_dim() || inputs.cols() < 2)
      throw InvalidArgument("udil::Discriminator::standardize: inputs are " + std::to_string(inputs.rows()) + " x " +
                            std::to_string(inputs.cols()) + ", expected " + std::to_string(input_dim()) +
                            " rows and at least 2 columns");
    if (!inputs.allFinite()) throw InvalidArgument("udil::Discriminator::standardize: inputs are not finite");
    Matrix f;
    shift_.setZero(feature_dim());
    inverse_scale_.setOnes(feature_dim());
    to_features(inputs, f);
    const Eigen::ArrayXd mean = f.template cast<double>().rowwise().mean().array();
    const Eigen::ArrayXd sd =
        ((f.template cast<double>().colwise() - mean.matrix()).array().square().rowwise().mean()).sqrt();
    shift_ = mean.cast<Scalar>().matrix();
    inverse_scale_ = (sd > 1e-12).select(1.0 / sd, 1.0).cast<Scalar>().matrix();
  }
  /// The standardisation's shift (feature means; zero until `standardize`).
  const Vector& input_shift() const noexcept { return shift_; }
  /// The standardisation's inverse scale (1 / feature sd; one until `standardize`).
  const Vector& input_inverse_scale() const noexcept { return inverse_scale_; }

  /// Logits D(x) (1 x batch).
  void logits(const Eigen::Ref<const Matrix>& inputs, Matrix& out) const {
    if (!transforms_inputs()) return network_.predict(inputs, out);
    to_features(inputs, features_);
    network_.predict(features_, out);
  }

  /// Rewards from the logits (1 x batch) in the given form; recompute them for every minibatch.
  void rewards(const Eigen::Ref<const Matrix>& inputs, RewardForm form, Matrix& out) const {
    logits(inputs, out);
    if (form == RewardForm::gail)
      out = -(Scalar(1) - out.array().logistic() + Scalar(1e-8)).log().matrix();
  }

  /// Loss and its gradient for one expert and one learner batch, written into network().gradients()
  /// (overwritten, not accumulated). `interpolation` holds the gradient-penalty coefficient a_i of
  /// each pair (x_hat_i = a_i policy_i + (1 - a_i) expert_i); it may be empty when the penalty is off.
  /// Empty weights mean 1. Also fills policy_input_gradient().
  DiscriminatorStats compute_gradients(const Eigen::Ref<const Matrix>& expert,
                                       const Eigen::Ref<const Matrix>& policy,
                                       const Eigen::Ref<const Vector>& interpolation,
                                       const Eigen::Ref<const Vector>& expert_weights = Vector(),
                                       const Eigen::Ref<const Vector>& policy_weights = Vector()) {
    check_batches(expert, policy, expert_weights, policy_weights);
    const bool penalty = config_.gradient_penalty > 0.0;
    if (penalty && interpolation.size() != expert.cols())
      throw InvalidArgument("udil::Discriminator::compute_gradients: " + std::to_string(interpolation.size()) +
                            " interpolation coefficients for " + std::to_string(expert.cols()) + " sample pairs");
    const Eigen::Index ne = expert.cols(), np = policy.cols(), nc = ne + np, n = nc + (penalty ? ne : 0);
    network_.zero_gradients();
    DiscriminatorStats stats;

    // One forward pass over [expert | policy | x_hat]: the cross-entropy samples and the penalty's
    // interpolates share every product (and the network's buffers keep one size, so no reallocation).
    // Interpolating features is interpolating inputs: the feature map is affine.
    batch_.resize(feature_dim(), n);
    if (transforms_inputs()) {
      to_features(expert, features_);
      batch_.leftCols(ne) = features_;
      to_features(policy, features_);
      batch_.middleCols(ne, np) = features_;
    } else {
      batch_.leftCols(ne) = expert;
      batch_.middleCols(ne, np) = policy;
    }
    for (Eigen::Index i = 0; penalty && i < ne; ++i) {
      const Scalar a = interpolation(i);
      batch_.col(nc + i) = a * batch_.col(ne + i) + (Scalar(1) - a) * batch_.col(i);
    }
    const Matrix& d = network_.forward(batch_);
    grad_logits_.resize(1, nc);
    double ce = 0.0;
    Eigen::Index expert_right = 0, policy_right = 0;
    for (Eigen::Index i = 0; i < nc; ++i) {
      const bool is_expert = i < ne;
      const double logit = static_cast<double>(d(0, i));
      const double w = static_cast<double>(
          is_expert ? (expert_weights.size() ? expert_weights(i) : Scalar(1))
                    : (policy_weights.size() ? policy_weights(i - ne) : Scalar(1)));
      const double count = static_cast<double>(is_expert ? ne : np);
      // Label 1: softplus(-D); label 0: softplus(D); stable as max(x, 0) + log1p(exp(-|x|)).
      const double x = is_expert ? -logit : logit;
      ce += w / count * (std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x))));
      const double p = 1.0 / (1.0 + std::exp(-logit));
      grad_logits_(0, i) = static_cast<Scalar>(w / count * (is_expert ? p - 1.0 : p));
      if (is_expert ? logit > 0.0 : logit < 0.0) ++(is_expert ? expert_right : policy_right);
    }
    stats.cross_entropy = ce;
    stats.expert_accuracy = static_cast<double>(expert_right) / static_cast<double>(ne);
    stats.policy_accuracy = static_cast<double>(policy_right) / static_cast<double>(np);
    stats.accuracy = static_cast<double>(expert_right + policy_right) / static_cast<double>(nc);
    if (penalty) stats.penalty = penalty_adjoints(nc, interpolation.size());
    backpropagate(ne, np, penalty);
    stats.loss = stats.cross_entropy + stats.penalty;
    return stats;
  }

  /// One training step: draws the interpolation coefficients a_i ~ U(0, 1) from `rng`, computes
  /// the loss and gradients (compute_gradients) and takes one Adam step.
  DiscriminatorStats update(const Eigen::Ref<const Matrix>& expert, const Eigen::Ref<const Matrix>& policy,
                            Rng& rng, const Eigen::Ref<const Vector>& expert_weights = Vector(),
                            const Eigen::Ref<const Vector>& policy_weights = Vector()) {
    interpolation_.resize(config_.gradient_penalty > 0.0 ? expert.cols() : 0);
    for (Eigen::Index i = 0; i < interpolation_.size(); ++i)
      interpolation_(i) = static_cast<Scalar>(rng.uniform());
    const DiscriminatorStats stats =
        compute_gradients(expert, policy, interpolation_, expert_weights, policy_weights);
    optimizer_.step(network_.parameters(), network_.gradients());
    return stats;
  }

  /// dL/d(learner inputs) (input_dim x learner batch) of the cross-entropy part of the last
  /// compute_gradients()/update(), before its optimiser step. The learner encoder minimises -L
  /// ("trained to fool D"), so its gradient is minus this; the penalty is left out on purpose
  /// (it regularises D and is no objective for g).
  const Matrix& policy_input_gradient() const noexcept { return policy_input_gradient_; }

  /// dL/d(learner inputs) of the cross-entropy for a learner batch alone, with D as it is now
  /// (the expert term does not depend on the learner inputs). Leaves network().gradients() zero.
  const Matrix& policy_input_gradient(const Eigen::Ref<const Matrix>& policy,
                                      const Eigen::Ref<const Vector>& policy_weights = Vector()) {
    check_learner_batch(policy, "policy_input_gradient");
    check_weights(policy_weights, policy.cols(), "policy_weights");
    const double n = static_cast<double>(policy.cols());
    // d softplus(D) / dD = sigmoid(D).
    return learner_input_gradient(policy, [&](Eigen::Index i, double logit) {
      const double w = policy_weights.size() ? static_cast<double>(policy_weights(i)) : 1.0;
      return w / n / (1.0 + std::exp(-logit));
    });
  }

  /// d/d(learner inputs) of the non-saturating fooling loss mean_i softplus(-D(x_i)) (the learner's
  /// samples labelled expert, Goodfellow et al. 2014), with D as it is now: the gradient an encoder
  /// descends to fool D. Unlike minus the cross-entropy's gradient (policy_input_gradient), whose
  /// weight sigmoid(D) vanishes where D is sure a sample is the learner's, its weight
  /// 1 - sigmoid(D) is largest there. Leaves network().gradients() zero.
  const Matrix& non_saturating_input_gradient(const Eigen::Ref<const Matrix>& policy) {
    check_learner_batch(policy, "non_saturating_input_gradient");
    const double n = static_cast<double>(policy.cols());
    // d softplus(-D) / dD = -(1 - sigmoid(D)).
    return learner_input_gradient(policy,
                                  [&](Eigen::Index, double logit) { return -1.0 / n / (1.0 + std::exp(logit)); });
  }

  /// The network (1 logit output, identity output activation).
  nn::Mlp<Scalar>& network() noexcept { return network_; }
  /// Read-only network.
  const nn::Mlp<Scalar>& network() const noexcept { return network_; }
  /// The optimiser (its state belongs in checkpoints).
  nn::Adam<Scalar>& optimizer() noexcept { return optimizer_; }
  /// Read-only optimiser.
  const nn::Adam<Scalar>& optimizer() const noexcept { return optimizer_; }

 private:
  static DiscriminatorConfig checked(DiscriminatorConfig config) {
    if (Dim != Eigen::Dynamic) {
      if (config.embedding_dim == Eigen::Dynamic) config.embedding_dim = Dim;
      if (config.embedding_dim != Dim)
        throw InvalidArgument("udil::DiscriminatorConfig::embedding_dim: " + std::to_string(config.embedding_dim) +
                              " disagrees with the discriminator's fixed Dim " + std::to_string(Dim));
    }
    if (config.embedding_dim <= 0)
      throw InvalidArgument("udil::DiscriminatorConfig::embedding_dim: must be set (> 0) for Discriminator<Scalar, Eigen::Dynamic>");
    if (!(config.gradient_penalty >= 0.0))
      throw InvalidArgument("udil::DiscriminatorConfig::gradient_penalty: must be >= 0, got " +
                            std::to_string(config.gradient_penalty));
    return config;
  }

  static nn::MlpConfig network_config(const DiscriminatorConfig& config) {
    const bool stacked_pair = config.transitions && config.features != TransitionFeatures::change;
    std::vector<Eigen::Index> sizes{stacked_pair ? 2 * config.embedding_dim : config.embedding_dim};
    sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
    sizes.push_back(1);
    return {.sizes = sizes, .hidden = config.activation, .output = nn::Activation::identity,
            .init = config.init, .gain = config.gain};
  }

  void check_weights(const Eigen::Ref<const Vector>& weights, Eigen::Index count, const char* name) const {
    if (weights.size() != 0 && weights.size() != count)
      throw InvalidArgument(std::string("udil::Discriminator: ") + name + " has " + std::to_string(weights.size()) +
                            " entries for a batch of " + std::to_string(count));
  }

  void check_batches(const Eigen::Ref<const Matrix>& expert, const Eigen::Ref<const Matrix>& policy,
                     const Eigen::Ref<const Vector>& expert_weights,
                     const Eigen::Ref<const Vector>& policy_weights) const {
    if (expert.rows() != input_dim() || policy.rows() != input_dim())
      throw InvalidArgument("udil::Discriminator: inputs have " + std::to_string(expert.rows()) + " (expert) and " +
                            std::to_string(policy.rows()) + " (learner) rows, expected " +
                            std::to_string(input_dim()) +
                            (config_.transitions ? " (stacked transitions [z; z'])" : ""));
    if (expert.cols() == 0 || policy.cols() == 0)
      throw InvalidArgument("udil::Discriminator: expert and learner batches must not be empty");
    if (config_.gradient_penalty > 0.0 && expert.cols() != policy.cols())
      throw InvalidArgument("udil::Discriminator: the gradient penalty pairs samples, but the expert batch has " +
                            std::to_string(expert.cols()) + " and the learner batch " +
                            std::to_string(policy.cols()) + " columns");
    check_weights(expert_weights, expert.cols(), "expert_weights");
    check_weights(policy_weights, policy.cols(), "policy_weights");
  }

  // The WGAN-GP penalty lambda/m sum_i (||grad_x D(x_hat_i)|| - 1)^2 over the m interpolates in
  // columns [first, first + m) of the last forward pass. Notation per layer l: a_l = W_l h_{l-1} + b_l,
  // h_l = s_l(a_l). The input gradient is g = u_{-1} with u_{L-1} = 1, v_l = u_l .* s'_l,
  // u_{l-1} = W_l^T v_l. Reverse mode through that computation adds its direct parameter gradient
  // (v_l u_bar_{l-1}^T) and leaves in a_bar_[l] the adjoint of each a_l, which backpropagate() sends
  // back through the forward pass together with the cross-entropy's. Returns the penalty.
  double penalty_adjoints(Eigen::Index first, Eigen::Index m) {
    const std::size_t layers = network_.layer_count();
    derivative_.resize(layers);
    second_derivative_.resize(layers);
    u_.resize(layers);
    v_.resize(layers);
    u_bar_.resize(layers);
    a_bar_.resize(layers);
    for (std::size_t l = 0; l < layers; ++l)
      nn::detail::derivatives_from_output(network_.layer_output(l).middleCols(first, m), network_.layer_activation(l),
                                          derivative_[l], second_derivative_[l]);
    // Input gradient g (input_dim x m).
    u_[layers - 1].setOnes(1, m);
    for (std::size_t l = layers; l-- > 0;) {
      v_[l] = u_[l].cwiseProduct(derivative_[l]);
      Matrix& below = l == 0 ? input_gradient_ : u_[l - 1];
      below.resize(network_.layer_weights(l).cols(), m);
      nn::multiply_transposed(below, network_.layer_weights(l), v_[l], transposed_weights_);
    }
    // Penalty and its gradient with respect to g. The tiny constant keeps the norm differentiable at 0.
    double penalty = 0.0;
    const double lambda = config_.gradient_penalty;
    g_bar_.resize(input_gradient_.rows(), m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double norm = std::sqrt(static_cast<double>(input_gradient_.col(i).squaredNorm()) + 1e-12);
      penalty += (norm - 1.0) * (norm - 1.0);
      g_bar_.col(i) = input_gradient_.col(i) * static_cast<Scalar>(2.0 * lambda / m * (norm - 1.0) / norm);
    }
    penalty *= lambda / static_cast<double>(m);
    // Reverse through u_{l-1} = W_l^T v_l and v_l = u_l .* s'_l(a_l), from the input upwards.
    const Matrix* u_bar_below = &g_bar_;
    for (std::size_t l = 0; l < layers; ++l) {
      const auto w = network_.layer_weights(l);
      nn::add_product_transposed(network_.layer_weight_gradients(l), v_[l], *u_bar_below);
      v_bar_.resize(w.rows(), m);
      nn::multiply(v_bar_, w, *u_bar_below);
      a_bar_[l] = v_bar_.cwiseProduct(u_[l]).cwiseProduct(second_derivative_[l]);
      if (l + 1 < layers) {
        u_bar_[l] = v_bar_.cwiseProduct(derivative_[l]);
        u_bar_below = &u_bar_[l];
      }
    }
    return penalty;
  }

  // One reverse pass through the last forward pass for all its columns: the cross-entropy enters
  // at the logits of the first ne + np columns (grad_logits_), the penalty's adjoints a_bar_ at every
  // layer of the interpolate columns. Adds dL/dW, dL/db; fills policy_input_gradient_ (cross-entropy only).
  void backpropagate(Eigen::Index ne, Eigen::Index np, bool penalty) {
    const std::size_t layers = network_.layer_count();
    const Eigen::Index nc = ne + np, n = nc + (penalty ? ne : 0);
    delta_.resize(layers);
    // The output layer is linear (network_config), so dL/da there is the logits' gradient.
    delta_[layers - 1].resize(1, n);
    delta_[layers - 1].leftCols(nc) = grad_logits_;
    if (penalty) delta_[layers - 1].rightCols(ne) = a_bar_[layers - 1];
    for (std::size_t l = layers; l-- > 0;) {
      const Matrix& delta = delta_[l];
      const Matrix& below = l == 0 ? network_.cached_input() : network_.layer_output(l - 1);
      nn::add_product_transposed(network_.layer_weight_gradients(l), delta, below);
      network_.layer_bias_gradients(l) += delta.rowwise().sum();
      if (l == 0) break;
      Matrix& next = delta_[l - 1];
      next.resize(below.rows(), n);
      nn::multiply_transposed(next, network_.layer_weights(l), delta, transposed_weights_);
      nn::detail::multiply_by_derivative(next, below, network_.layer_activation(l - 1));
      if (penalty) next.rightCols(ne) += a_bar_[l - 1];
    }
    feature_gradient_.resize(feature_dim(), np);
    nn::multiply_transposed(feature_gradient_, network_.layer_weights(0),
                            delta_[0].middleCols(ne, np), transposed_weights_);
    to_input_gradient(feature_gradient_, policy_input_gradient_);
  }

  void check_learner_batch(const Eigen::Ref<const Matrix>& policy, const char* function) const {
    if (policy.rows() != input_dim() || policy.cols() == 0)
      throw InvalidArgument(std::string("udil::Discriminator::") + function + ": learner batch is " +
                            std::to_string(policy.rows()) + " x " + std::to_string(policy.cols()) +
                            ", expected " + std::to_string(input_dim()) + " rows and at least one column");
  }

  // The input gradient of a loss sum_i l(i, D(x_i)) over a learner batch alone, given
  // dl/dD = logit_gradient(i, D(x_i)); leaves network().gradients() zero.
  template <class LogitGradient>
  const Matrix& learner_input_gradient(const Eigen::Ref<const Matrix>& policy,
                                       const LogitGradient& logit_gradient) {
    if (transforms_inputs()) to_features(policy, features_);
    const Matrix& d = transforms_inputs() ? network_.forward(features_) : network_.forward(policy);
    grad_logits_.resize(1, policy.cols());
    for (Eigen::Index i = 0; i < policy.cols(); ++i)
      grad_logits_(0, i) = static_cast<Scalar>(logit_gradient(i, static_cast<double>(d(0, i))));
    feature_gradient_ = network_.backward(grad_logits_);
    to_input_gradient(feature_gradient_, policy_input_gradient_);
    network_.zero_gradients();
    return policy_input_gradient_;
  }

  TransitionFeatures transition_features() const noexcept {
    return config_.transitions ? config_.features : TransitionFeatures::stacked;
  }

  bool transforms_inputs() const noexcept {
    return transition_features() != TransitionFeatures::stacked || config_.standardize_inputs;
  }

  // The network's input for `inputs`: [z; z'], [z; z' - z] or z' - z, then standardised.
  void to_features(const Eigen::Ref<const Matrix>& inputs, Matrix& out) const {
    const Eigen::Index e = config_.embedding_dim;
    switch (transition_features()) {
      case TransitionFeatures::stacked: out = inputs; break;
      case TransitionFeatures::difference:
        out = inputs;
        out.bottomRows(e) -= inputs.topRows(e);
        break;
      case TransitionFeatures::change: out = inputs.bottomRows(e) - inputs.topRows(e); break;
    }
    if (config_.standardize_inputs)
      out = ((out.colwise() - shift_).array().colwise() * inverse_scale_.array()).matrix();
  }

  // A gradient with respect to the features (`features`, overwritten) into one with respect to
  // the inputs (`out`): the feature map's transpose.
  void to_input_gradient(Matrix& features, Matrix& out) const {
    if (config_.standardize_inputs) features.array().colwise() *= inverse_scale_.array();
    const Eigen::Index e = config_.embedding_dim;
    switch (transition_features()) {
      case TransitionFeatures::stacked: out = features; break;
      case TransitionFeatures::difference:
        out = features;
        out.topRows(e) -= features.bottomRows(e);
        break;
      case TransitionFeatures::change:
        out.resize(2 * e, features.cols());
        out.topRows(e) = -features;
        out.bottomRows(e) = features;
        break;
    }
  }

  DiscriminatorConfig config_;
  nn::Mlp<Scalar> network_;
  nn::Adam<Scalar> optimizer_;
  Matrix batch_, grad_logits_, feature_gradient_, policy_input_gradient_, input_gradient_, g_bar_, v_bar_;
  Vector interpolation_;
  Vector transposed_weights_;  // scratch of nn::multiply_transposed
  Vector shift_ = Vector::Zero(feature_dim()), inverse_scale_ = Vector::Ones(feature_dim());
  mutable Matrix features_;  // the feature map's output: workspace, also of the const logits()
  std::vector<Matrix> derivative_, second_derivative_, u_, v_, u_bar_, a_bar_, delta_;
};

/// Compile-time check that an encoder feeds a discriminator: both sizes must agree when both are fixed.
template <class Encoder, class Disc>
constexpr void check_encoder_matches_discriminator() {
  static_assert(Encoder::output_size == Eigen::Dynamic || Disc::embedding_size == Eigen::Dynamic ||
                    Encoder::output_size == Disc::embedding_size,
                "udil: the AffineEncoder's output size Dim must equal the Discriminator's embedding size "
                "(the encoder maps learner states into the expert's embedding that the discriminator reads)");
  static_assert(std::is_same_v<typename Encoder::ScalarType, typename Disc::ScalarType>,
                "udil: the AffineEncoder and the Discriminator must use the same Scalar type");
}

/// Which of D's inputs g's gradient goes through (`add_fooling_gradient`).
enum class FoolingPath {
  whole,  ///< z and z' (the paper).
  change  ///< The change z' - z alone, for D's difference features [z; z' - z]: the part through
          ///< the level z is dropped.
};

/// A gradient with respect to [z; z'] (2 dim x B) under difference features, cut to its part
/// through z' - z: dL/dz = dL/d(level) - dL/d(change) becomes -dL/dz' = -dL/d(change).
template <class Derived>
void keep_change_path(Eigen::MatrixBase<Derived>& gradient, Eigen::Index dim) {
  gradient.topRows(dim) = -gradient.bottomRows(dim);
}

/// Adds the encoder gradient that makes g fool D: minus dL_D/dz through the encoder, for the
/// learner batch of the discriminator's last loss evaluation. With transitions, the gradient of
/// z (top rows) goes through `states` and that of z' (bottom rows) through `next_states`; without,
/// `next_states` is ignored. The encoder's inputs must be the states that produced that batch.
template <class Encoder, class Disc>
void add_fooling_gradient(Encoder& encoder, const Disc& discriminator,
                          const Eigen::Ref<const nn::Matrix<typename Encoder::ScalarType>>& states,
                          const Eigen::Ref<const nn::Matrix<typename Encoder::ScalarType>>& next_states,
                          FoolingPath path = FoolingPath::whole) {
  check_encoder_matches_discriminator<Encoder, Disc>();
  const auto& grad = discriminator.policy_input_gradient();
  const Eigen::Index dim = discriminator.embedding_dim();
  if (encoder.output_dim() != dim)
    throw InvalidArgument("udil::add_fooling_gradient: encoder outputs " + std::to_string(encoder.output_dim()) +
                          " values but the discriminator's embedding has " + std::to_string(dim));
  if (grad.cols() != states.cols())
    throw InvalidArgument("udil::add_fooling_gradient: the discriminator's last learner batch has " +
                          std::to_string(grad.cols()) + " samples but " + std::to_string(states.cols()) +
                          " states were given");
  if (path == FoolingPath::whole) {
    encoder.backward(states, -grad.topRows(dim));
    if (discriminator.config().transitions) encoder.backward(next_states, -grad.bottomRows(dim));
    return;
  }
  if (!discriminator.config().transitions ||
      discriminator.config().features != TransitionFeatures::difference)
    throw InvalidArgument("udil::add_fooling_gradient: FoolingPath::change needs a discriminator on "
                          "transitions with difference features [z; z' - z]");
  nn::Matrix<typename Encoder::ScalarType> through_change = -grad;
  keep_change_path(through_change, dim);
  encoder.backward(states, through_change.topRows(dim));
  encoder.backward(next_states, through_change.bottomRows(dim));
}

}  // namespace udil
