#include <gtest/gtest.h>

#include <toy/imitation_setup.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <string>

namespace {

using Learner = udil::DacLearner<udil::toy::PointMass>;

udil::DacConfig tiny_config() {
  auto c = udil::toy::small_dac_config();
  c.td3.actor_hidden = {16, 16};
  c.td3.critic_hidden = {16, 16};
  c.td3.random_steps = 150;
  c.discriminator.hidden = {16, 16};
  c.discriminator.gradient_penalty = 10.0;  // determinism and resume cover its random interpolates
  // DAC's D on [z; z'] without the time, whose layout the tests below read; the toys' price on
  // g's output correlation stays, so determinism and resume cover it.
  c.discriminator.features = udil::TransitionFeatures::stacked;
  c.discriminator.standardize_inputs = false;
  c.time_in_embedding = false;
  c.evaluation_interval = 150;
  c.evaluation_episodes = 3;
  return c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("udil_rl_dac_" + name)).string();
}

using Demonstrations = decltype(udil::toy::expert_trajectories(1));

// A learner with settings `c` and another seed, restored from `from`'s checkpoint: trained on, it
// must repeat what `from` does.
std::unique_ptr<Learner> restored(const Learner& from, const Demonstrations& demos,
                                  const udil::DacConfig& c) {
  const auto path = temp_path("restored.ckpt");
  from.save_checkpoint(path);
  auto learner = std::make_unique<Learner>(udil::toy::PointMass{}, demos, c, 123);
  learner->load_checkpoint(path);
  std::filesystem::remove(path);
  return learner;
}

TEST(DacLearner, ExpertTransitionsAreSubsampledAndStacked) {
  auto c = tiny_config();
  c.expert_subsampling = 4;
  const auto demos = udil::toy::expert_trajectories(3);  // 15 transitions each
  Learner learner(udil::toy::PointMass{}, demos, c, 0);
  const auto& x = learner.expert_inputs();
  ASSERT_EQ(x.rows(), 4);
  // Each trajectory keeps every 4th transition from an offset in [0, 4): 3 or 4 of its 15.
  EXPECT_GE(x.cols(), 9);
  EXPECT_LE(x.cols(), 12);
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    bool found = false;  // every column is a real consecutive pair (z_t, z_t+1) of some trajectory
    for (const auto& t : demos)
      for (Eigen::Index r = 0; r + 1 < t.rows(); ++r)
        found = found || ((t.row(r).transpose().cast<float>() - x.col(j).head(2)).norm() == 0 &&
                          (t.row(r + 1).transpose().cast<float>() - x.col(j).tail(2)).norm() == 0);
    EXPECT_TRUE(found) << "column " << j;
  }
  c.discriminator.transitions = false;
  EXPECT_EQ(Learner(udil::toy::PointMass{}, demos, c, 0).expert_inputs().rows(), 2);
}

TEST(DacLearner, RejectsBadExpertDataAndSettings) {
  auto c = tiny_config();
  EXPECT_THROW(Learner(udil::toy::PointMass{}, {}, c, 0), udil::InvalidArgument);
  EXPECT_THROW(Learner(udil::toy::PointMass{}, {Eigen::MatrixXd::Zero(1, 2)}, c, 0),
               udil::InvalidArgument);
  auto demos = udil::toy::expert_trajectories(2);
  demos[1](3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 0), udil::InvalidArgument);
  c.encoder_every = 0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), c, 0),
               udil::InvalidArgument);
  c = tiny_config();
  c.encoder_decorrelation = -1.0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), c, 0),
               udil::InvalidArgument);
  c = tiny_config();
  c.encoder_fits_change_only = true;  // D's stacked features have no change path
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), c, 0),
               udil::InvalidArgument);
  // An encoder whose sizes do not fit the learner state.
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), tiny_config(), 0,
                       Learner::Encoder::selection(3, {0, 1})),
               udil::InvalidArgument);
}

TEST(DacLearner, RewardsFollowTheDiscriminatorLogit) {
  auto c = tiny_config();
  Learner airl(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), c, 0);
  c.reward = udil::RewardForm::gail;
  Learner gail(udil::toy::PointMass{}, udil::toy::expert_trajectories(2), c, 0);
  Eigen::MatrixXf s = Eigen::MatrixXf::Random(2, 5), s2 = Eigen::MatrixXf::Random(2, 5);
  udil::TransitionBatch<float> batch;
  batch.observations = s;
  batch.next_observations = s2;
  Eigen::MatrixXf ra, rg, logits, x;
  airl.rewards(batch, ra);
  gail.rewards(batch, rg);
  // Same seed: same D and g; airl = logit, gail = -log(1 - sigmoid(logit) + 1e-8).
  Eigen::MatrixXf z, z2;
  airl.encoder().forward(s, z);
  airl.encoder().forward(s2, z2);
  udil::stack_transitions(z, z2, x);
  airl.discriminator().logits(x, logits);
  for (int j = 0; j < 5; ++j) {
    EXPECT_FLOAT_EQ(ra(0, j), logits(0, j));
    EXPECT_NEAR(rg(0, j), -std::log(1.0 - 1.0 / (1.0 + std::exp(-logits(0, j))) + 1e-8), 1e-5);
  }
}

TEST(DacLearner, AFixedEmbeddingSizeGivesAFixedEncoderAndRejectsOtherWidths) {
  const auto demos = udil::toy::expert_trajectories(3);
  ASSERT_EQ(demos.front().cols(), 2);
  using Fixed = udil::DacLearner<udil::toy::PointMass, 2>;
  static_assert(Fixed::Encoder::output_size == 2);
  Fixed learner(udil::toy::PointMass{}, demos, tiny_config(), 7);
  learner.train(300);
  ASSERT_EQ(learner.learning_curve().size(), 2u);
  EXPECT_TRUE(std::isfinite(learner.learning_curve().back().mean));
  try {
    udil::DacLearner<udil::toy::PointMass, 3>(udil::toy::PointMass{}, demos, tiny_config(), 7);
    ADD_FAILURE() << "a 2-dimensional expert embedding was accepted by DacLearner<Env, 3>";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 dimensions"), std::string::npos) << e.what();
  }
}

