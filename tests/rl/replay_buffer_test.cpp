#include <gtest/gtest.h>

#include <udil/rl/replay_buffer.hpp>

#include <set>

namespace {

TEST(ReplayBuffer, StoresCastsAndWrapsAround) {
  udil::ReplayBuffer<float> buffer(2, 1, 3);
  for (int i = 0; i < 5; ++i)
    buffer.add(Eigen::Vector2d(i, -i), Eigen::VectorXd::Constant(1, 0.5 * i), 10.0 * i,
               Eigen::Vector2d(i + 1, 0), i == 4);
  EXPECT_EQ(buffer.size(), 3);
  // Transitions 2, 3, 4 remain (0 and 1 were overwritten).
  std::set<float> first_coordinates;
  for (Eigen::Index j = 0; j < buffer.size(); ++j)
    first_coordinates.insert(buffer.observations()(0, j));
  EXPECT_EQ(first_coordinates, (std::set<float>{2.f, 3.f, 4.f}));

  udil::Rng rng(1);
  udil::TransitionBatch<float> batch;
  buffer.sample(64, rng, batch);
  ASSERT_EQ(batch.observations.cols(), 64);
  for (Eigen::Index j = 0; j < 64; ++j) {
    const float i = batch.observations(0, j);
    EXPECT_FLOAT_EQ(batch.observations(1, j), -i);
    EXPECT_FLOAT_EQ(batch.actions(0, j), 0.5f * i);
    EXPECT_FLOAT_EQ(batch.rewards(0, j), 10.f * i);
    EXPECT_FLOAT_EQ(batch.next_observations(0, j), i + 1);
    EXPECT_FLOAT_EQ(batch.not_terminal(0, j), i == 4 ? 0.f : 1.f);
  }
}

TEST(ReplayBuffer, SamplingIsSeededAndCoversTheBuffer) {
  udil::ReplayBuffer<double> buffer(1, 1, 10);
  for (int i = 0; i < 10; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Zero(1), 0,
               Eigen::VectorXd::Zero(1), false);
  udil::Rng a(7), b(7);
  udil::TransitionBatch<double> x, y;
  buffer.sample(500, a, x);
  buffer.sample(500, b, y);
  EXPECT_EQ(x.observations, y.observations);
  std::set<double> seen(x.observations.data(), x.observations.data() + 500);
  EXPECT_EQ(seen.size(), 10u);
}

TEST(ReplayBuffer, RejectsBadInput) {
  EXPECT_THROW(udil::ReplayBuffer<float>(0, 1, 1), udil::InvalidArgument);
  udil::ReplayBuffer<float> buffer(2, 1, 4);
  udil::Rng rng;
  udil::TransitionBatch<float> batch;
  EXPECT_THROW(buffer.sample(1, rng, batch), udil::InvalidArgument);
  EXPECT_THROW(buffer.add(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(1), 0,
                          Eigen::Vector2d::Zero(), false),
               udil::InvalidArgument);
}

TEST(ReplayBuffer, CheckpointRoundTrip) {
  udil::ReplayBuffer<float> buffer(2, 1, 4), restored(2, 1, 4), small(2, 1, 3);
  for (int i = 0; i < 6; ++i)
    buffer.add(Eigen::Vector2d(i, 1), Eigen::VectorXd::Constant(1, i), i, Eigen::Vector2d(0, i),
               i % 2 == 0);
  udil::Checkpoint c;
  buffer.save(c, "buffer/");
  restored.load(c, "buffer/");
  EXPECT_THROW(small.load(c, "buffer/"), udil::InvalidArgument);
  udil::Rng a(3), b(3);
  udil::TransitionBatch<float> x, y;
  buffer.sample(32, a, x);
  restored.sample(32, b, y);
  EXPECT_EQ(x.observations, y.observations);
  EXPECT_EQ(x.not_terminal, y.not_terminal);
  // The cursor is restored too: the next add overwrites the same slot in both.
  buffer.add(Eigen::Vector2d(9, 9), Eigen::VectorXd::Zero(1), 0, Eigen::Vector2d::Zero(), false);
  restored.add(Eigen::Vector2d(9, 9), Eigen::VectorXd::Zero(1), 0, Eigen::Vector2d::Zero(), false);
  EXPECT_EQ(buffer.observations(), restored.observations());
}

// sample_spans with span 1 keeps only transitions whose context passes, in draw order, and
// draws the same indices as plain sampling would, whatever it keeps.
TEST(ReplayBuffer, SampleSpansKeepsAcceptedContextsAndDrawsAFixedNumber) {
  udil::ReplayBuffer<float> buffer(1, 1, 10, 1);
  for (int i = 0; i < 10; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Zero(1), 0,
               Eigen::VectorXd::Constant(1, i + 1), false, Eigen::VectorXd::Constant(1, 0.1 * i));
  udil::Rng a(3), b(3);
  udil::TransitionBatch<float> kept, same, all;
  const Eigen::Index k =
      buffer.sample_spans(5, 40, 1, a, kept, same,
                          [](const float* context, const float*) { return context[0] < 0.35f; });
  buffer.sample(40, b, all);
  EXPECT_EQ(a.uniform_index(1000), b.uniform_index(1000));  // both drew 40 indices
  ASSERT_EQ(k, 5);
  ASSERT_EQ(kept.observations.cols(), 5);
  EXPECT_EQ(same.observations, kept.observations);
  Eigen::Index next = 0;
  for (Eigen::Index j = 0; j < all.observations.cols() && next < k; ++j)
    if (all.contexts(0, j) < 0.35f) {
      EXPECT_EQ(kept.observations(0, next), all.observations(0, j));
      EXPECT_EQ(kept.next_observations(0, next), all.next_observations(0, j));
      EXPECT_EQ(kept.contexts(0, next), all.contexts(0, j));
      ++next;
    }
  EXPECT_EQ(next, 5);
  // None accepted: empty batches.
  EXPECT_EQ(buffer.sample_spans(5, 20, 1, a, kept, same,
                                [](const float*, const float*) { return false; }),
            0);
  EXPECT_EQ(kept.observations.cols(), 0);
  EXPECT_EQ(same.observations.cols(), 0);
  EXPECT_THROW(
      buffer.sample_spans(5, 20, 0, a, kept, same, [](const float*, const float*) { return true; }),
      udil::InvalidArgument);
}

// Pairs span - 1 apart in storage order, across the ring's wrap-around, never past the newest
// transition; the contexts tell episodes apart.
TEST(ReplayBuffer, SampleSpansPairsTransitionsStoredSpanApart) {
  udil::ReplayBuffer<float> buffer(1, 1, 10, 1);
  // 13 steps of episodes of 5 (times 0..4): the ring holds steps 3..12, step 12 newest at slot 2.
  for (int i = 0; i < 13; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Zero(1), 0,
               Eigen::VectorXd::Constant(1, i + 1), false, Eigen::VectorXd::Constant(1, i % 5));
  udil::Rng rng(5);
  udil::TransitionBatch<float> first, last;
  const auto any = [](const float*, const float*) { return true; };
  const Eigen::Index k = buffer.sample_spans(200, 200, 3, rng, first, last, any);
  ASSERT_GT(k, 50);
  bool wrapped = false;
  for (Eigen::Index j = 0; j < k; ++j) {
    EXPECT_EQ(last.observations(0, j), first.observations(0, j) + 2);
    EXPECT_LE(last.observations(0, j), 12);
    wrapped = wrapped || (first.observations(0, j) == 9 && last.observations(0, j) == 11);
  }
  EXPECT_TRUE(wrapped);
  const auto one_episode = [](const float* a, const float* b) { return b[0] - a[0] == 2; };
  const Eigen::Index m = buffer.sample_spans(200, 200, 3, rng, first, last, one_episode);
  ASSERT_GT(m, 0);
  for (Eigen::Index j = 0; j < m; ++j)
    EXPECT_EQ(static_cast<int>(first.observations(0, j)) / 5,
              static_cast<int>(last.observations(0, j)) / 5);
}

TEST(ReplayBuffer, KeepsAContextPerTransition) {
  udil::ReplayBuffer<float> buffer(1, 1, 3, 2), restored(1, 1, 3, 2);
  for (int i = 0; i < 5; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Zero(1), 0, Eigen::VectorXd::Zero(1),
               false, Eigen::Vector2d(10 * i, -i));
  EXPECT_EQ(buffer.context_dim(), 2);
  udil::Checkpoint c;
  buffer.save(c, "buffer/");
  restored.load(c, "buffer/");
  udil::Rng a(5), b(5);
  udil::TransitionBatch<float> x, y;
  buffer.sample(40, a, x);
  restored.sample(40, b, y);
  ASSERT_EQ(x.contexts.rows(), 2);
  for (Eigen::Index j = 0; j < 40; ++j) {
    EXPECT_FLOAT_EQ(x.contexts(0, j), 10.f * x.observations(0, j));
    EXPECT_FLOAT_EQ(x.contexts(1, j), -x.observations(0, j));
  }
  EXPECT_EQ(x.contexts, y.contexts);
  // A context of the wrong size, or none, is refused, and the oldest transition stays intact.
  EXPECT_THROW(buffer.add(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 0, Eigen::VectorXd::Zero(1),
                          false, Eigen::Vector3d::Zero()),
               udil::InvalidArgument);
  EXPECT_THROW(buffer.add(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(1), 0, Eigen::VectorXd::Zero(1),
                          false, Eigen::Vector2d(7, 7)),
               udil::InvalidArgument);
  EXPECT_THROW(buffer.add(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 0, Eigen::VectorXd::Zero(1),
                          false),
               udil::InvalidArgument);
  EXPECT_EQ(buffer.contexts(), restored.contexts());
  // A buffer without contexts samples empty ones.
  udil::ReplayBuffer<float> plain(1, 1, 2);
  plain.add(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 0, Eigen::VectorXd::Zero(1), false);
  plain.sample(3, a, x);
  EXPECT_EQ(x.contexts.rows(), 0);
  EXPECT_EQ(x.contexts.cols(), 3);
}

}  // namespace
