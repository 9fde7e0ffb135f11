#pragma once
/// @file
/// TD3 (Fujimoto et al. 2018): a deterministic tanh actor, twin critics on [s; a], target networks
/// with soft updates, target-policy smoothing and delayed actor updates. `Td3<Scalar>` is the agent
/// (one `update` per minibatch, rewards supplied by the caller so imitation learners can recompute
/// them); rl/off_policy.hpp's `run_agent` and `train_agent` train it on an environment's own reward.

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/io/settings_record.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/serialization.hpp>
#include <udil/rl/detail/twin_critics.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/replay_buffer.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace udil {

/// TD3 settings. Defaults are DAC's (google-research/dac) unless marked otherwise.
struct Td3Config {
  std::vector<Eigen::Index> actor_hidden = {400, 300};   ///< Actor hidden widths, ReLU (DAC; SB3 [400, 300]).
  std::vector<Eigen::Index> critic_hidden = {400, 300};  ///< Each critic's hidden widths, ReLU (DAC, SB3).
  double actor_learning_rate = 1e-3;   ///< Adam step size of the actor (DAC, SB3).
  double critic_learning_rate = 1e-3;  ///< Adam step size of the critics (DAC, SB3).
  /// Env steps after which the actor's learning rate is halved, repeatedly; 0 = constant (SB3).
  /// DAC uses 100000; `DacConfig` sets that.
  std::uint64_t actor_lr_halving_period = 0;
  double discount = 0.99;           ///< gamma (DAC, SB3).
  double tau = 0.005;               ///< Soft target update rate: target <- tau * online + (1 - tau) * target (DAC, SB3).
  double target_noise = 0.2;        ///< Std of the target policy smoothing noise, in action units (DAC, SB3).
  double target_noise_clip = 0.5;   ///< The smoothing noise is clipped to +- this (DAC, SB3).
  int policy_delay = 2;             ///< Critic updates per actor and target update (DAC, SB3).
  double exploration_noise = 0.1;   ///< Std of the Gaussian exploration noise, action units (DAC).
  Eigen::Index batch_size = 100;    ///< Minibatch size (DAC; SB3 256).
  Eigen::Index buffer_capacity = 1'000'000;  ///< Replay capacity in transitions (SB3, DAC).
  std::uint64_t random_steps = 1000;  ///< Initial env steps with uniform random actions (DAC; 1e4 for HalfCheetah).
  int updates_per_step = 1;         ///< `run_agent`: updates per env step once random steps are over (SB3).

  /// Adds every field to `r` (kept in step with the fields: a resume compares them).
  void record(SettingsRecord& r) const {
    r.add("actor_hidden", actor_hidden);
    r.add("critic_hidden", critic_hidden);
    r.add("actor_learning_rate", actor_learning_rate);
    r.add("critic_learning_rate", critic_learning_rate);
    r.add("actor_lr_halving_period", actor_lr_halving_period);
    r.add("discount", discount);
    r.add("tau", tau);
    r.add("target_noise", target_noise);
    r.add("target_noise_clip", target_noise_clip);
    r.add("policy_delay", policy_delay);
    r.add("exploration_noise", exploration_noise);
    r.add("batch_size", batch_size);
    r.add("buffer_capacity", buffer_capacity);
    r.add("random_steps", random_steps);
    r.add("updates_per_step", updates_per_step);
  }

  /// Throws `InvalidArgument` naming the first bad field.
  void validate() const {
    const auto fail = [](const std::string& what) { throw InvalidArgument("Td3Config::" + what); };
    for (auto w : actor_hidden)
      if (w <= 0) fail("actor_hidden: widths must be positive");
    for (auto w : critic_hidden)
      if (w <= 0) fail("critic_hidden: widths must be positive");
    if (!(actor_learning_rate > 0)) fail("actor_learning_rate: must be > 0");
    if (!(critic_learning_rate > 0)) fail("critic_learning_rate: must be > 0");
    if (!(discount >= 0 && discount <= 1)) fail("discount: must be in [0, 1], got " + std::to_string(discount));
    if (!(tau > 0 && tau <= 1)) fail("tau: must be in (0, 1], got " + std::to_string(tau));
    if (!(target_noise >= 0) || !(target_noise_clip >= 0)) fail("target_noise/target_noise_clip: must be >= 0");
    if (policy_delay < 1) fail("policy_delay: must be >= 1");
    if (!(exploration_noise >= 0)) fail("exploration_noise: must be >= 0");
    if (batch_size < 1) fail("batch_size: must be >= 1");
    if (buffer_capacity < 1) fail("buffer_capacity: must be >= 1");
    if (updates_per_step < 0) fail("updates_per_step: must be >= 0");
  }
};

