// The paper's appendix example (time invariance), shown numerically.
#include <gtest/gtest.h>

#include <toy/time_invariance.hpp>

namespace {

using udil::toy::fraction_in_expert_support;
using udil::toy::PairMap;

class TimeInvariance : public ::testing::Test {
 protected:
  udil::Rng rng{2022};
  Eigen::MatrixX2d learner = udil::toy::sample_learner_pairs(2000, rng);
};

TEST_F(TimeInvariance, SamplesObeyTheirOrdering) {
  const auto expert = udil::toy::sample_expert_pairs(2000, rng);
  EXPECT_EQ(fraction_in_expert_support(expert), 1.0);
  EXPECT_EQ(fraction_in_expert_support(learner), 0.0);
}

// Without time invariance, a constant map (a = c = 0, b > d) puts every learner pair into the
// expert's support while ignoring its input: the degenerate solution exists.
TEST_F(TimeInvariance, TheGeneralAffineMapAdmitsTheDegenerateConstantSolution) {
  const auto mapped = PairMap{0.0, 0.7, 0.0, 0.3}(learner);
  EXPECT_EQ(fraction_in_expert_support(mapped), 1.0);
  EXPECT_EQ((mapped.rowwise() - mapped.row(0)).norm(), 0.0);  // the output is one point
}

// With time invariance (c = a, d = b), scan the whole parameter grid: no constant map (a = 0)
// puts any learner pair into the support, and every map that puts (almost) all of them there has
// a < 0 and a non-degenerate output (its spread is about 0.66 |a| with |a| >= 0.05 on the grid):
// the input must be negated, as the appendix argues.
TEST_F(TimeInvariance, TheInvariantMapMustNegateAndCannotCollapse) {
  double best_constant = 0.0, best_overall = 0.0, best_a = 0.0;
  int good_maps = 0;
  for (int i = -40; i <= 40; ++i) {
    const double a = 0.05 * i;
    for (int j = -40; j <= 40; ++j) {
      const double b = 0.05 * j;
      const auto mapped = PairMap::invariant(a, b)(learner);
      const double f = fraction_in_expert_support(mapped);
      if (i == 0) best_constant = std::max(best_constant, f);
      if (f > best_overall) {
        best_overall = f;
        best_a = a;
      }
      if (f >= 0.99) {
        ++good_maps;
        EXPECT_LT(a, 0.0) << "a = " << a << ", b = " << b;
        const double spread = (mapped.col(0).array() - mapped.col(0).mean()).abs().maxCoeff();
        EXPECT_GT(spread, 0.02) << "a = " << a << ", b = " << b;
      }
    }
  }
  EXPECT_EQ(best_constant, 0.0);
  EXPECT_EQ(best_overall, 1.0);
  EXPECT_LT(best_a, 0.0);
  EXPECT_GT(good_maps, 0);
  // The simplest such map: a = -1, b = 1 (s -> 1 - s) maps the learner's support exactly onto the
  // expert's.
  EXPECT_EQ(fraction_in_expert_support(PairMap::invariant(-1.0, 1.0)(learner)), 1.0);
}

}  // namespace
