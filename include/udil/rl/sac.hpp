#pragma once
/// @file
/// SAC (Haarnoja et al. 2018): a tanh-squashed Gaussian actor trained by reparameterisation, twin
/// critics on [s; a] with soft-updated targets, and a learned temperature alpha that holds the
/// policy's entropy near a target. `Sac<Scalar>` has `Td3`'s interface (one `update` per
/// minibatch with rewards from the caller, `act`, `explore`, `save` / `load`), so rl/off_policy.hpp's
/// `run_agent` and `train_agent` train either. XIRL trains its sweep-arena policies with SAC.

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/io/settings_record.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/serialization.hpp>
#include <udil/rl/detail/squashed_gaussian.hpp>
#include <udil/rl/detail/twin_critics.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/replay_buffer.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace udil {

/// SAC settings. Defaults are XIRL's for the sweep arena (its pytorch_sac agent: 1024-wide
/// networks, batch 1024, Adam 1e-4, initial temperature 0.1, 5000 random steps) unless marked.
struct SacConfig {
  std::vector<Eigen::Index> actor_hidden = {1024, 1024};   ///< Actor hidden widths, ReLU (XIRL).
  std::vector<Eigen::Index> critic_hidden = {1024, 1024};  ///< Each critic's hidden widths, ReLU (XIRL).
  double actor_learning_rate = 1e-4;        ///< Adam step size of the actor (XIRL).
  double critic_learning_rate = 1e-4;       ///< Adam step size of the critics (XIRL).
  double temperature_learning_rate = 1e-4;  ///< Adam step size of log alpha (XIRL).
  double initial_temperature = 0.1;         ///< alpha at the start (pytorch_sac, XIRL).
  bool learn_temperature = true;            ///< Tune alpha toward `target_entropy` (pytorch_sac).
  /// Entropy the temperature aims at; unset = -action_dim (Haarnoja et al., pytorch_sac).
  std::optional<double> target_entropy{};
  double log_std_min = -5.0;         ///< Lower end of the actor's log std (pytorch_sac).
  double log_std_max = 2.0;          ///< Upper end of the actor's log std (pytorch_sac).
  double discount = 0.99;            ///< gamma (pytorch_sac).
  double tau = 0.005;                ///< Soft target update rate of the critics (pytorch_sac).
  int target_update_period = 2;      ///< Critic updates per target update (pytorch_sac).
  Eigen::Index batch_size = 1024;    ///< Minibatch size (XIRL).
  Eigen::Index buffer_capacity = 1'000'000;  ///< Replay capacity in transitions (pytorch_sac).
  std::uint64_t random_steps = 5000;  ///< Initial env steps with uniform random actions (XIRL).
  int updates_per_step = 1;          ///< `run_agent`: updates per env step once random steps are over.

  /// Adds every field to `r` (kept in step with the fields: a resume compares them).
  void record(SettingsRecord& r) const {
    r.add("actor_hidden", actor_hidden);
    r.add("critic_hidden", critic_hidden);
    r.add("actor_learning_rate", actor_learning_rate);
    r.add("critic_learning_rate", critic_learning_rate);
    r.add("temperature_learning_rate", temperature_learning_rate);
    r.add("initial_temperature", initial_temperature);
    r.add("learn_temperature", learn_temperature);
    r.add("target_entropy", target_entropy);
    r.add("log_std_min", log_std_min);
    r.add("log_std_max", log_std_max);
    r.add("discount", discount);
    r.add("tau", tau);
    r.add("target_update_period", target_update_period);
    r.add("batch_size", batch_size);
    r.add("buffer_capacity", buffer_capacity);
    r.add("random_steps", random_steps);
    r.add("updates_per_step", updates_per_step);
  }