TEST(DacLearner, SameSeedSameCurveAndResumeEqualsUninterrupted) {
  const auto demos = udil::toy::expert_trajectories(5);
  for (auto schedule : {udil::UpdateSchedule::per_episode, udil::UpdateSchedule::per_step}) {
    auto c = tiny_config();
    c.schedule = schedule;
    Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
    a.train(600);
    b.train(300);
    const auto path = temp_path("resume.ckpt");
    b.save_checkpoint(path);
    Learner resumed(udil::toy::PointMass{}, demos, c,
                    123);  // another seed: everything must come from the file
    resumed.load_checkpoint(path);
    resumed.train(300);
    ASSERT_EQ(a.learning_curve().size(), 4u);
    EXPECT_EQ(a.learning_curve(), resumed.learning_curve());
    EXPECT_EQ(Eigen::VectorXf(a.td3().actor().parameters()),
              Eigen::VectorXf(resumed.td3().actor().parameters()));
    EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()),
              Eigen::VectorXf(resumed.encoder().parameters()));
    EXPECT_EQ(Eigen::VectorXf(a.discriminator().network().parameters()),
              Eigen::VectorXf(resumed.discriminator().network().parameters()));
    // And the encoder did learn (it is not frozen by default).
    Learner fresh(udil::toy::PointMass{}, demos, c, 7);
    EXPECT_NE(Eigen::VectorXf(a.encoder().parameters()),
              Eigen::VectorXf(fresh.encoder().parameters()));
    std::filesystem::remove(path);
  }
}

TEST(DacLearner, TimeInEmbeddingGivesDEachTransitionsTimeAndResumes) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.time_in_embedding = true;
  Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  // Expert columns are [z_t; t / T; z_t+1; (t + 1) / T], z_t the demonstration's row t.
  Eigen::Index longest = 0;
  for (const auto& t : demos) longest = std::max(longest, t.rows() - 1);
  const auto& x = a.expert_inputs();
  ASSERT_EQ(x.rows(), 6);
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    EXPECT_NEAR(x(5, j) - x(2, j), 1.0 / static_cast<double>(longest), 1e-6);
    const auto row = static_cast<Eigen::Index>(std::lround(x(2, j) * static_cast<double>(longest)));
    bool found = false;
    for (const auto& t : demos)
      found = found || (row + 1 < t.rows() && (t.row(row).transpose().cast<float>() - x.col(j).head(2)).norm() == 0);
    EXPECT_TRUE(found) << "column " << j;
  }
  EXPECT_EQ(a.discriminator().embedding_dim(), 3);
  udil::TransitionBatch<float> timeless_batch;  // no contexts: the times are missing
  timeless_batch.observations = timeless_batch.next_observations = Eigen::MatrixXf::Random(2, 5);
  Eigen::MatrixXf out;
  EXPECT_THROW(a.rewards(timeless_batch, out), udil::InvalidArgument);
  timeless_batch.contexts = Eigen::MatrixXf::Constant(1, 5, 0.5f);
  a.rewards(timeless_batch, out);
  EXPECT_EQ(out.cols(), 5);
  a.train(600);
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(a.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()), Eigen::VectorXf(resumed->encoder().parameters()));
  // D's time makes another run than without it.
  c.time_in_embedding = false;
  Learner timeless(udil::toy::PointMass{}, demos, c, 7);
  timeless.train(600);
  EXPECT_NE(Eigen::VectorXf(a.encoder().parameters()), Eigen::VectorXf(timeless.encoder().parameters()));
}

// The learner's time is t / learner_horizon: the demonstrations' length changes nothing, another
// length makes another run.
TEST(DacLearner, LearnerHorizonScalesTheLearnersTime) {
  const auto demos = udil::toy::expert_trajectories(5);  // 15 transitions each, as the episodes
  auto c = tiny_config();
  c.time_in_embedding = true;
  Learner by_demonstrations(udil::toy::PointMass{}, demos, c, 7);
  c.learner_horizon = 15;
  Learner same(udil::toy::PointMass{}, demos, c, 7);
  c.learner_horizon = 30;
  Learner longer(udil::toy::PointMass{}, demos, c, 7);
  by_demonstrations.train(600);
  same.train(600);
  longer.train(600);
  EXPECT_EQ(by_demonstrations.learning_curve(), same.learning_curve());
  EXPECT_EQ(Eigen::VectorXf(by_demonstrations.encoder().parameters()),
            Eigen::VectorXf(same.encoder().parameters()));
  EXPECT_NE(Eigen::VectorXf(by_demonstrations.encoder().parameters()),
            Eigen::VectorXf(longer.encoder().parameters()));
}

// A learner with twice the demonstrations' horizon moves half as far per step: D sees its
// transition (s, s') as the demonstrations' length would see (s, s + 2 (s' - s)).
TEST(DacLearner, LearnerHorizonComparesTransitionsOverOneExpertStep) {
  const auto demos = udil::toy::expert_trajectories(5);  // 15 transitions each
  auto c = tiny_config();
  c.time_in_embedding = true;
  c.discriminator.features = udil::TransitionFeatures::difference;
  Learner same(udil::toy::PointMass{}, demos, c, 7);
  c.learner_horizon = 30;
  Learner longer(udil::toy::PointMass{}, demos, c, 7);
  udil::TransitionBatch<float> batch, stretched;
  batch.observations = Eigen::MatrixXf::Random(2, 6);
  batch.next_observations = batch.observations + 0.1f * Eigen::MatrixXf::Random(2, 6);
  batch.contexts = Eigen::MatrixXf::Constant(1, 6, 0.25f);
  stretched = batch;
  stretched.next_observations = batch.observations + 2.0f * (batch.next_observations - batch.observations);
  Eigen::MatrixXf r_longer, r_same, r_unstretched;
  longer.rewards(batch, r_longer);
  same.rewards(stretched, r_same);
  same.rewards(batch, r_unstretched);
  EXPECT_LT((r_longer - r_same).cwiseAbs().maxCoeff(), 1e-4f);
  EXPECT_GT((r_longer - r_unstretched).cwiseAbs().maxCoeff(), 1e-3f);
  longer.train(600);  // g's step through the rescaled z' runs (and stays finite)
  EXPECT_TRUE(Eigen::VectorXf(longer.encoder().parameters()).allFinite());
}

