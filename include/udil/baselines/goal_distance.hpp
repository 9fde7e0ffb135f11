#pragma once
/// @file
/// The goal-distance reward ("simplified UDIL", XIRL-style): r = -scale * ||f_L(s') - goal||, with
/// goal = mean embedding of the demonstrations' final states (optionally their median,
/// GoalStatistic::median) and scale = 1 / mean_i ||embedding of demonstration i's first state -
/// goal||, so a learner that stays at a typical start earns about -1 per step and one at the goal
/// earns 0. Optionally each entry of the difference is divided by the spread of the
/// demonstrations' final states in it (GoalWeighting::final_spread), so entries on which the
/// demonstrations end alike count most.

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>

#include <Eigen/Core>

#include <algorithm>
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

/// Which statistic of the demonstrations' final embedded states is the goal.
enum class GoalStatistic {
  mean,   ///< their mean (XIRL)
  median  ///< their median, entry by entry: a few demonstrations that end short of the task (a
          ///< block left behind) do not pull the goal out of where the others end
};

/// How a GoalDistanceReward forms its goal and distance (defaults: XIRL).
struct GoalDistanceOptions {
  GoalStatistic goal = GoalStatistic::mean;       ///< the goal among the final states
  GoalWeighting weighting = GoalWeighting::none;  ///< the weights of z - goal's entries
};

/// The goal embedding and distance scale computed from embedded demonstrations.
class GoalDistanceReward {
 public:
  /// From the expert's embedded trajectories (each T_i x d, rows = time, at least one row each).
  explicit GoalDistanceReward(const std::vector<Eigen::MatrixXd>& embedded_trajectories,
                              const GoalDistanceOptions& options = {}) {
    if (embedded_trajectories.empty())
      throw InvalidArgument("GoalDistanceReward: no embedded trajectories");
    const Eigen::Index d = embedded_trajectories.front().cols();
    Eigen::MatrixXd finals(d, static_cast<Eigen::Index>(embedded_trajectories.size()));
    for (std::size_t i = 0; i < embedded_trajectories.size(); ++i) {
      const auto& t = embedded_trajectories[i];
      if (t.rows() == 0 || t.cols() != d)
        throw InvalidArgument("GoalDistanceReward: trajectory " + std::to_string(i) +
                              " has shape " + std::to_string(t.rows()) + "x" +
                              std::to_string(t.cols()) + ", expected at least one row and " +
                              std::to_string(d) + " columns");
      finals.col(static_cast<Eigen::Index>(i)) = t.row(t.rows() - 1).transpose();
    }
    const auto n = static_cast<double>(embedded_trajectories.size());
    goal_ = options.goal == GoalStatistic::median ? median(finals) : finals.rowwise().mean();
    weights_ = Eigen::VectorXd::Ones(d);
    if (options.weighting == GoalWeighting::final_spread) {
      // The root-mean-square deviation from the goal: the sd for the mean goal.
      const Eigen::ArrayXd sd =
          ((finals.colwise() - goal_).array().square().rowwise().sum() / n).sqrt();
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
  // Per row; the mean of the two middle values for an even count.
  static Eigen::VectorXd median(const Eigen::MatrixXd& columns) {
    Eigen::VectorXd out(columns.rows());
    std::vector<double> row(static_cast<std::size_t>(columns.cols()));
    for (Eigen::Index r = 0; r < columns.rows(); ++r) {
      for (Eigen::Index c = 0; c < columns.cols(); ++c) row[static_cast<std::size_t>(c)] = columns(r, c);
      std::sort(row.begin(), row.end());
      const std::size_t m = row.size() / 2;
      out(r) = row.size() % 2 ? row[m] : 0.5 * (row[m - 1] + row[m]);
    }
    return out;
  }

  double distance(const Eigen::Ref<const Eigen::VectorXd>& z) const {
    return (z - goal_).cwiseProduct(weights_).norm();
  }

  Eigen::VectorXd goal_, weights_;
  double scale_ = 1.0;
};

/// A map of `Env`'s observations into the expert's embedding, as GoalDistanceEnvironment calls it.
template <class Embed, class Env>
concept LearnerEmbedding = Environment<Env> &&
    std::is_invocable_r_v<Eigen::VectorXd, Embed&, const typename Env::Observation&>;

/// Replaces an environment's reward by the goal-distance reward of `embed(next observation)`, where
/// `embed` maps a learner observation into the expert's embedding (f_L). Training any RL agent on
/// it is the simplified UDIL of the paper's sweep experiments. Dynamics and task metric are
/// unchanged.
template <class Env, class Embed>
class GoalDistanceEnvironment {
  static_assert(check_environment<Env>(),
                "udil::GoalDistanceEnvironment: Env must satisfy udil::Environment.");
  static_assert(!Environment<Env> || LearnerEmbedding<Embed, Env>,
                "udil::GoalDistanceEnvironment: embed(observation) must return an Eigen::VectorXd.");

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