  /// Throws `InvalidArgument` naming the first bad field.
  void validate() const {
    const auto fail = [](const std::string& what) { throw InvalidArgument("SacConfig::" + what); };
    for (auto w : actor_hidden)
      if (w <= 0) fail("actor_hidden: widths must be positive");
    for (auto w : critic_hidden)
      if (w <= 0) fail("critic_hidden: widths must be positive");
    if (!(actor_learning_rate > 0)) fail("actor_learning_rate: must be > 0");
    if (!(critic_learning_rate > 0)) fail("critic_learning_rate: must be > 0");
    if (!(temperature_learning_rate > 0)) fail("temperature_learning_rate: must be > 0");
    if (!(initial_temperature > 0) || !std::isfinite(initial_temperature))
      fail("initial_temperature: must be a finite number > 0");
    if (target_entropy && !std::isfinite(*target_entropy)) fail("target_entropy: must be finite");
    if (!(log_std_min < log_std_max) || !std::isfinite(log_std_min) || !std::isfinite(log_std_max))
      fail("log_std_min/log_std_max: need finite log_std_min < log_std_max");
    if (!(discount >= 0 && discount <= 1)) fail("discount: must be in [0, 1], got " + std::to_string(discount));
    if (!(tau > 0 && tau <= 1)) fail("tau: must be in (0, 1], got " + std::to_string(tau));
    if (target_update_period < 1) fail("target_update_period: must be >= 1");
    if (batch_size < 1) fail("batch_size: must be >= 1");
    if (buffer_capacity < 1) fail("buffer_capacity: must be >= 1");
    if (updates_per_step < 0) fail("updates_per_step: must be >= 0");
  }
};

/// Losses and statistics of one SAC update.
struct SacLosses {
  double critic = 0.0;       ///< mean (Q1 - y)^2 + mean (Q2 - y)^2.
  double actor = 0.0;        ///< mean (alpha log pi - min(Q1, Q2)) at the policy's sampled actions.
  double entropy = 0.0;      ///< -mean log pi of those actions (an estimate of the policy's entropy).
  double temperature = 0.0;  ///< alpha after the update.
};

/// The SAC agent: networks, critic targets, temperature and optimisers. Actions are in [-1, 1]^action_dim.
template <class Scalar = float>
class Sac {
 public:
  using Config = SacConfig;
  using ScalarType = Scalar;
  using Matrix = nn::Matrix<Scalar>;
  /// Where `save_run_checkpoint` puts the agent's entries.
  static constexpr const char* checkpoint_prefix = "sac/";

  /// A fresh agent; networks get PyTorch's default initialisation from `rng`; targets start as copies.
  Sac(Eigen::Index observation_dim, Eigen::Index action_dim, const SacConfig& config, Rng& rng)
      : config_((config.validate(), check_dims(observation_dim, action_dim), config)),
        observation_dim_(observation_dim),
        action_dim_(action_dim),
        target_entropy_(config.target_entropy.value_or(-static_cast<double>(action_dim))),
        head_{static_cast<Scalar>(config.log_std_min), static_cast<Scalar>(config.log_std_max)},
        actor_(actor_network(observation_dim, config.actor_hidden, 2 * action_dim), rng),
        critics_(observation_dim + action_dim, config.critic_hidden, config.critic_learning_rate, rng),
        actor_adam_({.learning_rate = config.actor_learning_rate}, actor_.parameter_count()),
        temperature_adam_({.learning_rate = config.temperature_learning_rate}, 1),
        log_temperature_(nn::Vector<Scalar>::Constant(1, static_cast<Scalar>(std::log(config.initial_temperature)))) {}

  /// The deterministic action tanh(mean) for one observation (used for evaluation).
  Eigen::VectorXd act(const Eigen::Ref<const Eigen::VectorXd>& observation) const {
    const Matrix out = outputs(observation, "act");
    return out.topRows(action_dim_).array().tanh().template cast<double>().matrix();
  }

  /// An action sampled from the policy for one observation.
  Eigen::VectorXd explore(const Eigen::Ref<const Eigen::VectorXd>& observation, Rng& rng) const {
    const Matrix out = outputs(observation, "explore");
    Matrix noise(action_dim_, 1), action, log_prob;
    for (Eigen::Index i = 0; i < action_dim_; ++i) noise(i, 0) = static_cast<Scalar>(rng.normal());
    head_.sample(out, noise, action, log_prob);
    return action.col(0).template cast<double>();
  }