// DAC's absorbing state: D's embedding gains an indicator (0 in every expert transition); a
// terminal transition's s' is the absorbing state, and its reward adds the value of staying there,
// gamma / (1 - gamma) times D's reward for the absorbing self-loop.
TEST(DacLearner, AbsorbingTerminalsGiveATerminalTransitionTheAbsorbingStatesValue) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.absorbing_terminals = true;
  Learner learner(udil::toy::PointMass{}, demos, c, 7);
  learner.train(300);  // D away from its initialisation
  ASSERT_EQ(learner.discriminator().embedding_dim(), 3);  // g's 2, then the indicator
  const auto& x = learner.expert_inputs();
  ASSERT_EQ(x.rows(), 6);
  EXPECT_EQ(x.row(2).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_EQ(x.row(5).cwiseAbs().maxCoeff(), 0.0f);

  udil::TransitionBatch<float> batch;
  batch.observations = Eigen::MatrixXf::Random(2, 3);
  batch.next_observations = Eigen::MatrixXf::Random(2, 3);
  batch.not_terminal = Eigen::MatrixXf::Ones(1, 3);
  batch.not_terminal(0, 1) = 0;
  Eigen::MatrixXf rewards;
  learner.rewards(batch, rewards);

  Eigen::MatrixXf z, z_next;
  learner.encoder().forward(batch.observations, z);
  learner.encoder().forward(batch.next_observations, z_next);
  Eigen::MatrixXf inputs = Eigen::MatrixXf::Zero(6, 4);  // the batch's, then the self-loop
  inputs.topRows(2).leftCols(3) = z;
  inputs.middleRows(3, 2).leftCols(3) = z_next;
  inputs.block(3, 1, 2, 1).setZero();  // the terminal transition ends absorbed
  inputs(5, 1) = 1;
  inputs(2, 3) = inputs(5, 3) = 1;
  Eigen::MatrixXf expected;
  learner.discriminator().rewards(inputs, c.reward, expected);
  const double gamma = c.td3.discount;
  EXPECT_NEAR(rewards(0, 0), expected(0, 0), 1e-5);
  EXPECT_NEAR(rewards(0, 2), expected(0, 2), 1e-5);
  EXPECT_NEAR(rewards(0, 1), expected(0, 1) + gamma / (1 - gamma) * expected(0, 3), 1e-3);

  batch.not_terminal.resize(0, 0);  // a batch that does not say where episodes ended
  EXPECT_THROW(learner.rewards(batch, rewards), udil::InvalidArgument);
  c.td3.discount = 1.0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
}

TEST(DacLearner, TimeInPolicyGivesThePolicyTheStepAndResumes) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.time_in_embedding = true;
  c.time_in_policy = true;
  Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  EXPECT_EQ(a.td3().observation_dim(), 3);  // the point mass's 2, then t / T
  EXPECT_EQ(a.discriminator().embedding_dim(), 3);  // g's 2, then t / T: D's time is its own flag
  const Eigen::Vector2d o(0.3, -0.2);
  EXPECT_THROW(a.act(o), udil::InvalidArgument);
  a.train(600);
  EXPECT_NE(a.act(o, 0), a.act(o, 40));  // the same state at another time
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(a.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(a.act(o, 40), resumed->act(o, 40));
  // Without it the policy is another.
  c.time_in_policy = false;
  Learner timeless(udil::toy::PointMass{}, demos, c, 7);
  timeless.train(600);
  EXPECT_EQ(timeless.td3().observation_dim(), 2);
  EXPECT_NE(a.learning_curve(), timeless.learning_curve());
}

TEST(DacLearner, EncoderStartStepsKeepsGAtItsInitialisationUntilThen) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.encoder_start_steps = 450;
  Learner a(udil::toy::PointMass{}, demos, c, 7);
  const Eigen::VectorXf initial = a.encoder().parameters();
  a.train(300);  // D and the policy have trained (random steps end at 150), g not
  EXPECT_GT(a.statistics().discriminator_loss, 0.0);
  EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()), initial);
  a.train(300);
  EXPECT_NE(Eigen::VectorXf(a.encoder().parameters()), initial);
}

TEST(DacLearner, StandardizedEncoderInputsComeFromTheWarmUpAndSurviveAResume) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.standardize_encoder_inputs = true;
  Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  EXPECT_FALSE(a.encoder().standardizes_inputs());
  a.train(600);
  ASSERT_TRUE(a.encoder().standardizes_inputs());
  // Set once from the warm-up's states: later states do not move it.
  b.train(300);
  EXPECT_EQ(Eigen::VectorXf(a.encoder().input_shift()), Eigen::VectorXf(b.encoder().input_shift()));
  const auto resumed = restored(b, demos, c);
  EXPECT_EQ(Eigen::VectorXf(resumed->encoder().input_inverse_scale()),
            Eigen::VectorXf(a.encoder().input_inverse_scale()));
  resumed->train(300);
  EXPECT_EQ(a.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()),
            Eigen::VectorXf(resumed->encoder().parameters()));
}

// Uncentred: the same scale, no shift.
TEST(DacLearner, UncenteredEncoderInputsKeepTheScaleAndDropTheShift) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.standardize_encoder_inputs = true;
  Learner centred(udil::toy::PointMass{}, demos, c, 7);
  c.center_encoder_inputs = false;
  Learner scaled(udil::toy::PointMass{}, demos, c, 7);
  centred.train(300);
  scaled.train(300);
  ASSERT_TRUE(scaled.encoder().standardizes_inputs());
  EXPECT_TRUE(scaled.encoder().input_shift().isZero());
  EXPECT_FALSE(centred.encoder().input_shift().isZero());
  EXPECT_EQ(Eigen::VectorXf(scaled.encoder().input_inverse_scale()),
            Eigen::VectorXf(centred.encoder().input_inverse_scale()));
}

// Recentred: the shift follows the buffer's mean, the scale stays the warm-up's, and a resume
// repeats the uninterrupted run.
TEST(DacLearner, RecenteredEncoderInputsFollowTheBuffersMeanAndResume) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.standardize_encoder_inputs = true;
  Learner warm_up(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_recentering_every = 1;
  Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  warm_up.train(600);
  a.train(600);
  EXPECT_EQ(Eigen::VectorXf(a.encoder().input_inverse_scale()),
            Eigen::VectorXf(warm_up.encoder().input_inverse_scale()));
  const Eigen::VectorXd mean =
      a.replay_buffer().observations().template cast<double>().rowwise().mean();
  // Recentred at the last D update, at most an episode's transitions before the end.
  EXPECT_LT((a.encoder().input_shift().template cast<double>() - mean).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_GT((a.encoder().input_shift() - warm_up.encoder().input_shift()).cwiseAbs().maxCoeff(),
            0.05F);
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(a.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(Eigen::VectorXf(a.encoder().input_shift()),
            Eigen::VectorXf(resumed->encoder().input_shift()));
  EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()),
            Eigen::VectorXf(resumed->encoder().parameters()));
  c.center_encoder_inputs = false;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
}

TEST(DacLearner, StepScaledEncoderInputsUseTheWarmUpsSteps) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.standardize_encoder_inputs = true;
  Learner by_value(udil::toy::PointMass{}, demos, c, 7);
  c.scale_encoder_inputs_by_step = true;
  Learner by_step(udil::toy::PointMass{}, demos, c, 7);
  by_value.train(300);
  by_step.train(300);
  ASSERT_TRUE(by_step.encoder().standardizes_inputs());
  // The point mass moves little per step compared with where it is: its steps' spread is smaller.
  EXPECT_TRUE((by_step.encoder().input_inverse_scale().array() >
               2.0f * by_value.encoder().input_inverse_scale().array()).all());
  EXPECT_EQ(Eigen::VectorXf(by_step.encoder().input_shift()),
            Eigen::VectorXf(by_value.encoder().input_shift()));
  c.standardize_encoder_inputs = false;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
}

