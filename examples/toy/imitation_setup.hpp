#pragma once
/// @file
/// What the point-mass imitation runs share (tests and the udil-toy-cross-domain program): the
/// scripted expert's trajectories and DAC settings scaled down to these 15-step toys.
#include "point_mass.hpp"

#include <udil/rl/dac_learner.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace udil::toy {

/// `n` trajectories of the scripted expert's point-mass states (16 x 2 each, rows = time), reset
/// with seeds 500, 501, ...: already the expert's embedding, as DacLearner takes it.
inline std::vector<Eigen::MatrixXd> expert_trajectories(int n, const PointMass::Config& task = {}) {
  std::vector<Eigen::MatrixXd> out;
  PointMass env(task);
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd states(task.horizon + 1, 2);
    auto o = env.reset(500 + static_cast<std::uint64_t>(i));
    states.row(0) = o.transpose();
    for (Eigen::Index t = 1; t < states.rows(); ++t) {
      o = env.step(env.expert_action(o)).observation;
      states.row(t) = o.transpose();
    }
    out.push_back(states);
  }
  return out;
}

/// DAC settings scaled down for the toys: 64-64 networks, 600 random steps, no actor learning-rate
/// halving, every expert transition, evaluations of 20 episodes every 1500 env steps; and what
/// learning g across domains took here (docs/notes/2026-12-18-session13.md; the stacked D of DAC
/// stays reachable through `discriminator.features`): D sees [z; z' - z] standardised by the
/// expert's statistics and each transition's time, with DAC's penalty 10; one g step per D step;
/// and a price of 1 on the correlation of g's outputs (`encoder_decorrelation`), without which a
/// third to a half of the seeds fold g onto the line through the goal. Rotated view, 30k env
/// steps, seeds 0-5: 0.89 +- 0.01 of the expert with the price, 0.02 +- 0.39 without.
inline DacConfig small_dac_config() {
  DacConfig c;
  c.td3.actor_hidden = {64, 64};
  c.td3.critic_hidden = {64, 64};
  c.td3.random_steps = 600;
  c.td3.actor_lr_halving_period = 0;
  c.discriminator.hidden = {64, 64};
  c.discriminator.features = TransitionFeatures::difference;
  c.discriminator.standardize_inputs = true;
  c.time_in_embedding = true;
  c.expert_subsampling = 1;
  c.encoder_every = 1;
  c.encoder_decorrelation = 1.0;
  c.evaluation_interval = 1500;
  c.evaluation_episodes = 20;
  return c;
}

}  // namespace udil::toy
