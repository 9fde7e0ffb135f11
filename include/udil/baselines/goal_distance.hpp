#pragma once
/// @file
/// The goal-distance reward ("simplified UDIL", XIRL-style): r = -scale * ||f_L(s') - goal||, with
/// goal = mean embedding of the demonstrations' final states and
/// scale = 1 / mean_i ||embedding of demonstration i's first state - goal||, so a learner that
/// stays at a typical start earns about -1 per step and one at the goal earns 0. Optionally each
/// entry of the difference is divided by the spread of the demonstrations' final states in it
/// (GoalWeighting::final_spread), so entries on which the demonstrations end alike count most.

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace udil {

/// How the entries of z - goal are weighted in the distance.
enum class GoalWeighting {
  none,         ///< ||z - goal|| (XIRL)
  final_spread  ///< ||(z - goal) ./ sd||, sd of the final states per entry (floored at 1e-3 of
                ///< the largest): where demonstrations end far apart, the goal says little
};

/// The goal embedding and distance scale computed from embedded demonstrations.
class GoalDistanceReward {
 public:
  /// From the expert's embedded trajectories (each T_i x d, rows = time, at least one row each).
  explicit GoalDistanceReward(const std::vector<Eigen::MatrixXd>& embedded_trajectories,
                              GoalWeighting weighting = GoalWeighting::none) {
    if (embedded_trajectories.empty())
      throw InvalidArgument("GoalDistanceReward: no embedded trajectories");
    const Eigen::Index d = embedded_trajectories.front().cols();
    goal_ = Eigen::VectorXd::Zero(d);
    for (std::size_t i = 0; i < embedded_trajectories.size(); ++i) {
      const auto& t = embedded_trajectories[i];
      if (t.rows() == 0 || t.cols() != d)
        throw InvalidArgument("GoalDistanceReward: trajectory " + std::to_string(i) +
                              " has shape " + std::to_string(t.rows()) + "x" +
                              std::to_string(t.cols()) + ", expected at least one row and " +
                              std::to_string(d) + " columns");
      goal_ += t.row(t.rows() - 1).transpose();
    }
    const auto n = static_cast<double>(embedded_trajectories.size());
    goal_ /= n;
    weights_ = Eigen::VectorXd::Ones(d);
    if (weighting == GoalWeighting::final_spread) {
      Eigen::ArrayXd variance = Eigen::ArrayXd::Zero(d);
      for (const auto& t : embedded_trajectories)
        variance += (t.row(t.rows() - 1).transpose() - goal_).array().square();
      const Eigen::ArrayXd sd = (variance / n).sqrt();
      if (!(sd.maxCoeff() > 0.0))
        throw InvalidArgument(
            "GoalDistanceReward: GoalWeighting::final_spread needs demonstrations whose final "
            "states differ");
      weights_ = 1.0 / sd.max(1e-3 * sd.maxCoeff());
    }
    double mean_start_distance = 0.0;
    for (const auto& t : embedded_trajectories)
      mean_start_distance += distance(t.row(0).transpose());
    mean_start_distance /= static_cast<double>(embedded_trajectories.size());
    if (!(mean_start_distance > 0.0) || !std::isfinite(mean_start_distance))
      throw InvalidArgument(
          "GoalDistanceReward: the demonstrations start at their goal (mean start distance " +
          std::to_string(mean_start_distance) + "), so the distance cannot be scaled");
    scale_ = 1.0 / mean_start_distance;
  }

  /// The reward for reaching embedded state `z_next`.
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& z_next) const {
    if (z_next.size() != goal_.size())
      throw InvalidArgument("GoalDistanceReward: embedding of size " +
                            std::to_string(z_next.size()) + ", expected " +
                            std::to_string(goal_.size()));
    return -scale_ * distance(z_next);
  }

  /// The goal embedding.
  const Eigen::VectorXd& goal() const { return goal_; }
  /// The distance scale (1 / mean start distance).
  double scale() const { return scale_; }
  /// Per-entry weights of z - goal (ones unless GoalWeighting::final_spread).
  const Eigen::VectorXd& weights() const { return weights_; }

 private:
  double distance(const Eigen::Ref<const Eigen::VectorXd>& z) const {
    return (z - goal_).cwiseProduct(weights_).norm();
  }

  Eigen::VectorXd goal_, weights_;
  double scale_ = 1.0;
};

/// Replaces an environment's reward by the goal-distance reward of `embed(next observation)`, where
/// `embed` maps a learner observation into the expert's embedding (f_L). Training any RL agent on
/// it is the simplified UDIL of the paper's sweep experiments. Dynamics and task metric are
/// unchanged.
template <Environment Env, class Embed>
requires std::is_invocable_r_v<Eigen::VectorXd, Embed&, const typename Env::Observation&>
class GoalDistanceEnvironment {
 public:
  using Observation = typename Env::Observation;
  using Action = typename Env::Action;

  /// Wrap `env` with the reward and learner embedding.
  GoalDistanceEnvironment(Env env, GoalDistanceReward reward, Embed embed)
      : env_(std::move(env)), reward_(std::move(reward)), embed_(std::move(embed)) {}

  /// Observation size (unchanged).
  Eigen::Index observation_dim() const { return env_.observation_dim(); }
  /// Action size (unchanged).
  Eigen::Index action_dim() const { return env_.action_dim(); }
  /// Start an episode.
  Observation reset(std::uint64_t seed) { return env_.reset(seed); }
  /// Step the wrapped environment, rewarding by goal distance.
  Step<Observation> step(const Action& action) {
    Step<Observation> s = env_.step(action);
    s.reward = reward_(embed_(s.observation));
    return s;
  }
  /// The wrapped environment's task metric.
  double task_metric() const requires EnvironmentWithMetric<Env> { return env_.task_metric(); }
  /// The reward in use.
  const GoalDistanceReward& reward() const { return reward_; }
  /// The wrapped environment.
  Env& inner() { return env_; }

 private:
  Env env_;
  GoalDistanceReward reward_;
  Embed embed_;
};

}  // namespace udil
