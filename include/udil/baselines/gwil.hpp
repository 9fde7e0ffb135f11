#pragma once
/// @file
/// `udil::GwilLearner<Env>`: the GWIL baseline (Fickinger et al. 2021, "Cross-domain imitation
/// learning via optimal transport"). After each episode the learner's trajectory is coupled with
/// ONE expert demonstration by entropic Gromov-Wasserstein over intra-domain distances, each
/// transition gets the pseudo-reward of its point, and the rewarded transitions go into the replay
/// buffer of a TD3 agent that is updated after every env step. GWIL used SAC; udil uses its TD3.
/// GW sees only distances inside each domain, so the policy is recovered at best up to an isometry
/// of the expert's trajectory (GWIL's Remark 1): e.g. a mirrored or reversed motion scores as well.
/// Like DacLearner it runs the shared episode loop, reports through a `RunObserver`, checkpoints at
/// episode ends and resumes bit for bit.

#include <udil/baselines/gromov_wasserstein.hpp>
#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/rl/detail/episode_loop.hpp>
#include <udil/rl/detail/learner_checkpoint.hpp>
#include <udil/rl/detail/running_mean.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>
#include <udil/rl/td3.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace udil {

/// Which points of a learner episode GW compares with the expert's.
enum class GwilPoints {
  /// The T + 1 observations s_0..s_T; transition t is rewarded with the reward of s_{t+1} (the
  /// state it reached). Use when the expert's demonstration has states only (as udil's).
  states,
  /// The T points [s_t; a_t]; transition t gets the reward of its own point (GWIL with actions).
  states_and_actions
};

/// Settings of a GwilLearner (the run schedule's from `RunSchedule`). Defaults: GWIL's (entropic
/// GW, epsilon 5e-3, normalised distances) and udil's TD3 defaults (`Td3Config`; GWIL used SAC).
struct GwilConfig : RunSchedule {
  Td3Config td3{};                  ///< The policy learner (TD3 instead of GWIL's SAC).
  GromovWassersteinConfig gw{};     ///< The coupling's solver (GWIL: entropic, epsilon 5e-3).
  bool normalise_distances = true;  ///< Divide each distance matrix by its maximum (GWIL).
  GwilPoints points = GwilPoints::states;  ///< The learner's points (the expert's are given).
  /// Factor on the pseudo-rewards before they are stored (1: GWIL's formula; rewards lie in
  /// [-1/m, 0] for m learner points, so a factor of about m gives rewards of order one).
  double reward_scale = 1.0;

  /// Adds the fields that shape training to `r` (see `RunSchedule::record`).
  void record(SettingsRecord& r) const {
    RunSchedule::record(r);
    r.add_group("td3.", td3);
    r.add_group("gw.", gw);
    r.add("normalise_distances", normalise_distances);
    r.add("points", points);
    r.add("reward_scale", reward_scale);
  }

  /// Throws `InvalidArgument` naming the first bad field.
  void validate() const {
    td3.validate();
    gw.validate();
    const auto fail = [](const std::string& what) { throw InvalidArgument("GwilConfig::" + what); };
    if (!(reward_scale > 0) || !std::isfinite(reward_scale))
      fail("reward_scale: must be finite and > 0");
    validate_schedule("GwilConfig");
  }
};

/// Means of the learner's statistics since the last evaluation.
struct GwilStatistics {
  double gw_loss = std::nan("");             ///< GW loss of the episodes' couplings.
  double solver_iterations = std::nan("");   ///< Outer GW iterations per episode.
  double converged_fraction = std::nan("");  ///< Fraction of couplings that converged.
  double critic_loss = std::nan("");         ///< TD3 critic loss.
};

/// The GWIL learner (see the file comment). `Env` is the learner's environment.
template <class Env, class Scalar = float>
class GwilLearner {
  static_assert(check_environment<Env>(),
                "udil::GwilLearner<Env>: Env must be a udil::Environment.");

 public:
  /// A learner for `env` imitating one expert trajectory (rows = time, columns = the expert's
  /// features, e.g. its states; at least 2 rows).
  GwilLearner(Env env, const Eigen::MatrixXd& expert_trajectory, const GwilConfig& config,
              std::uint64_t seed) requires std::copy_constructible<Env>
      : GwilLearner(env, std::move(env), expert_trajectory, config, seed) {}

  /// As above for environments that cannot be copied: `evaluation_env` (an equal, fresh instance)
  /// runs the evaluation episodes.
  GwilLearner(Env env, Env evaluation_env, const Eigen::MatrixXd& expert_trajectory,
              const GwilConfig& config, std::uint64_t seed)
      : config_((config.validate(), config)),
        env_(std::move(env)),
        eval_env_(std::move(evaluation_env)),
        rng_(seed),
        expert_distances_(expert_matrix(expert_trajectory, config_)),
        td3_(env_.observation_dim(), env_.action_dim(), config_.td3, rng_),
        buffer_(env_.observation_dim(), env_.action_dim(), config_.td3.buffer_capacity),
        events_(config_) {}