TEST(DacLearner, EncoderFitsChangeOnlyTrainsGOnAnotherGradient) {
  const auto demos = udil::toy::expert_trajectories(5);
  const auto weights = [](Learner& l) { return Eigen::MatrixXf(l.encoder().weights()); };
  auto c = tiny_config();
  c.discriminator.features = udil::TransitionFeatures::difference;
  c.encoder_every = 1;
  Learner whole(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_fits_change_only = true;
  Learner change(udil::toy::PointMass{}, demos, c, 7);
  Learner again(udil::toy::PointMass{}, demos, c, 7);
  const Eigen::MatrixXf start = weights(change);
  whole.train(300);
  change.train(300);
  again.train(300);
  EXPECT_GT((weights(change) - start).norm(), 1e-3);
  EXPECT_GT((weights(change) - weights(whole)).norm(), 1e-4);
  EXPECT_EQ(weights(change), weights(again));
  // With the time beside z in D's embedding, g's path is still the change of its own outputs.
  c.time_in_embedding = true;
  Learner timed(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_fits_change_only = false;
  Learner timed_whole(udil::toy::PointMass{}, demos, c, 7);
  timed.train(300);
  timed_whole.train(300);
  EXPECT_GT((weights(timed) - start).norm(), 1e-3);
  EXPECT_GT((weights(timed) - weights(timed_whole)).norm(), 1e-4);
}

TEST(DacLearner, EncoderTimeWindowTrainsGAgainstADiscriminatorOfTheEpisodesStarts) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.time_in_embedding = true;
  c.encoder_every = 1;
  c.encoder_decorrelation = 0.0;  // g moves through D alone
  Learner all(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_time_window = 0.5;
  Learner half(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_time_window = 0.2;
  Learner early(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  const Eigen::MatrixXf start = early.encoder().weights();
  all.train(300);
  half.train(300);
  early.train(600);
  const auto weights = [](Learner& l) { return Eigen::MatrixXf(l.encoder().weights()); };
  EXPECT_GT((weights(early) - start).norm(), 1e-3);
  EXPECT_GT((weights(half) - weights(all)).norm(), 1e-4);
  // Resumed = uninterrupted: the checkpoint holds g's discriminator.
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(early.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(weights(early), weights(*resumed));
  for (const double bad : {0.0, -0.1, 1.5}) {
    c.encoder_time_window = bad;
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument) << bad;
  }
  c.encoder_time_window = 0.5;
  c.time_in_embedding = false;  // the window is read from D's time
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
}

// `x` holds, for every start s = 0..11 of each of the toy's five 15-step demonstrations, the pair
// with s + 4: [z_s; s / 15; z_s+4; (s + 4) / 15].
void expect_every_pair_four_apart(const Eigen::MatrixXf& x, const Demonstrations& demos) {
  ASSERT_EQ(x.rows(), 6);
  ASSERT_EQ(x.cols(), 5 * 12);
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const auto s = static_cast<Eigen::Index>(std::lround(15 * x(2, j)));
    EXPECT_NEAR(x(5, j), (s + 4) / 15.0, 1e-6) << "column " << j;
    bool found = false;
    for (const auto& t : demos)
      found = found || (t.row(s).transpose().cast<float>() == x.col(j).head(2) &&
                        t.row(s + 4).transpose().cast<float>() == x.col(j).segment(3, 2));
    EXPECT_TRUE(found) << "column " << j;
  }
}

TEST(DacLearner, EncoderStrideTrainsGOnPairsOfStatesThatManyStepsApart) {
  const auto demos = udil::toy::expert_trajectories(5);  // 15 transitions each
  auto c = tiny_config();
  c.time_in_embedding = true;
  c.encoder_every = 1;
  c.encoder_decorrelation = 0.0;  // g moves through D alone
  c.expert_subsampling = 1;
  Learner single(udil::toy::PointMass{}, demos, c, 7);
  c.encoder_stride = 4;
  Learner strided(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  expect_every_pair_four_apart(strided.encoder_expert_inputs(), demos);
  EXPECT_EQ(single.encoder_expert_inputs().size(), 0);
  const Eigen::MatrixXf start = strided.encoder().weights();
  single.train(300);
  strided.train(600);
  const auto weights = [](Learner& l) { return Eigen::MatrixXf(l.encoder().weights()); };
  EXPECT_GT((weights(strided) - start).norm(), 1e-3);
  EXPECT_GT((weights(strided) - weights(single)).norm(), 1e-4);
  // Resumed = uninterrupted: the checkpoint holds g's discriminator and the expert's pairs.
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(strided.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(weights(strided), weights(*resumed));
  // Learner episodes of 10 steps hold no pair 12 apart: g's D never gets a batch, g stays.
  auto short_episodes = c;
  short_episodes.max_episode_steps = 10;
  short_episodes.encoder_stride = 12;
  Learner none(udil::toy::PointMass{}, demos, short_episodes, 7);
  const Eigen::MatrixXf none_start = none.encoder().weights();
  none.train(300);
  EXPECT_EQ(weights(none), none_start);
  for (const std::int64_t bad : {0, -3, 16}) {  // 16: no demonstration is longer than the stride
    c.encoder_stride = bad;
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument) << bad;
  }
  c.encoder_stride = 4;
  c.learner_horizon = 15;  // the demonstrations' length: nothing rescaled
  EXPECT_NO_THROW(Learner(udil::toy::PointMass{}, demos, c, 7));
  c.learner_horizon = 30;  // learner steps would not be expert steps
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
  c.learner_horizon = 0;
  c.time_in_embedding = false;  // the learner's episodes are told apart by their times
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 7), udil::InvalidArgument);
}

TEST(DacLearner, DiscriminatorStrideComparesAndRewardsPairsThatManyStepsApart) {
  const auto demos = udil::toy::expert_trajectories(5);  // 15 transitions each
  auto c = tiny_config();
  c.time_in_embedding = true;
  c.expert_subsampling = 1;
  c.discriminator_stride = 4;
  Learner a(udil::toy::PointMass{}, demos, c, 7), b(udil::toy::PointMass{}, demos, c, 7);
  expect_every_pair_four_apart(a.expert_inputs(), demos);
  // The reward of a transition at t is D's logit on [g(s_t); t; g(s_t+4); t + 4 / 15].
  udil::TransitionBatch<float> batch;
  batch.observations = Eigen::MatrixXf::Random(2, 5);
  batch.next_observations = Eigen::MatrixXf::Random(2, 5);
  batch.contexts = Eigen::MatrixXf::Constant(1, 5, 0.2f);
  Eigen::MatrixXf rewards, z, z_later, inputs(6, 5), logits;
  a.rewards(batch, rewards);
  a.encoder().forward(batch.observations, z);
  a.encoder().forward(batch.next_observations, z_later);
  inputs << z.row(0), z.row(1), batch.contexts, z_later.row(0), z_later.row(1),
      batch.contexts.array() + 4.0f / 15.0f;
  a.discriminator().logits(inputs, logits);
  for (int j = 0; j < 5; ++j) EXPECT_FLOAT_EQ(rewards(0, j), logits(0, j));
  // Trains another run than on single steps; resumed = uninterrupted.
  a.train(600);
  b.train(300);
  const auto resumed = restored(b, demos, c);
  resumed->train(300);
  EXPECT_EQ(a.learning_curve(), resumed->learning_curve());
  EXPECT_EQ(Eigen::VectorXf(a.encoder().parameters()),
            Eigen::VectorXf(resumed->encoder().parameters()));
  auto single = c;
  single.discriminator_stride = 1;
  Learner one(udil::toy::PointMass{}, demos, single, 7);
  one.train(600);
  EXPECT_NE(Eigen::VectorXf(a.encoder().parameters()), Eigen::VectorXf(one.encoder().parameters()));
  for (const std::int64_t bad : {0, 16}) {  // 16: no demonstration is longer than the stride
    auto d = c;
    d.discriminator_stride = bad;
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, d, 7), udil::InvalidArgument) << bad;
  }
  for (const auto& refused : {+[](udil::DacConfig& d) { d.time_in_embedding = false; },
                              +[](udil::DacConfig& d) { d.encoder_stride = 2; },
                              +[](udil::DacConfig& d) { d.encoder_time_window = 0.5; },
                              +[](udil::DacConfig& d) { d.learner_horizon = 30; }}) {
    auto d = c;
    refused(d);
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, d, 7), udil::InvalidArgument);
  }
}