/// Losses of one TD3 update.
struct Td3Losses {
  double critic = 0.0;        ///< mean (Q1 - y)^2 + mean (Q2 - y)^2.
  double actor = 0.0;         ///< -mean Q1(s, pi(s)) (NaN when the actor was not updated).
  bool actor_updated = false;  ///< Whether this was a delayed actor step.
};

/// The TD3 agent: networks, targets and optimisers. Actions are in [-1, 1]^action_dim.
template <class Scalar = float>
class Td3 {
 public:
  using Config = Td3Config;
  using ScalarType = Scalar;
  using Matrix = nn::Matrix<Scalar>;
  /// Where `save_run_checkpoint` puts the agent's entries.
  static constexpr const char* checkpoint_prefix = "td3/";
  using Vector = nn::Vector<Scalar>;

  /// A fresh agent; networks get PyTorch's default initialisation from `rng` (as in the TD3
  /// authors' code and SB3); targets start as copies.
  Td3(Eigen::Index observation_dim, Eigen::Index action_dim, const Td3Config& config, Rng& rng)
      : config_((config.validate(), config)),
        observation_dim_(observation_dim),
        action_dim_(action_dim),
        actor_(actor_config(observation_dim, action_dim, config), rng),
        critics_(observation_dim + action_dim, config.critic_hidden, config.critic_learning_rate, rng),
        actor_target_(actor_),
        actor_adam_({.learning_rate = config.actor_learning_rate}, actor_.parameter_count()) {
    if (observation_dim <= 0 || action_dim <= 0)
      throw InvalidArgument("Td3: observation_dim and action_dim must be positive, got " +
                            std::to_string(observation_dim) + " and " + std::to_string(action_dim));
  }

  /// The deterministic action pi(s) for one observation.
  Eigen::VectorXd act(const Eigen::Ref<const Eigen::VectorXd>& observation) const {
    check_observation(observation, "act");
    const Matrix x = observation.cast<Scalar>();
    Matrix y;
    actor_.predict(x, y);
    return y.col(0).template cast<double>();
  }

  /// pi(s) plus Gaussian exploration noise, clipped to [-1, 1].
  Eigen::VectorXd explore(const Eigen::Ref<const Eigen::VectorXd>& observation, Rng& rng) const {
    Eigen::VectorXd a = act(observation);
    for (Eigen::Index i = 0; i < a.size(); ++i) a(i) += config_.exploration_noise * rng.normal();
    return a.cwiseMax(-1.0).cwiseMin(1.0);
  }

  /// Deterministic actions for a batch of observations (observation_dim x B) into `actions`.
  void act_batch(const Eigen::Ref<const Matrix>& observations, Matrix& actions) const {
    actor_.predict(observations, actions);
  }

  /// One TD3 update on `batch` (its `rewards` row is the reward used). Throws `NumericalError`
  /// before changing any parameter if a loss is not finite.
  Td3Losses update(const TransitionBatch<Scalar>& batch, Rng& rng) {
    batch.check_shapes(observation_dim_, action_dim_, "Td3::update");
    const Eigen::Index b = batch.observations.cols();
    Td3Losses losses;
    const Eigen::Index o = observation_dim_, a = action_dim_;

    // Target: y = r + gamma * not_terminal * min(Q1', Q2')(s', clip(pi'(s') + clipped noise)).
    actor_target_.predict(batch.next_observations, next_actions_);
    const auto sigma = static_cast<Scalar>(config_.target_noise);
    const auto clip = static_cast<Scalar>(config_.target_noise_clip);
    for (Eigen::Index j = 0; j < b; ++j)
      for (Eigen::Index i = 0; i < a; ++i) {
        Scalar noise = std::clamp(sigma * static_cast<Scalar>(rng.normal()), -clip, clip);
        next_actions_(i, j) = std::clamp(next_actions_(i, j) + noise, Scalar(-1), Scalar(1));
      }
    state_action_.resize(o + a, b);
    state_action_.topRows(o) = batch.next_observations;
    state_action_.bottomRows(a) = next_actions_;
    critics_.target_minimum(state_action_, q_next_);
    target_ = batch.rewards.array() +
              static_cast<Scalar>(config_.discount) * batch.not_terminal.array() * q_next_.array();

    // Critics: minimise mean squared TD error of each.
    state_action_.topRows(o) = batch.observations;
    state_action_.bottomRows(a) = batch.actions;
    const Scalar inv_b = Scalar(1) / static_cast<Scalar>(b);
    losses.critic = critics_.squared_error(state_action_, target_);
    if (!std::isfinite(losses.critic))
      throw NumericalError("Td3::update: the critic loss is not finite (" + std::to_string(losses.critic) +
                           ") at update " + std::to_string(updates_) + "; training stopped");
    critics_.step();
    ++updates_;

    // Delayed actor: maximise Q1(s, pi(s)); then move all targets.
    losses.actor = std::nan("");
    if (updates_ % config_.policy_delay == 0) {
      actor_.zero_gradients();
      state_action_.bottomRows(a) = actor_.forward(batch.observations);
      const Matrix& q = critics_.first().forward(state_action_);
      losses.actor = -static_cast<double>(q.sum() * inv_b);
      if (!std::isfinite(losses.actor))
        throw NumericalError("Td3::update: the actor loss is not finite at update " + std::to_string(updates_) +
                             "; training stopped");
      grad_q_.setConstant(1, b, -inv_b);
      // Only dQ1/da is needed: no critic parameter gradients, no dQ1/ds.
      actor_.accumulate_gradients(critics_.first().input_gradient(grad_q_, o, a));
      actor_adam_.step(actor_.parameters(), actor_.gradients());
      detail::soft_update(actor_target_, actor_, config_.tau);
      critics_.soft_update(config_.tau);
      losses.actor_updated = true;
    }
    return losses;
  }