  /// Train for `steps` more env steps (whole episodes: may overrun by less than one episode),
  /// telling `observer` of each episode, evaluation and checkpoint time (`RunObserver`).
  void train(std::uint64_t steps, const RunObserver& observer = {}) {
    const std::uint64_t end = env_steps_ + steps;
    while (env_steps_ < end) run_episode(observer);
  }

  /// GWIL's pseudo-rewards of a learner trajectory's points (rows = points, as `GwilPoints`
  /// describes) against the expert, scaled by `reward_scale`; also returns the solver's result.
  Eigen::VectorXd point_rewards(const Eigen::Ref<const Eigen::MatrixXd>& learner_points,
                                GromovWassersteinResult* result = nullptr) const {
    const Eigen::MatrixXd c = intra_domain_distances(learner_points, config_.normalise_distances);
    GromovWassersteinResult r = entropic_gromov_wasserstein(expert_distances_, c, config_.gw);
    Eigen::VectorXd rewards = config_.reward_scale * gwil_rewards(expert_distances_, c, r.coupling);
    if (result) *result = std::move(r);
    return rewards;
  }

  /// Deterministic evaluation of the current policy (the env's task metric, or the return).
  Evaluation evaluate_policy() {
    const auto policy = [this](const typename Env::Observation& o) { return act(o); };
    return evaluate(eval_env_, policy, config_.evaluation_episodes, config_.evaluation_seed,
                    config_.max_episode_steps);
  }

  /// The deterministic action for an observation.
  typename Env::Action act(const typename Env::Observation& observation) const {
    return typename Env::Action(td3_.act(Eigen::VectorXd(observation)));
  }

  /// Write the whole learner state to `path` atomically (between `train` calls or from the
  /// periodic checkpoints: always at an episode end, where no episode is half stored). Resuming
  /// with `load_checkpoint` continues the same run exactly.
  void save_checkpoint(const std::string& path) const {
    Checkpoint c;
    td3_.save(c, "td3/");
    buffer_.save(c, "buffer/");
    c.put_rng("rng", rng_);
    c.put_integers("counters", {env_steps_, events_.next_evaluation, events_.next_checkpoint});
    detail::put_settings(c, config_);
    detail::put_learning_curve(c, "learning_curve", curve_);
    detail::put_statistics(c, "statistics", statistic_fields(*this));
    c.put("last_episode_rewards", last_rewards_);
    c.save(path);
  }

  /// Restore a state written by `save_checkpoint` into a learner built with the same settings,
  /// environment and expert trajectory (the expert's distances are not stored: they follow from
  /// those). Changed settings are refused or allowed and returned as by
  /// `DacLearner::load_checkpoint` (`GwilConfig::record`).
  std::vector<std::string> load_checkpoint(const std::string& path,
                                           ChangedSettings on_change = ChangedSettings::refuse) {
    const Checkpoint c = Checkpoint::load(path);
    std::vector<std::string> changes = detail::check_settings(c, config_, on_change);
    td3_.load(c, "td3/");
    buffer_.load(c, "buffer/");
    c.get_rng("rng", rng_);
    const auto counters = c.integers("counters");
    if (counters.size() != 3)
      throw FileError(path, "checkpoint entry 'counters' has " + std::to_string(counters.size()) +
                                " values, expected 3 (not a GwilLearner checkpoint?)");
    env_steps_ = counters[0];
    events_.next_evaluation = counters[1];
    events_.next_checkpoint = counters[2];
    curve_ = detail::get_learning_curve<EvaluationPoint>(c, "learning_curve");
    detail::get_statistics(c, "statistics", statistic_fields(*this));
    last_rewards_ = c.matrix<double>("last_episode_rewards");
    return changes;
  }

  /// Env steps taken so far.
  std::uint64_t env_steps() const { return env_steps_; }
  /// Evaluations so far, in order.
  const std::vector<EvaluationPoint>& learning_curve() const { return curve_; }
  /// Means of the statistics since the last evaluation.
  const GwilStatistics& statistics() const { return statistics_; }
  /// The rewards given to the last episode's transitions, in order.
  const Eigen::VectorXd& last_episode_rewards() const { return last_rewards_; }
  /// The expert's (normalised) distance matrix.
  const Eigen::MatrixXd& expert_distances() const { return expert_distances_; }
  /// The policy learner.
  const Td3<Scalar>& td3() const { return td3_; }
  /// The replay buffer (transitions with their GWIL rewards).
  const ReplayBuffer<Scalar>& buffer() const { return buffer_; }
  /// The settings.
  const GwilConfig& config() const { return config_; }