// g's weights on the toy at the start and after 300 env steps (one g step per D step), with the
// tiny config as it is and with `change` applied to it.
struct GAfterTraining {
  Eigen::MatrixXf start, as_is, changed;
};
template <class Change>
GAfterTraining g_after_training(Change change) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.encoder_every = 1;
  Learner as_is(udil::toy::PointMass{}, demos, c, 7);
  change(c);
  Learner changed(udil::toy::PointMass{}, demos, c, 7);
  const Eigen::MatrixXf start = as_is.encoder().weights();
  as_is.train(300);
  changed.train(300);
  return {
      .start = start, .as_is = as_is.encoder().weights(), .changed = changed.encoder().weights()};
}

// Adam's epsilon far above g's gradient: steps proportional to the gradient, so g moves far less
// than with Adam's default, whose steps are about the learning rate whatever the gradient.
TEST(DacLearner, LargeEncoderEpsilonScalesGsStepWithItsGradient) {
  const GAfterTraining g = g_after_training([](udil::DacConfig& c) { c.encoder_epsilon = 1e3; });
  const double adam = (g.as_is - g.start).norm(), proportional = (g.changed - g.start).norm();
  EXPECT_GT(adam, 1e-2);
  EXPECT_GT(proportional, 0.0);
  EXPECT_LT(proportional, 0.1 * adam);
  auto c = tiny_config();
  c.encoder_epsilon = 0.0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(5), c, 7),
               udil::InvalidArgument);
}

// The shared second moment reaches g's optimiser: g still moves, and not as per-entry Adam moves
// it.
TEST(DacLearner, SharedSecondMomentChangesGsSteps) {
  const GAfterTraining g =
      g_after_training([](udil::DacConfig& c) { c.encoder_shared_second_moment = true; });
  EXPECT_GT((g.changed - g.start).norm(), 1e-2);
  EXPECT_GT((g.changed - g.as_is).norm(), 1e-3);
}

// The price on g's weights shrinks g; a negative coefficient is refused.
TEST(DacLearner, WeightDecayShrinksG) {
  const GAfterTraining g =
      g_after_training([](udil::DacConfig& c) { c.encoder_weight_decay = 10.0; });
  EXPECT_LT(g.changed.norm(), 0.9 * g.start.norm());
  EXPECT_LT(g.changed.norm(), 0.9 * g.as_is.norm());
  auto c = tiny_config();
  c.encoder_weight_decay = -1.0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(5), c, 7),
               udil::InvalidArgument);
}

// The L1 price shrinks g as well; a negative coefficient is refused.
TEST(DacLearner, WeightL1ShrinksG) {
  const GAfterTraining g = g_after_training([](udil::DacConfig& c) { c.encoder_weight_l1 = 10.0; });
  EXPECT_LT(g.changed.cwiseAbs().sum(), 0.9 * g.start.cwiseAbs().sum());
  EXPECT_LT(g.changed.cwiseAbs().sum(), 0.9 * g.as_is.cwiseAbs().sum());
  auto c = tiny_config();
  c.encoder_weight_l1 = -1.0;
  EXPECT_THROW(Learner(udil::toy::PointMass{}, udil::toy::expert_trajectories(5), c, 7),
               udil::InvalidArgument);
}

// g's support in the settings: the learner's g keeps its weights off the entries outside it
// through training, a checkpoint records it (a resume without it is refused), a support of the
// wrong shape is refused, and a given encoder's support becomes the settings'.
TEST(DacLearner, EncoderSupportKeepsGOnItsEntriesAndIsRecorded) {
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> diagonal(2, 2);
  diagonal << true, false, false, true;
  const GAfterTraining g = g_after_training([&](udil::DacConfig& c) {
    c.encoder_range = udil::WeightRange::symmetric;
    c.encoder_support = diagonal;
  });
  EXPECT_EQ(g.changed(0, 1), 0.0f);
  EXPECT_EQ(g.changed(1, 0), 0.0f);
  EXPECT_NE(g.changed(0, 0), 0.0f);
  EXPECT_NE(g.as_is(0, 1), 0.0f);  // every entry without the support
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.encoder_support = diagonal;
  Learner a(udil::toy::PointMass{}, demos, c, 3);
  a.train(150);
  const auto path = temp_path("support.ckpt");
  a.save_checkpoint(path);
  Learner everywhere(udil::toy::PointMass{}, demos, tiny_config(), 3);
  try {
    everywhere.load_checkpoint(path);
    FAIL() << "a checkpoint of g on a support was loaded by a g on every entry";
  } catch (const udil::ChangedSettingsError& e) {
    ASSERT_EQ(e.changes().size(), 1u);
    EXPECT_EQ(e.changes()[0], "encoder_support: 10/01 before, absent now");
  }
  Learner same(udil::toy::PointMass{}, demos, c, 3);
  EXPECT_TRUE(same.load_checkpoint(path).empty());
  std::filesystem::remove(path);
  auto wide = tiny_config();
  wide.encoder_support.setConstant(2, 3, true);
  try {
    Learner(udil::toy::PointMass{}, demos, wide, 3);
    FAIL() << "a 2 x 3 support was taken for a 2 x 2 g";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("encoder_support: is 2 x 3, expected 2 x 2"),
              std::string::npos)
        << e.what();
  }
  udil::Rng rng(1);
  auto g_config = udil::encoder_config(c, 2, 2);
  Learner given(udil::toy::PointMass{}, demos, tiny_config(), 3,
                udil::AffineEncoder<Eigen::Dynamic, float>(g_config, rng));
  EXPECT_TRUE((given.config().encoder_support == diagonal).all());
  g_config.support = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(2, 2, true);
  EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, c, 3,
                       udil::AffineEncoder<Eigen::Dynamic, float>(g_config, rng)),
               udil::InvalidArgument);
}

