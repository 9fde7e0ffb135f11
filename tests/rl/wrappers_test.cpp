#include <gtest/gtest.h>

#include <udil/rl/wrappers.hpp>

namespace {

// Counts up from 0; terminates when the count reaches `end`; reward = count.
struct Counter {
  using Observation = Eigen::Matrix<double, 1, 1>;
  using Action = Eigen::Matrix<double, 1, 1>;
  int end = 3;
  int count = 0;
  Eigen::Index observation_dim() const { return 1; }
  Eigen::Index action_dim() const { return 1; }
  Observation reset(std::uint64_t) {
    count = 0;
    return Observation(0.0);
  }
  udil::Step<Observation> step(const Action&) {
    ++count;
    return {Observation(count), static_cast<double>(count), count >= end, false};
  }
  double task_metric() const { return count; }
};

TEST(FixedHorizon, HoldsTheTerminalStateUntilTheHorizon) {
  udil::FixedHorizon env(Counter{}, 6);
  static_assert(udil::EnvironmentWithMetric<decltype(env)>);
  env.reset(0);
  const Counter::Action a(0.0);
  std::vector<double> observations, rewards;
  for (int t = 0; t < 6; ++t) {
    auto s = env.step(a);
    EXPECT_FALSE(s.terminated);
    EXPECT_EQ(s.truncated, t == 5);
    observations.push_back(s.observation(0));
    rewards.push_back(s.reward);
  }
  EXPECT_EQ(observations, (std::vector<double>{1, 2, 3, 3, 3, 3}));
  EXPECT_EQ(rewards, (std::vector<double>{1, 2, 3, 0, 0, 0}));
  // A second episode starts afresh.
  EXPECT_EQ(env.reset(1)(0), 0.0);
  EXPECT_EQ(env.step(a).observation(0), 1.0);
}

TEST(FixedHorizon, ContinueKeepsSteppingTheWrappedEnvironment) {
  udil::FixedHorizon env(Counter{}, 5, udil::OnTermination::continue_);
  env.reset(0);
  udil::Step<Counter::Observation> s;
  for (int t = 0; t < 5; ++t) s = env.step(Counter::Action(0.0));
  EXPECT_EQ(s.observation(0), 5.0);
  EXPECT_TRUE(s.truncated);
  EXPECT_FALSE(s.terminated);
  EXPECT_THROW(udil::FixedHorizon(Counter{}, 0), udil::InvalidArgument);
}

TEST(AbsorbingState, TerminationLeadsToTheAbsorbingStateUntilTheHorizon) {
  udil::AbsorbingState env(Counter{}, 5);
  static_assert(udil::Environment<decltype(env)>);
  EXPECT_EQ(env.observation_dim(), 2);
  const auto first = env.reset(0);
  EXPECT_EQ(first, Eigen::Vector2d(0, 0));
  EXPECT_FALSE(decltype(env)::is_absorbing(first));
  std::vector<Eigen::VectorXd> obs;
  std::vector<double> rewards;
  udil::Step<Eigen::VectorXd> s;
  for (int t = 0; t < 5; ++t) {
    s = env.step(Counter::Action(0.0));
    EXPECT_FALSE(s.terminated);
    EXPECT_EQ(s.truncated, t == 4);
    obs.push_back(s.observation);
    rewards.push_back(s.reward);
  }
  EXPECT_EQ(obs[1], Eigen::Vector2d(2, 0));
  // Step 3 terminated the counter: its next state is absorbing (zeros, indicator 1), and stays so.
  for (int t = 2; t < 5; ++t) {
    EXPECT_EQ(obs[t], Eigen::Vector2d(0, 1));
    EXPECT_TRUE(decltype(env)::is_absorbing(obs[t]));
  }
  EXPECT_EQ(rewards, (std::vector<double>{1, 2, 3, 0, 0}));
  EXPECT_EQ(env.task_metric(), 3.0);
}

}  // namespace
