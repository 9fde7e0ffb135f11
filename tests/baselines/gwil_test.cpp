#include <gtest/gtest.h>

#include <toy/imitation_setup.hpp>
#include <toy/point_mass.hpp>
#include <udil/baselines/gwil.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

using udil::toy::PointMass;

udil::GwilConfig small_config() {
  udil::GwilConfig c;
  c.td3.actor_hidden = {64, 64};
  c.td3.critic_hidden = {64, 64};
  c.td3.random_steps = 600;
  c.td3.buffer_capacity = 20'000;
  c.reward_scale = 16.0;  // 16 learner points: rewards of order one
  c.evaluation_interval = 1500;
  c.evaluation_episodes = 20;
  return c;
}

// The scripted expert's point-mass states (16 x 2, rows = time).
Eigen::MatrixXd expert() { return udil::toy::expert_trajectories(1).front(); }

// Mean GW loss against the expert of `episodes` point-mass episodes of `policy`.
template <class Learner, class Policy>
double mean_gw_loss(const Learner& learner, Policy policy, int episodes) {
  PointMass env;
  double sum = 0.0;
  for (int e = 0; e < episodes; ++e) {
    Eigen::MatrixXd states(16, 2);
    PointMass::Observation o = env.reset(2000 + static_cast<std::uint64_t>(e));
    states.row(0) = o.transpose();
    for (Eigen::Index t = 1; t < 16; ++t) {
      o = env.step(policy(o)).observation;
      states.row(t) = o.transpose();
    }
    udil::GromovWassersteinResult r;
    learner.point_rewards(states, &r);
    sum += r.loss;
  }
  return sum / episodes;
}

TEST(Gwil, RewardsSeeOnlyTheShapeOfTheTrajectory) {
  const udil::GwilLearner<PointMass> learner(PointMass{}, expert(), small_config(), 0);
  const Eigen::MatrixXd e = expert();
  udil::GromovWassersteinResult itself, reversed, zigzagged;
  const Eigen::VectorXd r = learner.point_rewards(e, &itself);
  ASSERT_EQ(r.size(), 16);
  EXPECT_TRUE(r.allFinite());
  EXPECT_LE(r.maxCoeff(), 0.0);
  EXPECT_NEAR(r.sum(), -16.0 * itself.loss, 1e-12);  // reward_scale 16
  // The same path backwards in time, mirrored and scaled: the same loss (GWIL's Remark 1).
  const Eigen::MatrixXd mirrored = -3.0 * e.colwise().reverse();
  learner.point_rewards(mirrored, &reversed);
  EXPECT_NEAR(reversed.loss, itself.loss, 1e-9);
  // A zigzag (the expert goes zigzag): a different shape, a larger loss.
  Eigen::MatrixXd zigzag(16, 2);
  for (Eigen::Index t = 0; t < 16; ++t)
    zigzag.row(t) << 0.05 * static_cast<double>(t), t % 2 == 0 ? 0.0 : 0.2;
  learner.point_rewards(zigzag, &zigzagged);
  EXPECT_GT(zigzagged.loss, 3.0 * itself.loss);
}

TEST(Gwil, StoresEachEpisodeWithItsRewards) {
  for (const auto points : {udil::GwilPoints::states, udil::GwilPoints::states_and_actions}) {
    udil::GwilConfig c = small_config();
    c.points = points;
    udil::GwilLearner<PointMass> learner(PointMass{}, expert(), c, 1);
    learner.train(15);
    EXPECT_EQ(learner.env_steps(), 15u);
    EXPECT_EQ(learner.buffer().size(), 15);
    ASSERT_EQ(learner.last_episode_rewards().size(), 15);
    EXPECT_TRUE(learner.last_episode_rewards().allFinite());
    EXPECT_LE(learner.last_episode_rewards().maxCoeff(), 0.0);
    EXPECT_LT(learner.last_episode_rewards().minCoeff(), 0.0);
    // The buffer holds exactly these rewards.
    udil::Rng rng(2);
    udil::TransitionBatch<float> batch;
    learner.buffer().sample(200, rng, batch);
    for (Eigen::Index j = 0; j < batch.rewards.cols(); ++j)
      EXPECT_TRUE(
          (learner.last_episode_rewards().cast<float>().array() == batch.rewards(0, j)).any())
          << batch.rewards(0, j);
    learner.train(15);
    EXPECT_EQ(learner.buffer().size(), 30);
  }
}

