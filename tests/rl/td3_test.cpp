#include <gtest/gtest.h>

#include <toy/point_mass.hpp>
#include <udil/rl/td3.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

udil::Td3Config small_config() {
  udil::Td3Config c;
  c.actor_hidden = {16, 16};
  c.critic_hidden = {16, 16};
  c.batch_size = 32;
  return c;
}

template <class Scalar = double>
udil::TransitionBatch<Scalar> random_batch(Eigen::Index o, Eigen::Index a, Eigen::Index b,
                                           udil::Rng& rng) {
  udil::TransitionBatch<Scalar> batch;
  using M = typename udil::TransitionBatch<Scalar>::Matrix;
  const auto fill = [&](M& m, Eigen::Index rows, double lo, double hi) {
    m.resize(rows, b);
    for (Eigen::Index i = 0; i < m.size(); ++i)
      m.data()[i] = static_cast<Scalar>(rng.uniform(lo, hi));
  };
  fill(batch.observations, o, -1, 1);
  fill(batch.actions, a, -1, 1);
  fill(batch.next_observations, o, -1, 1);
  batch.rewards = batch.observations.row(0) - batch.actions.row(0).cwiseAbs2();
  batch.not_terminal = M::Ones(1, b);
  return batch;
}

TEST(Td3, ConfigValidationNamesTheField) {
  udil::Td3Config c;
  c.tau = 0;
  try {
    c.validate();
    FAIL();
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("Td3Config::tau"), std::string::npos);
  }
  udil::Rng rng;
  EXPECT_THROW(udil::Td3<float>(3, 1, c, rng), udil::InvalidArgument);
}

TEST(Td3, ActionsAreBoundedAndExplorationIsSeeded) {
  udil::Rng rng(1);
  udil::Td3<float> agent(3, 2, small_config(), rng);
  const Eigen::Vector3d o(10, -10, 10);
  const auto a = agent.act(o);
  EXPECT_TRUE((a.array().abs() <= 1.0).all());
  udil::Rng r1(5), r2(5);
  EXPECT_EQ(agent.explore(o, r1), agent.explore(o, r2));
  EXPECT_NE(agent.explore(o, r1), a);
  EXPECT_THROW(agent.act(Eigen::Vector2d::Zero()), udil::InvalidArgument);
}

// With discount 0 the critics regress the reward; both losses fall far below their start.
TEST(Td3, CriticsFitTheRewardWhenDiscountIsZero) {
  udil::Rng rng(2);
  auto config = small_config();
  config.discount = 0.0;
  config.critic_learning_rate = 3e-3;
  udil::Td3<double> agent(2, 1, config, rng);
  const auto batch = random_batch(2, 1, 256, rng);
  const double first = agent.update(batch, rng).critic;
  double last = first;
  for (int i = 0; i < 1500; ++i) last = agent.update(batch, rng).critic;
  EXPECT_LT(last, 0.02 * first);
}

// The actor moves toward the action the critic prefers: with reward -(a - 0.5)^2 and discount 0,
// the policy's action approaches 0.5 everywhere.
TEST(Td3, ActorClimbsTheCritic) {
  udil::Rng rng(3);
  auto config = small_config();
  config.discount = 0.0;
  udil::Td3<double> agent(1, 1, config, rng);
  udil::TransitionBatch<double> batch = random_batch(1, 1, 256, rng);
  batch.rewards = -(batch.actions.array() - 0.5).square().matrix();
  for (int i = 0; i < 3000; ++i) agent.update(batch, rng);
  for (double s : {-0.8, 0.0, 0.8})
    EXPECT_NEAR(agent.act(Eigen::VectorXd::Constant(1, s))(0), 0.5, 0.1);
}

TEST(Td3, DelayedActorAndSoftTargets) {
  udil::Rng rng(4);
  auto config = small_config();
  config.policy_delay = 3;
  udil::Td3<double> agent(2, 1, config, rng);
  const auto batch = random_batch(2, 1, 32, rng);
  const Eigen::VectorXd actor0 = agent.actor().parameters();
  EXPECT_FALSE(agent.update(batch, rng).actor_updated);
  EXPECT_FALSE(agent.update(batch, rng).actor_updated);
  EXPECT_EQ(Eigen::VectorXd(agent.actor().parameters()), actor0);
  const auto losses = agent.update(batch, rng);
  EXPECT_TRUE(losses.actor_updated);
  EXPECT_TRUE(std::isfinite(losses.actor));
  EXPECT_NE(Eigen::VectorXd(agent.actor().parameters()), actor0);
  EXPECT_EQ(agent.update_count(), 3u);
}