// Pruned at 300 steps, each row of g keeps its largest entry of the unpruned twin's g at that
// point (same seed, same stream), the others stay 0 while the kept one trains on; a resume equals
// the uninterrupted run; a checkpoint of a pruned g is refused by a learner that never prunes.
// A simplex row keeps its strongest entry's weight too (to float rounding), not the row's scale.
TEST(DacLearner, EncoderPruneKeepsEachRowsStrongestEntryAndResumes) {
  const auto demos = udil::toy::expert_trajectories(5);
  const auto pruned_against_twin = [&](udil::DacConfig c) {
    c.encoder_every = 1;
    Learner twin(udil::toy::PointMass{}, demos, c, 7);
    c.encoder_prune_step = 300;
    auto pruned = std::make_unique<Learner>(udil::toy::PointMass{}, demos, c, 7);
    twin.train(300);
    pruned->train(300);
    EXPECT_EQ(twin.env_steps(), pruned->env_steps());
    const Eigen::MatrixXf before = twin.encoder().weights(), kept = pruned->encoder().weights();
    const float tolerance = c.encoder_range == udil::WeightRange::simplex ? 1e-5f : 0.0f;
    for (Eigen::Index i = 0; i < before.rows(); ++i) {
      Eigen::Index strongest = 0;
      before.row(i).cwiseAbs().maxCoeff(&strongest);
      EXPECT_GT(before.row(i).cwiseAbs().minCoeff(), 0.0f);
      for (Eigen::Index j = 0; j < before.cols(); ++j)
        EXPECT_NEAR(kept(i, j), j == strongest ? before(i, j) : 0.0f, tolerance) << i << ", " << j;
    }
    return pruned;
  };
  auto simplex = tiny_config();
  simplex.encoder_range = udil::WeightRange::simplex;
  auto pruned_simplex = pruned_against_twin(simplex);
  simplex.encoder_every = 1;
  simplex.encoder_prune_step = 300;
  auto resumed_simplex = restored(*pruned_simplex, demos, simplex);
  pruned_simplex->train(300);
  resumed_simplex->train(300);
  EXPECT_EQ(resumed_simplex->encoder().weights(), pruned_simplex->encoder().weights());
  auto c = tiny_config();
  c.encoder_every = 1;
  c.encoder_prune_step = 300;
  auto owner = pruned_against_twin(tiny_config());
  Learner& pruned = *owner;
  const Eigen::MatrixXf kept = pruned.encoder().weights();
  auto resumed = restored(pruned, demos, c);
  pruned.train(300);
  resumed->train(300);
  const Eigen::MatrixXf after = pruned.encoder().weights();
  EXPECT_TRUE(((kept.array() == 0) == (after.array() == 0)).all());
  EXPECT_GT((after - kept).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_EQ(resumed->encoder().weights(), after);
  EXPECT_EQ(resumed->learning_curve().back().mean, pruned.learning_curve().back().mean);
  const auto path = temp_path("pruned.ckpt");
  pruned.save_checkpoint(path);
  Learner never(udil::toy::PointMass{}, demos, tiny_config(), 7);
  EXPECT_THROW(never.load_checkpoint(path), udil::ChangedSettingsError);
  std::filesystem::remove(path);
  for (const auto& bad : {std::pair<Eigen::Index, bool>{0, true}, {3, true}, {1, false}}) {
    auto d = c;
    d.encoder_prune_keep = bad.first;
    d.train_encoder = bad.second;
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, d, 7), udil::InvalidArgument)
        << bad.first << " " << bad.second;
  }
  try {
    Learner(udil::toy::PointMass{}, demos, c, 7, Learner::Encoder::selection(2, {0, 1}));
    FAIL() << "a fixed g was given to a learner that prunes g";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to prune"), std::string::npos) << e.what();
  }
}

// With unit gain the pruned g maps each kept learner entry at gain 1 in its raw units and stops
// learning; the raw form (no standardisation) gets W = 1 on the kept entry.
TEST(DacLearner, EncoderPruneUnitGainFixesTheKeptEntryAtItsUnits) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.encoder_every = 1;
  c.encoder_prune_step = 300;
  c.encoder_prune_unit_gain = true;
  c.standardize_encoder_inputs = true;
  for (const auto range : {udil::WeightRange::nonnegative, udil::WeightRange::simplex}) {
    c.encoder_range = range;
    Learner learner(udil::toy::PointMass{}, demos, c, 7);
    learner.train(300);
    const Eigen::MatrixXf w = learner.encoder().weights();
    const Eigen::VectorXf inverse_scale = learner.encoder().input_inverse_scale();
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      EXPECT_EQ((w.row(i).array() != 0.0f).count(), 1) << i;
      for (Eigen::Index j = 0; j < w.cols(); ++j) {
        if (w(i, j) != 0.0f) {
          EXPECT_NEAR(w(i, j) * inverse_scale(j), 1.0f, 1e-5f) << i << ", " << j;
        }
      }
    }
    auto resumed = restored(learner, demos, c);
    learner.train(300);
    resumed->train(300);
    EXPECT_EQ(learner.encoder().weights(), w);  // g took no step after the prune
    EXPECT_EQ(resumed->encoder().weights(), w);
    EXPECT_EQ(resumed->learning_curve().back().mean, learner.learning_curve().back().mean);
  }
  // On raw states with the symmetric range: W = +-1 on the kept entry, the sign of the weight the
  // prune kept (a twin that prunes without unit gain keeps it).
  auto raw = c;
  raw.standardize_encoder_inputs = false;
  raw.encoder_range = udil::WeightRange::symmetric;
  Learner plain(udil::toy::PointMass{}, demos, raw, 7);
  plain.train(300);
  auto learned_scale = raw;
  learned_scale.encoder_prune_unit_gain = false;
  Learner twin(udil::toy::PointMass{}, demos, learned_scale, 7);
  twin.train(300);
  const Eigen::MatrixXf kept = twin.encoder().weights();
  EXPECT_LT((plain.encoder().weights() - kept.cwiseSign()).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_LT(kept.minCoeff(), 0.0f);  // the sign matters here: one kept weight is negative
  // A gain of 1 on a raw entry does not fit under a bound of 0.5.
  raw.encoder_bound = 0.5;
  raw.encoder_initial_weight = 0.1;
  Learner bounded(udil::toy::PointMass{}, demos, raw, 7);
  try {
    bounded.train(300);
    FAIL() << "a unit gain outside g's range was set";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("unit gain is outside g's range"), std::string::npos)
        << e.what();
  }
  for (const auto& [step, keep] : {std::pair<std::uint64_t, Eigen::Index>{0, 1}, {300, 2}}) {
    auto d = c;
    d.encoder_prune_step = step;
    d.encoder_prune_keep = keep;
    EXPECT_THROW(Learner(udil::toy::PointMass{}, demos, d, 7), udil::InvalidArgument)
        << step << " " << keep;
  }
}

