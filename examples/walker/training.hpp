#pragma once
/// @file
/// Expert training: the TD3 settings of `udil-walker train-expert`, and Gym's "terminate when
/// unhealthy" as a wrapper around a walker environment. With the wrapper the environment itself
/// (reward, physics, fixed horizon) is unchanged; only the episodes the expert trains on end at
/// the first step that is not upright, as in Gym's Hopper/Walker2d tasks. Without it TD3 settles
/// on falling forward and "swimming" along the ground (docs/walker.md), which earns as much
/// forward reward as a slow upright gait.

#include <udil/core/environment.hpp>
#include <udil/rl/td3.hpp>

#include <cstdint>
#include <vector>

#include "walker/environment.hpp"

namespace udil::walker {

/// The TD3 settings experts train with (`udil-walker train-expert`, walker/make_experts.sh): the
/// library's defaults with these hidden widths (actor and critics), minibatch size and initial
/// uniformly random env steps.
inline Td3Config expert_td3_config(const std::vector<Eigen::Index>& hidden, Eigen::Index batch,
                                   std::uint64_t random_steps) {
  Td3Config config;
  config.actor_hidden = config.critic_hidden = hidden;
  config.batch_size = batch;
  config.random_steps = random_steps;
  return config;
}

/// `Env` with episodes that end (terminated) when the torso leaves the upright range of the
/// healthy bonus. Bodies without a healthy bonus (the cheetah) never end early, nor does any body
/// when built with `ends = false` (the same type, for evaluations over the whole horizon).
template <class Env>
class EndWhenFallen {
 public:
  using Observation = typename Env::Observation;
  using Action = typename Env::Action;

  explicit EndWhenFallen(Env env = Env(), bool ends = true) : env_(std::move(env)), ends_(ends) {}

  Eigen::Index observation_dim() const { return env_.observation_dim(); }
  Eigen::Index action_dim() const { return env_.action_dim(); }
  Observation reset(std::uint64_t seed) { return env_.reset(seed); }

  /// The wrapped step; `terminated` is set when the body has a healthy bonus and is not upright.
  Step<Observation> step(const Action& action) {
    Step<Observation> s = env_.step(action);
    const BodySpec& spec = env_.spec();
    if (ends_ && spec.healthy_bonus > 0 &&
        !is_upright(spec.healthy, s.observation(ObservationLayout::torso_height),
                    s.observation(ObservationLayout::torso_angle)))
      s.terminated = true;
    return s;
  }

  double task_metric() const { return env_.task_metric(); }
  const BodySpec& spec() const { return env_.spec(); }
  /// The wrapped environment.
  const Env& inner() const { return env_; }

 private:
  Env env_;
  bool ends_;
};

static_assert(check_environment<EndWhenFallen<HopperEnvironment>>());

}  // namespace udil::walker