TEST(Td3, RejectsABatchOfOtherShapesNamingTheAgent) {
  udil::Rng rng(5);
  udil::Td3<float> agent(2, 1, small_config(), rng);
  auto wide = random_batch<float>(3, 1, 8, rng);
  auto ragged = random_batch<float>(2, 1, 8, rng);
  ragged.rewards.resize(1, 7);
  for (const auto* batch : {&wide, &ragged}) {
    try {
      agent.update(*batch, rng);
      ADD_FAILURE() << "a mismatched batch was accepted";
    } catch (const udil::InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("Td3::update: batch shapes"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(agent.update_count(), 0u);
}

TEST(Td3, NonFiniteLossStopsWithoutTouchingParameters) {
  udil::Rng rng(5);
  udil::Td3<float> agent(2, 1, small_config(), rng);
  auto batch = random_batch<float>(2, 1, 8, rng);
  batch.rewards(0, 3) = std::numeric_limits<float>::infinity();
  const Eigen::VectorXf critic0 = agent.critic1().parameters();
  EXPECT_THROW(agent.update(batch, rng), udil::NumericalError);
  EXPECT_EQ(Eigen::VectorXf(agent.critic1().parameters()), critic0);
}

TEST(Td3, SameSeedSameAgentAndCheckpointResumesExactly) {
  const auto run = [](udil::Td3<float>& agent, udil::Rng& rng, int updates) {
    for (int i = 0; i < updates; ++i) agent.update(random_batch<float>(3, 2, 16, rng), rng);
  };
  udil::Rng init_a(6), init_b(6), init_c(99);
  udil::Td3<float> a(3, 2, small_config(), init_a), b(3, 2, small_config(), init_b);
  udil::Rng ra(7), rb(7);
  run(a, ra, 7);
  run(b, rb, 7);
  EXPECT_EQ(Eigen::VectorXf(a.actor().parameters()), Eigen::VectorXf(b.actor().parameters()));
  // Save a after 7 updates, restore into an agent initialised differently, continue both.
  udil::Checkpoint c;
  a.save(c, "td3/");
  c.put_rng("rng", ra);
  udil::Td3<float> resumed(3, 2, small_config(), init_c);
  EXPECT_NE(Eigen::VectorXf(resumed.actor().parameters()), Eigen::VectorXf(a.actor().parameters()));
  const auto restored = udil::Checkpoint::parse(c.serialise(), "mem");
  resumed.load(restored, "td3/");
  udil::Rng rr;
  restored.get_rng("rng", rr);
  run(a, ra, 5);
  run(resumed, rr, 5);
  EXPECT_EQ(Eigen::VectorXf(a.actor().parameters()), Eigen::VectorXf(resumed.actor().parameters()));
  EXPECT_EQ(Eigen::VectorXf(a.critic2().parameters()),
            Eigen::VectorXf(resumed.critic2().parameters()));
  EXPECT_EQ(a.update_count(), resumed.update_count());
}

// A run_agent run interrupted after a checkpoint and continued from it takes the uninterrupted
// run's steps: the same episode returns after the checkpoint, the same final networks.
TEST(Td3, RunContinuedFromACheckpointEqualsTheUninterruptedRun) {
  udil::Td3Config config = small_config();
  config.random_steps = 100;
  const std::string path =
      (std::filesystem::temp_directory_path() / "udil_rl_td3_run.ckpt").string();
  struct Run {
    udil::Rng rng;
    udil::Td3<float> agent;
    udil::ReplayBuffer<float> buffer{2, 2, 1000};
    std::vector<std::pair<std::uint64_t, double>> episodes;
    std::vector<std::uint64_t> checkpoints;
    udil::RunSchedule schedule{.checkpoint_interval = 200};
    udil::RunObserver observer;
    Run(const udil::Td3Config& c, const std::string& path, std::uint64_t seed)
        : rng(seed), agent(2, 2, c, rng) {
      observer.on_episode = [this](std::uint64_t t, double r) { episodes.emplace_back(t, r); };
      observer.on_checkpoint = [this, path](std::uint64_t t) {
        checkpoints.push_back(t);
        udil::save_run_checkpoint(path, agent, buffer, rng, t);
      };
    }
  };
  udil::toy::PointMass env_a, env_b;
  Run whole(config, path, 11);
  udil::run_agent(env_a, whole.agent, whole.buffer, 600, whole.rng, whole.schedule, whole.observer);
  // Point-mass episodes are 15 steps: the first episode ends after 200, 400 (not at 600, the end).
  EXPECT_EQ(whole.checkpoints, (std::vector<std::uint64_t>{210, 405}));

  Run first(config, path, 11);
  udil::run_agent(env_b, first.agent, first.buffer, 300, first.rng, first.schedule, first.observer);
  EXPECT_EQ(first.checkpoints, (std::vector<std::uint64_t>{210}));
  Run resumed(config, path, 99);  // another initialisation: everything must come from the file
  const std::uint64_t done =
      udil::load_run_checkpoint(path, resumed.agent, resumed.buffer, resumed.rng).env_steps;
  EXPECT_EQ(done, 210u);
  EXPECT_EQ(resumed.buffer.size(), 210);
  EXPECT_EQ(udil::run_agent(env_b, resumed.agent, resumed.buffer, 600 - done, resumed.rng,
                            resumed.schedule, resumed.observer, done),
            600u);
  EXPECT_EQ(resumed.checkpoints, (std::vector<std::uint64_t>{405}));
  const std::vector<std::pair<std::uint64_t, double>> after(whole.episodes.begin() + 14,
                                                            whole.episodes.end());
  ASSERT_EQ(whole.episodes[13].first, 210u);
  EXPECT_EQ(resumed.episodes, after);
  EXPECT_EQ(Eigen::VectorXf(resumed.agent.actor().parameters()),
            Eigen::VectorXf(whole.agent.actor().parameters()));
  EXPECT_EQ(Eigen::VectorXf(resumed.agent.critic1().parameters()),
            Eigen::VectorXf(whole.agent.critic1().parameters()));
  EXPECT_EQ(resumed.agent.update_count(), whole.agent.update_count());

  // Other settings are refused before any state is touched, or allowed and listed; another
  // architecture then still does not load.
  udil::Td3Config noisier = config;
  noisier.exploration_noise = 2 * config.exploration_noise;
  Run changed(noisier, path, 11);
  try {
    udil::load_run_checkpoint(path, changed.agent, changed.buffer, changed.rng);
    FAIL() << "a checkpoint of other settings was loaded";
  } catch (const udil::ChangedSettingsError& e) {
    ASSERT_EQ(e.changes().size(), 1u);
    EXPECT_EQ(e.changes()[0].rfind("exploration_noise: ", 0), 0u) << e.changes()[0];
  }
  EXPECT_EQ(changed.buffer.size(), 0);
  const udil::RunResume allowed = udil::load_run_checkpoint(
      path, changed.agent, changed.buffer, changed.rng, udil::ChangedSettings::allow);
  EXPECT_EQ(allowed.env_steps, resumed.checkpoints.back());  // the last run left it
  ASSERT_EQ(allowed.changed_settings.size(), 1u);
  EXPECT_EQ(allowed.changed_settings[0].rfind("exploration_noise: ", 0), 0u);
  udil::Td3Config wider = config;
  wider.actor_hidden = {32, 16};
  Run mismatched(wider, path, 11);
  EXPECT_THROW(udil::load_run_checkpoint(path, mismatched.agent, mismatched.buffer, mismatched.rng),
               udil::ChangedSettingsError);
  EXPECT_THROW(udil::load_run_checkpoint(path, mismatched.agent, mismatched.buffer, mismatched.rng,
                                         udil::ChangedSettings::allow),
               udil::FileError);
  std::filesystem::remove(path);
}

}  // namespace