  /// One SAC update on `batch` (its `rewards` row is the reward used): critics, actor and
  /// temperature, then the critic targets every `target_update_period` updates. Throws
  /// `NumericalError` before changing any parameter if the critic loss is not finite.
  SacLosses update(const TransitionBatch<Scalar>& batch, Rng& rng) {
    batch.check_shapes(observation_dim_, action_dim_, "Sac::update");
    const Eigen::Index b = batch.observations.cols();
    SacLosses losses;
    const Eigen::Index o = observation_dim_, a = action_dim_;
    const Scalar alpha = std::exp(log_temperature_(0));
    const Scalar inv_b = Scalar(1) / static_cast<Scalar>(b);

    // Target: y = r + gamma * not_terminal * (min(Q1', Q2')(s', a') - alpha log pi(a' | s')), a' ~ pi(s').
    actor_.predict(batch.next_observations, head_outputs_);
    fill_noise(a, b, rng);
    head_.sample(head_outputs_, noise_, actions_, log_prob_);
    state_action_.resize(o + a, b);
    state_action_.topRows(o) = batch.next_observations;
    state_action_.bottomRows(a) = actions_;
    critics_.target_minimum(state_action_, q_next_);
    target_ = batch.rewards.array() + static_cast<Scalar>(config_.discount) * batch.not_terminal.array() *
                                          (q_next_.array() - alpha * log_prob_.array());

    // Critics: minimise the mean squared soft TD error of each.
    state_action_.topRows(o) = batch.observations;
    state_action_.bottomRows(a) = batch.actions;
    losses.critic = critics_.squared_error(state_action_, target_);
    if (!std::isfinite(losses.critic))
      throw NumericalError("Sac::update: the critic loss is not finite (" + std::to_string(losses.critic) +
                           ") at update " + std::to_string(updates_) + "; training stopped");
    critics_.step();
    ++updates_;

    // Actor: minimise mean(alpha log pi(a | s) - min(Q1, Q2)(s, a)) with a = tanh(mean + std eps).
    actor_.zero_gradients();
    const Matrix& out = actor_.forward(batch.observations);
    fill_noise(a, b, rng);
    head_.sample(out, noise_, actions_, log_prob_);
    state_action_.bottomRows(a) = actions_;
    const Matrix& q1 = critics_.first().forward(state_action_);
    const Matrix& q2 = critics_.second().forward(state_action_);
    // d(-min Q)/dQk is -1/B where Qk is the smaller (Q1 on ties), 0 for the other.
    grad1_.resize(1, b);
    grad2_.resize(1, b);
    double min_q = 0.0;
    for (Eigen::Index j = 0; j < b; ++j) {
      const bool first = q1(0, j) <= q2(0, j);
      grad1_(0, j) = first ? -inv_b : Scalar(0);
      grad2_(0, j) = first ? Scalar(0) : -inv_b;
      min_q += static_cast<double>(first ? q1(0, j) : q2(0, j));
    }
    const double mean_log_prob = static_cast<double>(log_prob_.sum() * inv_b);
    losses.actor = static_cast<double>(alpha) * mean_log_prob - min_q / static_cast<double>(b);
    losses.entropy = -mean_log_prob;
    if (!std::isfinite(losses.actor))
      throw NumericalError("Sac::update: the actor loss is not finite at update " + std::to_string(updates_) +
                           "; training stopped");
    grad_actions_ = critics_.first().input_gradient(grad1_, o, a);
    grad_actions_ += critics_.second().input_gradient(grad2_, o, a);
    grad_log_prob_.setConstant(1, b, alpha * inv_b);
    head_.backward(out, noise_, actions_, grad_actions_, grad_log_prob_, grad_outputs_);
    actor_.accumulate_gradients(grad_outputs_);
    actor_adam_.step(actor_.parameters(), actor_.gradients());

    // Temperature: minimise mean(alpha (-log pi - target entropy)) over log alpha (pytorch_sac).
    if (config_.learn_temperature) {
      temperature_gradient_.setConstant(
          1, static_cast<Scalar>(static_cast<double>(alpha) * (losses.entropy - target_entropy_)));
      temperature_adam_.step(log_temperature_, temperature_gradient_);
    }
    losses.temperature = std::exp(static_cast<double>(log_temperature_(0)));

    if (updates_ % static_cast<std::uint64_t>(config_.target_update_period) == 0) {
      critics_.soft_update(config_.tau);
    }
    return losses;
  }