  /// Apply DAC's actor schedule for `env_steps` steps so far (halving every period; no-op when 0).
  void apply_learning_rate_schedule(std::uint64_t env_steps) {
    if (config_.actor_lr_halving_period == 0) return;
    const auto halvings = static_cast<double>(env_steps / config_.actor_lr_halving_period);
    actor_adam_.set_learning_rate(config_.actor_learning_rate * std::pow(0.5, halvings));
  }

  /// Save everything (networks, targets, optimiser states, update count) under `prefix`.
  void save(Checkpoint& c, const std::string& prefix) const {
    c.put(prefix + "actor", actor_.parameters());
    c.put(prefix + "actor_target", actor_target_.parameters());
    nn::save_adam_state(c, prefix + "actor_adam", actor_adam_);
    critics_.save(c, prefix);
    c.put_integer(prefix + "updates", updates_);
  }

  /// Restore a state saved by `save` into an agent of the same architecture.
  void load(const Checkpoint& c, const std::string& prefix) {
    c.get(prefix + "actor", actor_.parameters());
    c.get(prefix + "actor_target", actor_target_.parameters());
    nn::load_adam_state(c, prefix + "actor_adam", actor_adam_);
    critics_.load(c, prefix);
    updates_ = c.integer(prefix + "updates");
  }

  /// The settings.
  const Td3Config& config() const { return config_; }
  /// Observation size.
  Eigen::Index observation_dim() const { return observation_dim_; }
  /// Action size.
  Eigen::Index action_dim() const { return action_dim_; }
  /// Number of critic updates so far.
  std::uint64_t update_count() const { return updates_; }
  /// The actor network (tanh output).
  const nn::Mlp<Scalar>& actor() const { return actor_; }
  /// The first critic.
  const nn::Mlp<Scalar>& critic1() const { return critics_.first(); }
  /// The second critic.
  const nn::Mlp<Scalar>& critic2() const { return critics_.second(); }
  /// The actor's current learning rate.
  double actor_learning_rate() const { return actor_adam_.learning_rate(); }

 private:
  static nn::MlpConfig actor_config(Eigen::Index o, Eigen::Index a, const Td3Config& c) {
    nn::MlpConfig m;
    m.sizes.push_back(o);
    m.sizes.insert(m.sizes.end(), c.actor_hidden.begin(), c.actor_hidden.end());
    m.sizes.push_back(a);
    m.hidden = nn::Activation::relu;
    m.output = nn::Activation::tanh;
    return m;
  }
  void check_observation(const Eigen::Ref<const Eigen::VectorXd>& o, const char* where) const {
    if (o.size() != observation_dim_)
      throw InvalidArgument(std::string("Td3::") + where + ": observation has size " + std::to_string(o.size()) +
                            ", expected " + std::to_string(observation_dim_));
  }

  Td3Config config_;
  Eigen::Index observation_dim_, action_dim_;
  nn::Mlp<Scalar> actor_;
  detail::TwinCritics<Scalar> critics_;
  nn::Mlp<Scalar> actor_target_;
  nn::Adam<Scalar> actor_adam_;
  std::uint64_t updates_ = 0;
  // Workspace reused across updates (no allocation after the first).
  Matrix next_actions_, state_action_, q_next_, target_, grad_q_;
};

}  // namespace udil
