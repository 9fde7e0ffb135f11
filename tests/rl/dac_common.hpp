#pragma once
// Shared by the DacLearner tests: expert data and small settings for the point-mass toys.
#include <toy/point_mass.hpp>
#include <udil/rl/dac_learner.hpp>

#include <vector>

namespace udil::test {

/// `n` scripted-expert trajectories of point-mass states (rows = time), from seeds 500, 501, ...
inline std::vector<Eigen::MatrixXd> point_mass_demonstrations(int n, const toy::PointMass::Config& task = {}) {
  std::vector<Eigen::MatrixXd> out;
  toy::PointMass env(task);
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd states(16, 2);
    auto o = env.reset(500 + static_cast<std::uint64_t>(i));
    states.row(0) = o.transpose();
    for (int t = 1; t <= 15; ++t) {
      o = env.step(env.expert_action(o)).observation;
      states.row(t) = o.transpose();
    }
    out.push_back(states);
  }
  return out;
}

/// DAC settings scaled down for the toys (64-unit networks, short warm-up, all expert transitions).
inline DacConfig toy_dac_config() {
  DacConfig c;
  c.td3.actor_hidden = {64, 64};
  c.td3.critic_hidden = {64, 64};
  c.td3.random_steps = 600;
  c.td3.actor_lr_halving_period = 0;
  c.discriminator.hidden = {64, 64};
  c.expert_subsampling = 1;
  c.encoder_every = 1;
  c.evaluation_interval = 1500;
  c.evaluation_episodes = 20;
  return c;
}

}  // namespace udil::test
