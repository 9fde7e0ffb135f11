// ElbowSelector (Kneedle as in kneed): the public reference cases, online mode, options, errors.
#include <udil/stats/elbow.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using udil::Curve;
using udil::Direction;
using udil::ElbowOptions;
using udil::ElbowSelector;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  return Eigen::Map<const Eigen::VectorXd>(v.begin(), static_cast<Eigen::Index>(v.size()));
}
const Eigen::VectorXd x10 = Eigen::VectorXd::LinSpaced(10, 0.0, 9.0);

std::optional<Eigen::Index> knee(const Eigen::VectorXd& x, const Eigen::VectorXd& y, Curve c,
                                 Direction d, bool online = false) {
  return ElbowSelector(
             ElbowOptions{.sensitivity = 1.0, .curve = c, .direction = d, .online = online})
      .find(x, y);
}

TEST(ElbowReference, PaperFigureTwo) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  const Eigen::VectorXd y = (5.0 - 1.0 / (x.array() + 0.1)).matrix();
  const auto k = ElbowSelector().find(x, y);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, 2);
  EXPECT_NEAR(x[*k], 0.2222222222222222, 1e-15);
}

TEST(ElbowReference, FourShapes) {
  EXPECT_EQ(knee(x10, vec({0, 60, 80, 85, 90, 95, 96, 97, 98, 99}), Curve::concave,
                 Direction::increasing),
            2);
  EXPECT_EQ(knee(x10, vec({99, 98, 97, 96, 95, 90, 85, 80, 60, 0}), Curve::concave,
                 Direction::decreasing),
            7);
  EXPECT_EQ(
      knee(x10, vec({1, 2, 3, 4, 5, 10, 15, 20, 40, 100}), Curve::convex, Direction::increasing),
      7);
  EXPECT_EQ(
      knee(x10, vec({100, 40, 20, 15, 10, 5, 4, 3, 2, 1}), Curve::convex, Direction::decreasing),
      2);
}

TEST(ElbowReference, ShortConvexDecreasingHasNoKnee) {
  EXPECT_FALSE(knee(vec({1, 2, 3}), vec({0.90483742, 0.81873075, 0.74081822}), Curve::convex,
                    Direction::decreasing));
}

TEST(Elbow, DefaultOptionsAreKneedsDefaults) {
  const ElbowOptions o;
  EXPECT_EQ(o.sensitivity, 1.0);
  EXPECT_EQ(o.curve, Curve::concave);
  EXPECT_EQ(o.direction, Direction::increasing);
  EXPECT_FALSE(o.online);
  EXPECT_EQ(o.smoothing_degree, 0);
}

TEST(Elbow, FlatOrTinyCurvesHaveNoKnee) {
  EXPECT_FALSE(ElbowSelector().find(x10, Eigen::VectorXd::Constant(10, 3.0)));
  EXPECT_FALSE(ElbowSelector().find(vec({1.0}), vec({2.0})));
  EXPECT_FALSE(ElbowSelector().find(vec({0.0, 1.0}), vec({0.0, 1.0})));
  EXPECT_FALSE(ElbowSelector().find(x10, x10));  // a straight line: the difference curve is flat
}

// Two knees: at x = 2 and, after a plateau and a second rise, at x = 6. Offline stops at the first,
// online returns the last one found.
TEST(Elbow, OnlineModeReturnsTheLastKnee) {
  const Eigen::VectorXd y = vec({0, 40, 60, 61, 62, 63, 95, 97, 98, 99});
  const auto offline = knee(x10, y, Curve::concave, Direction::increasing, false);
  const auto online = knee(x10, y, Curve::concave, Direction::increasing, true);
  ASSERT_TRUE(offline && online);
  EXPECT_EQ(*offline, 2);
  EXPECT_EQ(*online, 6);
}

// Large sensitivity demands a deeper drop: the small bend is then no knee at all.
TEST(Elbow, SensitivityControlsTheDrop) {
  const Eigen::VectorXd y = vec({0, 20, 30, 38, 45, 51, 56, 60, 63, 65});
  EXPECT_TRUE(ElbowSelector(ElbowOptions{.sensitivity = 0.5}).find(x10, y));
  EXPECT_FALSE(ElbowSelector(ElbowOptions{.sensitivity = 10.0}).find(x10, y));
}

// Mirrored indices: the convex-increasing reference read backwards is convex decreasing.
TEST(Elbow, MirroredCasesAreConsistent) {
  const Eigen::VectorXd y = vec({1, 2, 3, 4, 5, 10, 15, 20, 40, 100});
  const Eigen::VectorXd x = vec({0, 1.5, 2, 3.5, 4, 6, 7, 8, 8.5, 9});
  const auto inc = knee(x, y, Curve::convex, Direction::increasing);
  const Eigen::VectorXd xr = (9.0 - x.reverse().array()).matrix();
  const auto dec = knee(xr, y.reverse(), Curve::convex, Direction::decreasing);
  ASSERT_TRUE(inc && dec);
  EXPECT_EQ(*inc, 9 - *dec);
}

TEST(Elbow, PolynomialSmoothingFindsTheKneeOfANoisyCurve) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(40, 0.0, 1.0);
  Eigen::VectorXd y = (1.0 - (-8.0 * x.array()).exp()).matrix();
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += (i % 2 == 0 ? 0.03 : -0.03);
  const Eigen::VectorXd clean = (1.0 - (-8.0 * x.array()).exp()).matrix();
  const auto truth = ElbowSelector().find(x, clean);
  const auto raw = ElbowSelector().find(x, y);
  const auto smooth = ElbowSelector(ElbowOptions{.smoothing_degree = 7}).find(x, y);
  ASSERT_TRUE(truth && raw && smooth);
  // The noise-free knee is where the difference curve of 1 - exp(-8x) peaks, x = ln(8)/8.
  EXPECT_NEAR(x[*truth], std::log(8.0) / 8.0, 1.0 / 39.0);
  // Noise stops the raw walk at an early jitter; the fitted polynomial recovers the knee.
  EXPECT_LT(*raw, *truth - 2);
  EXPECT_EQ(*smooth, *truth);
}

TEST(Elbow, BadInputThrows) {
  EXPECT_THROW(ElbowSelector().find(x10, vec({1, 2})), std::invalid_argument);
  EXPECT_THROW(ElbowSelector().find(vec({0, 1, 1}), vec({0, 1, 2})), std::invalid_argument);
  EXPECT_THROW(ElbowSelector().find(vec({0, 1, 2}), vec({0, std::nan(""), 2})),
               std::invalid_argument);
  EXPECT_THROW(ElbowSelector(ElbowOptions{.sensitivity = -1.0}), std::invalid_argument);
  EXPECT_THROW(ElbowSelector(ElbowOptions{.smoothing_degree = -2}), std::invalid_argument);
}

}  // namespace