TEST(Gwil, SameSeedSameRun) {
  udil::GwilConfig c = small_config();
  c.td3.random_steps = 150;
  c.evaluation_interval = 300;
  c.evaluation_episodes = 3;
  udil::GwilLearner<PointMass> a(PointMass{}, expert(), c, 5), b(PointMass{}, expert(), c, 5),
      other(PointMass{}, expert(), c, 6);
  a.train(600);
  b.train(600);
  other.train(600);
  ASSERT_EQ(a.learning_curve().size(), 2u);
  EXPECT_EQ(a.learning_curve(), b.learning_curve());
  EXPECT_EQ(a.last_episode_rewards(), b.last_episode_rewards());
  EXPECT_EQ(a.td3().actor().parameters(), b.td3().actor().parameters());
  EXPECT_NE(a.td3().actor().parameters(), other.td3().actor().parameters());
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("udil_baselines_gwil_" + name)).string();
}

std::vector<double> fields(const udil::GwilStatistics& s) {
  return {s.gw_loss, s.solver_iterations, s.converged_fraction, s.critic_loss};
}

// A small, fast learner for the resume tests.
udil::GwilConfig resume_config() {
  udil::GwilConfig c = small_config();
  c.td3.actor_hidden = {16, 16};
  c.td3.critic_hidden = {16, 16};
  c.td3.random_steps = 150;
  c.evaluation_interval = 300;
  c.evaluation_episodes = 3;
  return c;
}

// Stopped between evaluations, saved, restored into a learner of another seed and continued: the
// uninterrupted run's curve, statistics (their means span the checkpoint), rewards and networks.
TEST(Gwil, ResumeEqualsUninterrupted) {
  const udil::GwilConfig c = resume_config();
  udil::GwilLearner<PointMass> a(PointMass{}, expert(), c, 5), b(PointMass{}, expert(), c, 5);
  a.train(900);
  b.train(450);  // evaluated at 300; 450 is an episode end between evaluations
  const std::string path = temp_path("resume.ckpt");
  b.save_checkpoint(path);
  udil::GwilLearner<PointMass> resumed(PointMass{}, expert(), c, 123);
  resumed.load_checkpoint(path);
  EXPECT_EQ(resumed.env_steps(), 450u);
  EXPECT_EQ(resumed.learning_curve(), b.learning_curve());
  EXPECT_EQ(fields(resumed.statistics()), fields(b.statistics()));
  EXPECT_EQ(resumed.last_episode_rewards(), b.last_episode_rewards());
  resumed.train(450);
  ASSERT_EQ(a.learning_curve().size(), 3u);
  EXPECT_EQ(resumed.learning_curve(), a.learning_curve());
  EXPECT_EQ(fields(resumed.statistics()), fields(a.statistics()));
  EXPECT_EQ(resumed.last_episode_rewards(), a.last_episode_rewards());
  EXPECT_EQ(Eigen::VectorXf(resumed.td3().actor().parameters()),
            Eigen::VectorXf(a.td3().actor().parameters()));
  EXPECT_EQ(Eigen::VectorXf(resumed.td3().critic2().parameters()),
            Eigen::VectorXf(a.td3().critic2().parameters()));
  std::filesystem::remove(path);
}

// The periodic checkpoints land at the first episode end after each interval, and a run
// continued from the last one ends where the uninterrupted run does.
TEST(Gwil, PeriodicCheckpointsResumeTheRun) {
  udil::GwilConfig c = resume_config();
  c.checkpoint_interval = 200;
  const std::string path = temp_path("periodic.ckpt");
  udil::GwilLearner<PointMass> whole(PointMass{}, expert(), c, 8), part(PointMass{}, expert(), c, 8);
  whole.train(600);
  std::vector<std::uint64_t> saved;
  part.train(500, {.on_checkpoint = [&](std::uint64_t t) {
               saved.push_back(t);
               part.save_checkpoint(path);
             }});
  EXPECT_EQ(saved, (std::vector<std::uint64_t>{210, 405}));  // 15-step episodes
  udil::GwilLearner<PointMass> resumed(PointMass{}, expert(), c, 8);
  resumed.load_checkpoint(path);
  EXPECT_EQ(resumed.env_steps(), 405u);
  resumed.train(600 - 405);
  EXPECT_EQ(resumed.env_steps(), whole.env_steps());
  EXPECT_EQ(resumed.learning_curve(), whole.learning_curve());
  EXPECT_EQ(Eigen::VectorXf(resumed.td3().actor().parameters()),
            Eigen::VectorXf(whole.td3().actor().parameters()));
  std::filesystem::remove(path);
}

