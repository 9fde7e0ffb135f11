// find_task_relevant_embedding on synthetic demonstrations with known task-relevant dimensions,
// its options, determinism, the expert encoder, and input errors.
#include <udil/embedding/task_relevant_embedding.hpp>

#include "embedding/synthetic_demonstrations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

namespace {

using udil::EmbeddingOptions;
using udil::EmbeddingSize;
using udil::TransitionForm;
using udil::examples::synthetic_demonstrations;

const std::vector<Eigen::Index> relevant(std::begin(udil::examples::synthetic_relevant_dimensions),
                                         std::end(udil::examples::synthetic_relevant_dimensions));

TEST(TaskRelevantEmbedding, SelectsExactlyTheKnownDimensions) {
  const auto demos = synthetic_demonstrations(12, 120, 1);
  for (const auto form : {TransitionForm::pair, TransitionForm::difference}) {
    const auto e =
        udil::find_task_relevant_embedding(demos, EmbeddingOptions{.transition_form = form});
    ASSERT_TRUE(e.elbow.has_value());
    EXPECT_EQ(*e.elbow, 3);
    EXPECT_EQ(e.selected, relevant);
    EXPECT_EQ(e.encoder.dims(), relevant);
    EXPECT_EQ(e.encoder.output_dim(), 3);
    EXPECT_EQ(e.transitions, 12 * (120 - 15));
    // The noise dimensions carry (almost) no information; the relevant ones a lot.
    for (Eigen::Index d = 0; d < 13; ++d) {
      const bool is_relevant = std::find(relevant.begin(), relevant.end(), d) != relevant.end();
      if (is_relevant) {
        EXPECT_GT(e.mi[d], 0.3) << d;
      } else {
        EXPECT_LT(e.mi[d], 0.02) << d;
      }
    }
    ASSERT_EQ(e.cumulative.size(), 14);
    EXPECT_EQ(e.cumulative[0], 0.0);
    for (Eigen::Index j = 0; j < 13; ++j) {
      EXPECT_NEAR(e.cumulative[j + 1] - e.cumulative[j], e.mi[e.order[static_cast<std::size_t>(j)]],
                  1e-12);
      if (j > 0) {
        EXPECT_GE(e.mi[e.order[static_cast<std::size_t>(j - 1)]],
                  e.mi[e.order[static_cast<std::size_t>(j)]]);
      }
    }
  }
}

TEST(TaskRelevantEmbedding, DeterministicAndIndependentOfThreads) {
  const auto demos = synthetic_demonstrations(6, 80, 2);
  const auto a = udil::find_task_relevant_embedding(demos, EmbeddingOptions{.seed = 5});
  const auto b =
      udil::find_task_relevant_embedding(demos, EmbeddingOptions{.seed = 5, .threads = 3});
  const auto c = udil::find_task_relevant_embedding(demos, EmbeddingOptions{.seed = 6});
  EXPECT_EQ(a.mi, b.mi);  // bit for bit
  EXPECT_EQ(a.selected, b.selected);
  EXPECT_NE(a.mi, c.mi);  // the seed drives the pseudo-random pairs
}

TEST(TaskRelevantEmbedding, SizeOverrides) {
  const auto demos = synthetic_demonstrations(6, 80, 3);
  const auto base = udil::find_task_relevant_embedding(demos);
  const auto top5 = udil::find_task_relevant_embedding(
      demos, EmbeddingOptions{.size = EmbeddingSize::top_d, .top_d = 5});
  ASSERT_EQ(top5.selected.size(), 5u);
  std::vector<Eigen::Index> expected(base.order.begin(), base.order.begin() + 5);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(top5.selected, expected);
  EXPECT_EQ(top5.elbow, base.elbow);  // the elbow is still reported
  const auto all =
      udil::find_task_relevant_embedding(demos, EmbeddingOptions{.size = EmbeddingSize::all});
  EXPECT_EQ(all.encoder.output_dim(), 13);
}

TEST(TaskRelevantEmbedding, FrameSkipSetsTheTransitions) {
  const auto demos = synthetic_demonstrations(4, 50, 4);
  const auto e = udil::find_task_relevant_embedding(demos, EmbeddingOptions{.frame_skip = 1});
  EXPECT_EQ(e.transitions, 4 * 49);
}

TEST(ExpertEncoder, MapsStatesAndBatches) {
  const udil::ExpertEncoder f(5, {3, 0});
  EXPECT_EQ(f.dims(), (std::vector<Eigen::Index>{0, 3}));
  EXPECT_EQ(f.input_dim(), 5);
  Eigen::VectorXd s(5);
  s << 10, 11, 12, 13, 14;
  EXPECT_EQ(f(s), (Eigen::Vector2d(10, 13)));
  Eigen::MatrixXd batch(2, 5);
  batch << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10;
  Eigen::MatrixXd expected(2, 2);
  expected << 1, 4, 6, 9;
  EXPECT_EQ(f.encode(batch), expected);
  EXPECT_THROW(f(Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(f.encode(Eigen::MatrixXd::Zero(2, 6)), std::invalid_argument);
  EXPECT_THROW(udil::ExpertEncoder(3, {1, 1}), std::invalid_argument);
  EXPECT_THROW(udil::ExpertEncoder(3, {3}), std::invalid_argument);
}

TEST(TaskRelevantEmbedding, BadInputThrowsWithAMessage) {
  const auto message = [](const udil::Demonstrations& d, const EmbeddingOptions& o) {
    try {
      (void)udil::find_task_relevant_embedding(d, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  udil::Demonstrations empty;
  empty.source = "empty.npz";
  EXPECT_NE(message(empty, {}).find("empty.npz"), std::string::npos);
  auto shortd = synthetic_demonstrations(2, 10, 5);
  EXPECT_NE(message(shortd, {}).find("0 expert transitions"), std::string::npos);
  auto nan = synthetic_demonstrations(2, 40, 6);
  nan.trajectories[1].states(3, 4) = std::nan("");
  EXPECT_NE(message(nan, {}).find("trajectory 1, step 3, dimension 4 is not finite"),
            std::string::npos);
  auto mixed = synthetic_demonstrations(2, 40, 7);
  mixed.trajectories[1].states.conservativeResize(40, 12);
  EXPECT_NE(message(mixed, {}).find("trajectory 1 has states of 12"), std::string::npos);
  const auto good = synthetic_demonstrations(2, 40, 8);
  EXPECT_NE(
      message(good, EmbeddingOptions{.size = EmbeddingSize::top_d, .top_d = 14}).find("top_d"),
      std::string::npos);
  EXPECT_NE(message(good, EmbeddingOptions{.frame_skip = 0}).find("frame_skip"), std::string::npos);
  EXPECT_NE(message(good, EmbeddingOptions{.k = 0}).find("k must be"), std::string::npos);
}

}  // namespace