// Other starts' pool adds to g's |W| at the prune: a pool of zeros changes nothing, a pool that
// favours another entry has it kept, and a checkpoint taken before the prune keeps the pool.
TEST(DacLearner, EncoderPrunePoolDecidesTheKeptEntryAndResumes) {
  const auto demos = udil::toy::expert_trajectories(5);
  auto c = tiny_config();
  c.encoder_every = 1;
  c.encoder_prune_step = 300;
  Learner alone(udil::toy::PointMass{}, demos, c, 7);
  alone.train(300);
  const Eigen::MatrixXf own = alone.encoder().weights();
  Learner zeros(udil::toy::PointMass{}, demos, c, 7);
  zeros.set_encoder_prune_pool(Eigen::MatrixXd::Zero(own.rows(), own.cols()));
  zeros.train(300);
  EXPECT_EQ(zeros.encoder().weights(), own);
  EXPECT_EQ(zeros.learning_curve().back().mean, alone.learning_curve().back().mean);

  // Each row's pool favours the entry the learner alone dropped.
  Learner unpruned(
      udil::toy::PointMass{}, demos,
      [&] {
        auto u = c;
        u.encoder_prune_step = 0;
        return u;
      }(),
      7);
  unpruned.train(300);
  const Eigen::MatrixXf before = unpruned.encoder().weights();
  Eigen::MatrixXd pool = Eigen::MatrixXd::Zero(own.rows(), own.cols());
  for (Eigen::Index i = 0; i < own.rows(); ++i)
    for (Eigen::Index j = 0; j < own.cols(); ++j)
      if (own(i, j) == 0.0f) pool(i, j) = 10.0;
  ASSERT_EQ((pool.array() > 0).count(), own.rows());  // one dropped entry per row of the 2 x 2 g
  Learner pooled(udil::toy::PointMass{}, demos, c, 7);
  pooled.set_encoder_prune_pool(pool);
  pooled.train(300);
  ASSERT_TRUE(pooled.encoder_pruned());
  const Eigen::MatrixXf kept = pooled.encoder().weights();
  for (Eigen::Index i = 0; i < own.rows(); ++i)
    for (Eigen::Index j = 0; j < own.cols(); ++j)
      EXPECT_EQ(kept(i, j), pool(i, j) > 0 ? before(i, j) : 0.0f) << i << ", " << j;
  Learner parts(udil::toy::PointMass{}, demos, c, 7);
  parts.set_encoder_prune_pool(pool);
  parts.train(100);
  auto resumed = restored(parts, demos, c);  // before the prune: the pool goes with it
  parts.train(200);
  resumed->train(200);
  ASSERT_TRUE(resumed->encoder_pruned());
  EXPECT_TRUE(((resumed->encoder().weights().array() != 0) == (kept.array() != 0)).all());
  EXPECT_EQ(resumed->encoder().weights(), parts.encoder().weights());
  EXPECT_EQ(resumed->learning_curve().back().mean, parts.learning_curve().back().mean);

  const auto refused = [&](Learner& learner, const Eigen::MatrixXd& p, const std::string& what) {
    try {
      learner.set_encoder_prune_pool(p);
      ADD_FAILURE() << "pool accepted, expected: " << what;
    } catch (const udil::InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused(pooled, pool, "g is pruned already");
  refused(unpruned, pool, "needs DacConfig::encoder_prune_step");
  Learner fresh(udil::toy::PointMass{}, demos, c, 7);
  refused(fresh, Eigen::MatrixXd::Zero(2, 3), "the pool is 2 x 3");
  Eigen::MatrixXd bad = pool;
  bad(0, 1) = -1.0;
  refused(fresh, bad, "entry (0, 1) is -1");
  bad(0, 1) = std::nan("");
  refused(fresh, bad, "entry (0, 1) is nan");
}

std::vector<double> fields(const udil::DacStatistics& s) {
  return {s.discriminator_loss, s.discriminator_accuracy, s.gradient_penalty, s.critic_loss,
          s.mean_reward,        s.reward_spread,          s.encoder_dependence};
}

// g fixed to W = a I + b (1 1^T - I) on the point mass's two coordinates (symmetric range, no bias).
Learner fixed_g_learner(const Demonstrations& demos, float diagonal, float off_diagonal) {
  auto c = tiny_config();
  c.train_encoder = false;
  c.encoder_decorrelation = 0.0;
  c.encoder_range = udil::WeightRange::symmetric;
  c.encoder_bias = false;
  Learner learner(udil::toy::PointMass{}, demos, c, 5);
  // theta such that M (2 sigmoid(theta) - 1) = w, column-major.
  const auto raw = [](float w) { return std::log((5.0f + w) / (5.0f - w)); };
  learner.encoder().parameters() << raw(diagonal), raw(off_diagonal), raw(off_diagonal),
      raw(diagonal);
  return learner;
}

TEST(DacLearner, EncoderDependenceIsLargeOnlyWhenGFoldsTheStates) {
  const auto demos = udil::toy::expert_trajectories(5);
  Learner copies = fixed_g_learner(demos, 1.0f, 0.0f);  // z = s: two loosely related coordinates
  Learner folds = fixed_g_learner(demos, 1.0f, 1.0f);   // both outputs x + y
  copies.train(300);
  folds.train(300);
  EXPECT_GE(copies.statistics().encoder_dependence, 0.0);
  EXPECT_LT(copies.statistics().encoder_dependence, 1.0);
  EXPECT_GT(folds.statistics().encoder_dependence, 10.0);  // about -log(2e-6) with the ridge
}

// A checkpoint written before a statistic was added resumes with that statistic empty until the
// next evaluation and everything else as it was; one holding more statistics than this build
// knows is rejected.
TEST(DacLearner, ResumesACheckpointWithFewerStatistics) {
  const auto demos = udil::toy::expert_trajectories(5);
  const auto c = tiny_config();
  Learner a(udil::toy::PointMass{}, demos, c, 3), b(udil::toy::PointMass{}, demos, c, 3);
  a.train(300);
  b.train(240);
  const auto path = temp_path("older.ckpt");
  b.save_checkpoint(path);
  udil::Checkpoint file = udil::Checkpoint::load(path);
  const Eigen::MatrixXd all = file.matrix<double>("statistics");
  file.put("statistics", Eigen::MatrixXd(all.leftCols(all.cols() - 1)));
  file.save(path);
  Learner resumed(udil::toy::PointMass{}, demos, c, 99);
  resumed.load_checkpoint(path);
  EXPECT_TRUE(std::isnan(resumed.statistics().encoder_dependence));
  EXPECT_EQ(resumed.statistics().critic_loss, b.statistics().critic_loss);
  resumed.train(60);
  EXPECT_EQ(a.learning_curve(), resumed.learning_curve());
  EXPECT_FALSE(std::isnan(resumed.statistics().encoder_dependence));
  Eigen::MatrixXd more(3, all.cols() + 1);
  more << all, Eigen::Vector3d::Zero();
  file.put("statistics", more);
  file.save(path);
  EXPECT_THROW(resumed.load_checkpoint(path), udil::FileError);
  std::filesystem::remove(path);
}

// Every setting of DacConfig that shapes training has one line of its own: names are unique and a
// change in any field listed here shows up (the schedule's evaluation and checkpoint times do not).
TEST(SettingsRecord, DacConfigRecordsTheSettingsThatShapeTraining) {
  const udil::DacConfig base;
  udil::SettingsRecord r;
  base.record(r);
  std::set<std::string> names;
  for (const auto& [name, value] : r.entries()) EXPECT_TRUE(names.insert(name).second) << name;
  const auto changed = [&base](auto edit) {
    udil::DacConfig c = base;
    edit(c);
    udil::SettingsRecord before, now;
    base.record(before);
    c.record(now);
    return before.differences(now);
  };
  EXPECT_EQ(changed([](auto& c) { c.encoder_weight_decay = 0.05; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.td3.actor_hidden = {64, 64}; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.discriminator.optimizer.learning_rate = 3e-4; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.encoder_initial_weight = 0.25; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.schedule = udil::UpdateSchedule::per_step; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.max_episode_steps = 10; }).size(), 1u);
  EXPECT_EQ(changed([](auto& c) { c.encoder_stride = 50; }).size(), 1u);  // absent at 1
  EXPECT_EQ(changed([](auto& c) { c.discriminator_stride = 50; }).size(), 1u);  // absent at 1
  EXPECT_EQ(changed([](auto& c) { c.encoder_prune_step = 100000; }).size(), 2u);  // absent at 0
  EXPECT_TRUE(changed([](auto& c) {
                c.evaluation_interval = 123;
                c.evaluation_episodes = 2;
                c.checkpoint_interval = 7;
              }).empty());
}

TEST(DacLearner, ResumeUnderChangedSettingsIsRefusedOrAllowedAndListed) {
  const auto demos = udil::toy::expert_trajectories(5);
  const auto c = tiny_config();
  Learner a(udil::toy::PointMass{}, demos, c, 3);
  a.train(240);
  const auto path = temp_path("changed.ckpt");
  a.save_checkpoint(path);
  auto priced = c;
  priced.encoder_weight_decay = c.encoder_weight_decay + 0.05;
  Learner other(udil::toy::PointMass{}, demos, priced, 3);
  try {
    other.load_checkpoint(path);
    FAIL() << "a checkpoint of other settings was loaded";
  } catch (const udil::ChangedSettingsError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("encoder_weight_decay: "), std::string::npos) << message;
    EXPECT_EQ(e.path(), path);
    ASSERT_EQ(e.changes().size(), 1u);
    EXPECT_EQ(e.changes()[0].rfind("encoder_weight_decay: ", 0), 0u) << e.changes()[0];
  }
  EXPECT_EQ(other.env_steps(), 0u);  // refused before any state was touched
  const auto changes = other.load_checkpoint(path, udil::ChangedSettings::allow);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].rfind("encoder_weight_decay: ", 0), 0u) << changes[0];
  EXPECT_EQ(other.env_steps(), a.env_steps());
  // Evaluating or checkpointing at other times is no change of training.
  auto evaluated = c;
  evaluated.evaluation_episodes = c.evaluation_episodes + 1;
  evaluated.checkpoint_interval = 1000;
  Learner resumed(udil::toy::PointMass{}, demos, evaluated, 3);
  EXPECT_TRUE(resumed.load_checkpoint(path).empty());
  std::filesystem::remove(path);
}

