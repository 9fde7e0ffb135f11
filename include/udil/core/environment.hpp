#pragma once
/// @file
/// The `udil::Environment` concept: the Gymnasium-like interface every learner template is written
/// against. Observations and actions are Eigen column vectors of double; actions live in [-1, 1]^n.

#include <udil/core/random.hpp>

#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <type_traits>

namespace udil {

/// A uniformly random action in [-1, 1]^action_dim, entry by entry from `rng` (learners' warm-up,
/// random policies).
inline Eigen::VectorXd random_action(Eigen::Index action_dim, Rng& rng) {
  Eigen::VectorXd action(action_dim);
  for (Eigen::Index i = 0; i < action_dim; ++i) action(i) = rng.uniform(-1.0, 1.0);
  return action;
}

/// What `step` returns (Gymnasium's five-tuple without `info`).
template <class Observation>
struct Step {
  Observation observation;  ///< The observation after the action.
  double reward = 0.0;      ///< The environment's own reward for this step.
  bool terminated = false;  ///< The episode reached a terminal state (do not bootstrap).
  bool truncated = false;   ///< The episode was cut by a time limit (bootstrap: not terminal).
};

namespace detail {

template <class T>
concept eigen_double_vector = std::is_base_of_v<Eigen::MatrixBase<T>, T> &&
                              std::same_as<typename T::Scalar, double> && T::ColsAtCompileTime == 1;

template <class E>
concept has_observation_type = requires {
  typename E::Observation;
}
&&eigen_double_vector<typename E::Observation>;
template <class E>
concept has_action_type = requires {
  typename E::Action;
}
&&eigen_double_vector<typename E::Action>;
template <class E>
concept has_dims = requires(const E& env) {
  { env.observation_dim() } -> std::convertible_to<Eigen::Index>;
  { env.action_dim() } -> std::convertible_to<Eigen::Index>;
};
template <class E>
concept has_reset = has_observation_type<E> && requires(E& env, std::uint64_t seed) {
  { env.reset(seed) } -> std::convertible_to<typename E::Observation>;
};
template <class E>
concept has_step = has_observation_type<E> && has_action_type<E> &&
    requires(E& env, const typename E::Action& action) {
  { env.step(action) } -> std::convertible_to<Step<typename E::Observation>>;
};

}  // namespace detail

/// A reinforcement-learning environment: `Observation`/`Action` types (Eigen column vectors of
/// double), `observation_dim()`/`action_dim()`, `reset(seed)` -> first observation and
/// `step(action)` -> `Step<Observation>`.
template <class E>
concept Environment = detail::has_observation_type<E> && detail::has_action_type<E> &&
    detail::has_dims<E> && detail::has_reset<E> && detail::has_step<E>;

/// An environment that also reports the task metric of the current episode (e.g. the final score
/// of the sweep arena, the distance a walker travelled), used by evaluators.
template <class E>
concept EnvironmentWithMetric = Environment<E> && requires(const E& env) {
  { env.task_metric() } -> std::convertible_to<double>;
};

/// Checks `Environment<E>` one requirement at a time, so a type that misses one gets a sentence
/// naming it instead of a page of concept diagnostics. Use as
/// `static_assert(check_environment<E>())`.
template <class E>
consteval bool check_environment() {
  static_assert(detail::has_observation_type<E>,
                "udil::Environment: the type must define `using Observation = "
                "Eigen::Matrix<double, N, 1>` (N fixed or Eigen::Dynamic).");
  static_assert(detail::has_action_type<E>,
                "udil::Environment: the type must define `using Action = "
                "Eigen::Matrix<double, M, 1>` (M fixed or Eigen::Dynamic).");
  static_assert(detail::has_dims<E>,
                "udil::Environment: the type must have `Eigen::Index observation_dim() const` and "
                "`Eigen::Index action_dim() const`.");
  static_assert(detail::has_reset<E>,
                "udil::Environment: the type must have `Observation reset(std::uint64_t seed)`.");
  static_assert(
      detail::has_step<E>,
      "udil::Environment: the type must have `udil::Step<Observation> step(const Action&)`.");
  return Environment<E>;
}

}  // namespace udil
