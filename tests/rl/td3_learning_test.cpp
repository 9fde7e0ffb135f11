// End-to-end: TD3 on its own reward solves point-mass reaching (from about 0 to > 0.9).
#include <gtest/gtest.h>

#include <toy/point_mass.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/td3.hpp>

namespace {

TEST(Td3Learning, SolvesPointMassReaching) {
  udil::toy::PointMass env;
  udil::Td3Config config;
  config.actor_hidden = {64, 64};
  config.critic_hidden = {64, 64};
  config.random_steps = 500;
  udil::Rng rng(0);
  auto agent = udil::train_agent<udil::Td3<float>>(env, config, 6000, rng);
  const auto policy = [&](const Eigen::Vector2d& o) { return Eigen::Vector2d(agent.act(o)); };
  const auto result = udil::evaluate(env, policy, 20, 1'000'000);
  EXPECT_GT(result.mean, 0.9) << "mean task metric " << result.mean << " +- "
                              << result.standard_error;
}

}  // namespace