  /// Save everything (networks, targets, temperature, optimiser states, update count) under `prefix`.
  void save(Checkpoint& c, const std::string& prefix) const {
    c.put(prefix + "actor", actor_.parameters());
    c.put(prefix + "log_temperature", log_temperature_);
    nn::save_adam_state(c, prefix + "actor_adam", actor_adam_);
    critics_.save(c, prefix);
    nn::save_adam_state(c, prefix + "temperature_adam", temperature_adam_);
    c.put_integer(prefix + "updates", updates_);
  }

  /// Restore a state saved by `save` into an agent of the same architecture.
  void load(const Checkpoint& c, const std::string& prefix) {
    c.get(prefix + "actor", actor_.parameters());
    c.get(prefix + "log_temperature", log_temperature_);
    nn::load_adam_state(c, prefix + "actor_adam", actor_adam_);
    critics_.load(c, prefix);
    nn::load_adam_state(c, prefix + "temperature_adam", temperature_adam_);
    updates_ = c.integer(prefix + "updates");
  }

  /// The settings.
  const SacConfig& config() const { return config_; }
  /// Observation size.
  Eigen::Index observation_dim() const { return observation_dim_; }
  /// Action size.
  Eigen::Index action_dim() const { return action_dim_; }
  /// Number of updates so far.
  std::uint64_t update_count() const { return updates_; }
  /// The current temperature alpha.
  double temperature() const { return std::exp(static_cast<double>(log_temperature_(0))); }
  /// The entropy the temperature aims at.
  double target_entropy() const { return target_entropy_; }
  /// The actor network (outputs [mean; raw log std]).
  const nn::Mlp<Scalar>& actor() const { return actor_; }
  /// The first critic.
  const nn::Mlp<Scalar>& critic1() const { return critics_.first(); }
  /// The second critic.
  const nn::Mlp<Scalar>& critic2() const { return critics_.second(); }

 private:
  static int check_dims(Eigen::Index o, Eigen::Index a) {
    if (o <= 0 || a <= 0)
      throw InvalidArgument("Sac: observation_dim and action_dim must be positive, got " + std::to_string(o) +
                            " and " + std::to_string(a));
    return 0;
  }
  static nn::MlpConfig actor_network(Eigen::Index in, const std::vector<Eigen::Index>& hidden, Eigen::Index out) {
    nn::MlpConfig m;
    m.sizes.push_back(in);
    m.sizes.insert(m.sizes.end(), hidden.begin(), hidden.end());
    m.sizes.push_back(out);
    m.hidden = nn::Activation::relu;
    return m;
  }
  Matrix outputs(const Eigen::Ref<const Eigen::VectorXd>& observation, const char* where) const {
    if (observation.size() != observation_dim_)
      throw InvalidArgument(std::string("Sac::") + where + ": observation has size " +
                            std::to_string(observation.size()) + ", expected " + std::to_string(observation_dim_));
    const Matrix x = observation.cast<Scalar>();
    Matrix y;
    actor_.predict(x, y);
    return y;
  }
  void fill_noise(Eigen::Index a, Eigen::Index b, Rng& rng) {
    noise_.resize(a, b);
    for (Eigen::Index j = 0; j < b; ++j)
      for (Eigen::Index i = 0; i < a; ++i) noise_(i, j) = static_cast<Scalar>(rng.normal());
  }

  SacConfig config_;
  Eigen::Index observation_dim_, action_dim_;
  double target_entropy_;
  detail::SquashedGaussian<Scalar> head_;
  nn::Mlp<Scalar> actor_;
  detail::TwinCritics<Scalar> critics_;
  nn::Adam<Scalar> actor_adam_, temperature_adam_;
  nn::Vector<Scalar> log_temperature_;
  nn::Vector<Scalar> temperature_gradient_ = nn::Vector<Scalar>::Zero(1);
  std::uint64_t updates_ = 0;
  // Workspace reused across updates (no allocation after the first).
  Matrix head_outputs_, noise_, actions_, log_prob_, state_action_, q_next_, target_, grad1_, grad2_,
      grad_actions_, grad_log_prob_, grad_outputs_;
};

}  // namespace udil