TEST(DacLearner, ResumeBetweenEvaluationsKeepsTheTrainingStatistics) {
  const auto demos = udil::toy::expert_trajectories(5);
  const auto c = tiny_config();
  Learner a(udil::toy::PointMass{}, demos, c, 3), b(udil::toy::PointMass{}, demos, c, 3);
  a.train(300);
  b.train(240);  // evaluated at 150; the window up to 300 is partly filled
  const auto path = temp_path("statistics.ckpt");
  b.save_checkpoint(path);
  Learner resumed(udil::toy::PointMass{}, demos, c, 99);
  resumed.load_checkpoint(path);
  EXPECT_EQ(fields(resumed.statistics()), fields(b.statistics()));
  EXPECT_FALSE(std::isnan(resumed.statistics().discriminator_accuracy));
  resumed.train(60);
  ASSERT_EQ(a.learning_curve().size(), 2u);
  EXPECT_EQ(a.learning_curve(), resumed.learning_curve());
  // The means taken at 300 span the checkpoint.
  EXPECT_EQ(fields(a.statistics()), fields(resumed.statistics()));
  std::filesystem::remove(path);
}

// Produces NaN observations from a given step on (a diverging simulator).
struct Poisoned : udil::toy::PointMass {
  int steps = 0;
  udil::Step<Observation> step(const Action& a) {
    auto s = PointMass::step(a);
    if (++steps > 400) s.observation.setConstant(std::numeric_limits<double>::quiet_NaN());
    return s;
  }
};

TEST(DacLearner, NonFiniteLossStopsTrainingAndKeepsTheLastGoodCheckpoint) {
  auto c = tiny_config();
  c.checkpoint_interval = 150;
  const std::string path = temp_path("poisoned.ckpt");
  udil::DacLearner<Poisoned> learner(Poisoned{}, udil::toy::expert_trajectories(3), c, 0);
  EXPECT_THROW(
      learner.train(3000, {.on_checkpoint = [&](std::uint64_t) { learner.save_checkpoint(path); }}),
      udil::NumericalError);
  // The last checkpoint (step 300 or earlier) is intact and loads.
  udil::DacLearner<Poisoned> restored(Poisoned{}, udil::toy::expert_trajectories(3), c, 0);
  restored.load_checkpoint(path);
  EXPECT_GE(restored.env_steps(), 150u);
  EXPECT_LE(restored.env_steps(), 405u);
  EXPECT_TRUE(restored.td3().actor().parameters().allFinite());
  // The evaluations before the failure are kept.
  EXPECT_FALSE(learner.learning_curve().empty());
  std::filesystem::remove(path);
}

}  // namespace