TEST(Gwil, BadCheckpointsAndSettingsAreRejected) {
  udil::GwilConfig c = small_config();
  c.evaluation_episodes = 0;
  EXPECT_THROW(udil::GwilLearner<PointMass>(PointMass{}, expert(), c, 0), udil::InvalidArgument);
  udil::GwilLearner<PointMass> learner(PointMass{}, expert(), small_config(), 0);
  EXPECT_THROW(learner.load_checkpoint(temp_path("missing.ckpt")), udil::FileError);
  const std::string path = temp_path("damaged.ckpt");
  learner.save_checkpoint(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(40);
    const char byte = static_cast<char>(f.get());
    f.seekp(40);
    f.put(static_cast<char>(byte ^ 0x5a));
  }
  EXPECT_THROW(learner.load_checkpoint(path), udil::FileError);
  // Another architecture: refused as a changed setting; allowed, the networks' shapes do not match.
  udil::GwilConfig wider = small_config();
  wider.td3.actor_hidden = {32, 64};
  udil::GwilLearner<PointMass>(PointMass{}, expert(), small_config(), 0).save_checkpoint(path);
  udil::GwilLearner<PointMass> other(PointMass{}, expert(), wider, 0);
  EXPECT_THROW(other.load_checkpoint(path), udil::ChangedSettingsError);
  EXPECT_THROW(other.load_checkpoint(path, udil::ChangedSettings::allow), udil::FileError);
  // Another reward scale: refused, or allowed and listed.
  udil::GwilConfig scaled = small_config();
  scaled.reward_scale = 2 * small_config().reward_scale;
  udil::GwilLearner<PointMass> rescaled(PointMass{}, expert(), scaled, 0);
  EXPECT_THROW(rescaled.load_checkpoint(path), udil::ChangedSettingsError);
  const auto changes = rescaled.load_checkpoint(path, udil::ChangedSettings::allow);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].rfind("reward_scale: ", 0), 0u) << changes[0];
  std::filesystem::remove(path);
}

// End to end: GWIL makes the learner's trajectories match the expert's shape (GW loss well below
// the random policy's). It does not make the point mass reach the goal: a path of the same shape
// away from the goal is as good to GW (seen in every seed tried; see docs/baselines.md).
TEST(Gwil, LearnsTheExpertsShape) {
  udil::GwilLearner<PointMass> learner(PointMass{}, expert(), small_config(), 0);
  udil::Rng rng(9);
  const double random_loss = mean_gw_loss(
      learner,
      [&](const PointMass::Observation&) {
        return PointMass::Action(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
      },
      20);
  learner.train(6000);
  const double learned_loss = mean_gw_loss(
      learner, [&](const PointMass::Observation& o) { return learner.act(o); }, 20);
  RecordProperty("random_gw_loss", std::to_string(random_loss));
  RecordProperty("learned_gw_loss", std::to_string(learned_loss));
  EXPECT_LT(learned_loss, 0.5 * random_loss);
}

TEST(Gwil, RejectsBadInput) {
  using udil::InvalidArgument;
  EXPECT_THROW(
      udil::GwilLearner<PointMass>(PointMass{}, Eigen::MatrixXd::Zero(1, 2), small_config(), 0),
      InvalidArgument);
  Eigen::MatrixXd bad = expert();
  bad(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(udil::GwilLearner<PointMass>(PointMass{}, bad, small_config(), 0), InvalidArgument);
  udil::GwilConfig c = small_config();
  c.reward_scale = 0.0;
  EXPECT_THROW(udil::GwilLearner<PointMass>(PointMass{}, expert(), c, 0), InvalidArgument);
  c = small_config();
  c.gw.epsilon = 0.0;
  EXPECT_THROW(udil::GwilLearner<PointMass>(PointMass{}, expert(), c, 0), InvalidArgument);
  const udil::GwilLearner<PointMass> learner(PointMass{}, expert(), small_config(), 0);
  EXPECT_THROW(learner.point_rewards(Eigen::MatrixXd(0, 2)), InvalidArgument);
}

}  // namespace
