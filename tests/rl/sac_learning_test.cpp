// End-to-end: SAC on its own reward solves point-mass reaching (from about 0 to > 0.9).
#include <gtest/gtest.h>

#include <toy/point_mass.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/sac.hpp>

namespace {

TEST(SacLearning, SolvesPointMassReaching) {
  udil::toy::PointMass env;
  udil::SacConfig config;
  config.actor_hidden = {64, 64};
  config.critic_hidden = {64, 64};
  config.batch_size = 128;
  config.actor_learning_rate = config.critic_learning_rate = config.temperature_learning_rate = 1e-3;
  config.random_steps = 500;
  udil::Rng rng(0);
  auto agent = udil::train_agent<udil::Sac<float>>(env, config, 6000, rng);
  const auto policy = [&](const Eigen::Vector2d& o) { return Eigen::Vector2d(agent.act(o)); };
  const auto result = udil::evaluate(env, policy, 20, 1'000'000);
  EXPECT_GT(result.mean, 0.9) << "mean task metric " << result.mean << " +- " << result.standard_error;
}

}  // namespace
