#include <gtest/gtest.h>

#include <toy/point_mass.hpp>
#include <udil/rl/sac.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

namespace {

udil::SacConfig small_config() {
  udil::SacConfig c;
  c.actor_hidden = {16, 16};
  c.critic_hidden = {16, 16};
  c.batch_size = 32;
  c.random_steps = 100;
  return c;
}

template <class Scalar = double>
udil::TransitionBatch<Scalar> random_batch(Eigen::Index o, Eigen::Index a, Eigen::Index b, udil::Rng& rng) {
  udil::TransitionBatch<Scalar> batch;
  using M = typename udil::TransitionBatch<Scalar>::Matrix;
  const auto fill = [&](M& m, Eigen::Index rows) {
    m.resize(rows, b);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<Scalar>(rng.uniform(-1, 1));
  };
  fill(batch.observations, o);
  fill(batch.actions, a);
  fill(batch.next_observations, o);
  batch.rewards = batch.observations.row(0) - batch.actions.row(0).cwiseAbs2();
  batch.not_terminal = M::Ones(1, b);
  return batch;
}

using Head = udil::detail::SquashedGaussian<double>;
using Matrix = Head::Matrix;

TEST(Sac, ConfigValidationNamesTheField) {
  udil::SacConfig c;
  c.log_std_min = 3.0;
  try {
    c.validate();
    FAIL();
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("SacConfig::log_std_min"), std::string::npos);
  }
  c = udil::SacConfig{};
  c.initial_temperature = 0.0;
  udil::Rng rng;
  EXPECT_THROW(udil::Sac<float>(3, 1, c, rng), udil::InvalidArgument);
  EXPECT_THROW(udil::Sac<float>(0, 1, small_config(), rng), udil::InvalidArgument);
}

// The log density against the change of variables written out: a = tanh(u), u ~ N(mean, sd^2),
// log pi(a) = log N(u) - log(1 - a^2), summed over the action's entries.
TEST(Sac, SquashedGaussianLogDensityIsTheChangeOfVariables) {
  const Head head{-5.0, 2.0};
  Matrix outputs(4, 1), noise(2, 1), actions, log_prob;
  outputs << 0.3, -1.2, 0.4, -2.0;  // means, raw log stds
  noise << 0.7, -1.5;
  head.sample(outputs, noise, actions, log_prob);
  double expected = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double log_sd = -5.0 + 3.5 * (std::tanh(outputs(2 + i, 0)) + 1.0);
    const double u = outputs(i, 0) + std::exp(log_sd) * noise(i, 0);
    EXPECT_DOUBLE_EQ(actions(i, 0), std::tanh(u));
    expected += -0.5 * noise(i, 0) * noise(i, 0) - log_sd - 0.5 * std::log(2 * M_PI) -
                std::log(1.0 - std::tanh(u) * std::tanh(u));
  }
  EXPECT_NEAR(log_prob(0, 0), expected, 1e-12);
  // Far in the tail, where tanh(u)^2 rounds to 1, the density stays finite.
  outputs << 30.0, -30.0, 0.0, 0.0;
  head.sample(outputs, noise, actions, log_prob);
  EXPECT_TRUE(std::isfinite(log_prob(0, 0)));
}

// backward() against central differences of L = sum(c .* a) + sum(d .* log pi), noise fixed.
TEST(Sac, SquashedGaussianBackwardMatchesFiniteDifferences) {
  const Head head{-5.0, 2.0};
  udil::Rng rng(3);
  const Eigen::Index a = 3, b = 4;
  Matrix outputs(2 * a, b), noise(a, b), c(a, b), d(1, b);
  for (Eigen::Index i = 0; i < outputs.size(); ++i) outputs.data()[i] = rng.uniform(-1.5, 1.5);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise.data()[i] = rng.normal();
  for (Eigen::Index i = 0; i < c.size(); ++i) c.data()[i] = rng.uniform(-1, 1);
  for (Eigen::Index i = 0; i < d.size(); ++i) d.data()[i] = rng.uniform(-1, 1);
  const auto loss = [&](const Matrix& out) {
    Matrix act, lp;
    head.sample(out, noise, act, lp);
    return (c.array() * act.array()).sum() + (d.array() * lp.array()).sum();
  };
  Matrix actions, log_prob, grad;
  head.sample(outputs, noise, actions, log_prob);
  head.backward(outputs, noise, actions, c, d, grad);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < outputs.size(); ++i) {
    Matrix up = outputs, down = outputs;
    up.data()[i] += h;
    down.data()[i] -= h;
    EXPECT_NEAR(grad.data()[i], (loss(up) - loss(down)) / (2 * h), 1e-6) << "output entry " << i;
  }
}

TEST(Sac, ActionsAreBoundedAndExplorationIsSeeded) {
  udil::Rng rng(1);
  udil::Sac<float> agent(3, 2, small_config(), rng);
  const Eigen::Vector3d o(10, -10, 10);
  EXPECT_TRUE((agent.act(o).array().abs() <= 1.0).all());
  udil::Rng r1(5), r2(5);
  const Eigen::VectorXd e = agent.explore(o, r1);
  EXPECT_EQ(e, agent.explore(o, r2));
  EXPECT_TRUE((e.array().abs() <= 1.0).all());
  EXPECT_NE(e, agent.act(o));
  EXPECT_THROW(agent.act(Eigen::Vector2d::Zero()), udil::InvalidArgument);
  EXPECT_DOUBLE_EQ(agent.target_entropy(), -2.0);
  EXPECT_NEAR(agent.temperature(), 0.1, 1e-7);
}