 private:
  static Eigen::MatrixXd expert_matrix(const Eigen::MatrixXd& expert, const GwilConfig& config) {
    if (expert.rows() < 2 || expert.cols() < 1)
      throw InvalidArgument("GwilLearner: the expert trajectory is " +
                            std::to_string(expert.rows()) + "x" + std::to_string(expert.cols()) +
                            ", expected at least 2 rows (time) and 1 column");
    if (!expert.allFinite())
      throw InvalidArgument("GwilLearner: the expert trajectory has a NaN or infinite entry");
    return intra_domain_distances(expert, config.normalise_distances);
  }

  void run_episode(const RunObserver& observer) {
    observations_.clear();
    actions_.clear();
    terminated_.clear();
    const auto explore = [this](const typename Env::Observation& observation, std::int64_t) {
      return typename Env::Action(td3_.explore(Eigen::VectorXd(observation), rng_));
    };
    const auto store = [this](const typename Env::Observation& observation,
                              const typename Env::Action& action, const auto& s, std::int64_t t) {
      if (t == 0) observations_.push_back(Eigen::VectorXd(observation));
      actions_.push_back(Eigen::VectorXd(action));
      observations_.push_back(Eigen::VectorXd(s.observation));
      terminated_.push_back(s.terminated);
    };
    // Rewards of this episode exist only at its end: the updates draw from earlier episodes.
    const auto after_step = [this] {
      if (env_steps_ < config_.td3.random_steps || buffer_.size() == 0) return;
      td3_.apply_learning_rate_schedule(env_steps_);
      for (int u = 0; u < config_.td3.updates_per_step; ++u) {
        buffer_.sample(config_.td3.batch_size, rng_, batch_);
        running_.critic_loss.add(td3_.update(batch_, rng_).critic);
      }
    };
    const detail::EpisodeEnd episode =
        detail::run_episode(env_, rng_, env_steps_,
                            {config_.td3.random_steps, config_.max_episode_steps, detail::no_stop},
                            explore, store, after_step);
    store_episode(env_.observation_dim(), env_.action_dim());
    events_.at_episode_end(env_steps_, episode.episode_return, config_, observer,
                           [this] { record_evaluation(); });
  }

  // Couple the episode with the expert and store its transitions with their pseudo-rewards.
  void store_episode(Eigen::Index o, Eigen::Index a) {
    const auto steps = static_cast<Eigen::Index>(actions_.size());
    const bool with_actions = config_.points == GwilPoints::states_and_actions;
    Eigen::MatrixXd points(with_actions ? steps : steps + 1, with_actions ? o + a : o);
    for (Eigen::Index t = 0; t < points.rows(); ++t) {
      const auto i = static_cast<std::size_t>(t);
      points.row(t).head(o) = observations_[i].transpose();
      if (with_actions) points.row(t).tail(a) = actions_[i].transpose();
    }
    GromovWassersteinResult result;
    const Eigen::VectorXd rewards = point_rewards(points, &result);
    last_rewards_ = with_actions ? rewards : Eigen::VectorXd(rewards.tail(steps));
    for (Eigen::Index t = 0; t < steps; ++t) {
      const auto i = static_cast<std::size_t>(t);
      buffer_.add(observations_[i], actions_[i], last_rewards_(t), observations_[i + 1],
                  terminated_[i]);
    }
    running_.gw_loss.add(result.loss);
    running_.solver_iterations.add(static_cast<double>(result.iterations));
    running_.converged_fraction.add(result.converged ? 1.0 : 0.0);
  }

  void record_evaluation() {
    const Evaluation e = evaluate_policy();
    curve_.push_back({env_steps_, e.mean, e.standard_error});
    for (const auto& [running, statistic] : statistic_fields(*this)) *statistic = running->take();
  }

  // Each running mean with the statistic it is taken into (const for a const learner).
  template <class Self>
  static auto statistic_fields(Self& self) {
    auto& r = self.running_;
    auto& s = self.statistics_;
    return std::array{std::pair{&r.gw_loss, &s.gw_loss},
                      std::pair{&r.solver_iterations, &s.solver_iterations},
                      std::pair{&r.converged_fraction, &s.converged_fraction},
                      std::pair{&r.critic_loss, &s.critic_loss}};
  }

  GwilConfig config_;
  Env env_, eval_env_;
  Rng rng_;
  Eigen::MatrixXd expert_distances_;
  Td3<Scalar> td3_;
  ReplayBuffer<Scalar> buffer_;
  std::uint64_t env_steps_ = 0;
  detail::LearnerEvents events_;
  std::vector<EvaluationPoint> curve_;
  GwilStatistics statistics_;
  struct {
    detail::RunningMean gw_loss, solver_iterations, converged_fraction, critic_loss;
  } running_;  // since the last evaluation
  Eigen::VectorXd last_rewards_;
  // The current episode.
  std::vector<Eigen::VectorXd> observations_, actions_;
  std::vector<bool> terminated_;
  TransitionBatch<Scalar> batch_;
};

}  // namespace udil