// With discount 0 the critics regress the reward (the entropy term vanishes with the bootstrap).
TEST(Sac, CriticsFitTheRewardWhenDiscountIsZero) {
  udil::Rng rng(2);
  auto config = small_config();
  config.discount = 0.0;
  config.critic_learning_rate = 3e-3;
  udil::Sac<double> agent(2, 1, config, rng);
  const auto batch = random_batch(2, 1, 256, rng);
  const double first = agent.update(batch, rng).critic;
  double last = first;
  for (int i = 0; i < 1500; ++i) last = agent.update(batch, rng).critic;
  EXPECT_LT(last, 0.02 * first);
}

// The policy's mean moves to the action the critic prefers: reward -(a - 0.5)^2, discount 0, a
// small fixed temperature.
TEST(Sac, ActorClimbsTheCritic) {
  udil::Rng rng(3);
  auto config = small_config();
  config.discount = 0.0;
  config.actor_learning_rate = config.critic_learning_rate = 1e-3;
  config.initial_temperature = 1e-3;
  config.learn_temperature = false;
  udil::Sac<double> agent(1, 1, config, rng);
  udil::TransitionBatch<double> batch = random_batch(1, 1, 256, rng);
  batch.rewards = -(batch.actions.array() - 0.5).square().matrix();
  for (int i = 0; i < 3000; ++i) agent.update(batch, rng);
  for (double s : {-0.8, 0.0, 0.8}) EXPECT_NEAR(agent.act(Eigen::VectorXd::Constant(1, s))(0), 0.5, 0.1);
}

// The temperature falls while the policy's entropy is above the target and rises while below.
TEST(Sac, TemperatureFollowsTheEntropyTarget) {
  for (const double target : {-20.0, 5.0}) {
    udil::Rng rng(4);
    auto config = small_config();
    config.target_entropy = target;
    config.temperature_learning_rate = 1e-2;
    udil::Sac<double> agent(2, 2, config, rng);
    const auto batch = random_batch(2, 2, 64, rng);
    udil::SacLosses losses;
    for (int i = 0; i < 50; ++i) losses = agent.update(batch, rng);
    // A fresh policy's entropy is near that of N(0, 1) squashed: between the two targets.
    EXPECT_GT(losses.entropy, -20.0);
    EXPECT_LT(losses.entropy, 5.0);
    if (target < 0)
      EXPECT_LT(agent.temperature(), 0.1) << "target " << target;
    else
      EXPECT_GT(agent.temperature(), 0.1) << "target " << target;
  }
}

TEST(Sac, NonFiniteLossStopsWithoutTouchingParameters) {
  udil::Rng rng(5);
  udil::Sac<float> agent(2, 1, small_config(), rng);
  auto batch = random_batch<float>(2, 1, 8, rng);
  batch.rewards(0, 3) = std::numeric_limits<float>::quiet_NaN();
  const Eigen::VectorXf critic0 = agent.critic1().parameters();
  const Eigen::VectorXf actor0 = agent.actor().parameters();
  EXPECT_THROW(agent.update(batch, rng), udil::NumericalError);
  EXPECT_EQ(Eigen::VectorXf(agent.critic1().parameters()), critic0);
  EXPECT_EQ(Eigen::VectorXf(agent.actor().parameters()), actor0);
}

// A run_agent run of SAC interrupted after a checkpoint and continued from it ends with the
// uninterrupted run's networks, temperature and episode returns.
TEST(Sac, RunContinuedFromACheckpointEqualsTheUninterruptedRun) {
  const std::string path = (std::filesystem::temp_directory_path() / "udil_rl_sac_run.ckpt").string();
  struct Run {
    udil::Rng rng;
    udil::Sac<float> agent;
    udil::ReplayBuffer<float> buffer{2, 2, 1000};
    std::vector<std::pair<std::uint64_t, double>> episodes;
    udil::RunSchedule schedule{.checkpoint_interval = 200};
    udil::RunObserver observer;
    Run(const std::string& path, std::uint64_t seed) : rng(seed), agent(2, 2, small_config(), rng) {
      observer.on_episode = [this](std::uint64_t t, double r) { episodes.emplace_back(t, r); };
      observer.on_checkpoint = [this, path](std::uint64_t t) {
        udil::save_run_checkpoint(path, agent, buffer, rng, t);
      };
    }
  };
  udil::toy::PointMass env_a, env_b;
  Run whole(path, 11);
  udil::run_agent(env_a, whole.agent, whole.buffer, 450, whole.rng, whole.schedule, whole.observer);
  Run first(path, 11);
  udil::run_agent(env_b, first.agent, first.buffer, 300, first.rng, first.schedule, first.observer);
  Run resumed(path, 99);
  const std::uint64_t done =
      udil::load_run_checkpoint(path, resumed.agent, resumed.buffer, resumed.rng).env_steps;
  ASSERT_EQ(done, 210u);
  udil::run_agent(env_b, resumed.agent, resumed.buffer, 450 - done, resumed.rng, resumed.schedule,
                  resumed.observer, done);
  const std::vector<std::pair<std::uint64_t, double>> after(whole.episodes.begin() + 14, whole.episodes.end());
  EXPECT_EQ(resumed.episodes, after);
  EXPECT_EQ(Eigen::VectorXf(resumed.agent.actor().parameters()), Eigen::VectorXf(whole.agent.actor().parameters()));
  EXPECT_EQ(Eigen::VectorXf(resumed.agent.critic2().parameters()),
            Eigen::VectorXf(whole.agent.critic2().parameters()));
  EXPECT_EQ(resumed.agent.temperature(), whole.agent.temperature());
  EXPECT_EQ(resumed.agent.update_count(), whole.agent.update_count());
  std::filesystem::remove(path);
}

}  // namespace
