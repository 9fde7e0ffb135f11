#include <gtest/gtest.h>

#include <cmath>

#include <toy/point_mass.hpp>
#include <udil/baselines/goal_distance.hpp>

namespace {

TEST(GoalDistance, GoalIsMeanFinalEmbeddingAndScaleIsInverseMeanStartDistance) {
  Eigen::MatrixXd a(3, 2), b(2, 2);
  a << 3, 0,  //
      1, 1,   //
      0, 1;
  b << 0, -4,  //
      0, -1;
  const udil::GoalDistanceReward r({a, b});
  EXPECT_EQ(r.goal(), Eigen::Vector2d(0, 0));
  // Start distances 3 and 4: scale = 1 / 3.5.
  EXPECT_DOUBLE_EQ(r.scale(), 1.0 / 3.5);
  EXPECT_DOUBLE_EQ(r(Eigen::Vector2d(0, 0)), 0.0);
  EXPECT_DOUBLE_EQ(r(Eigen::Vector2d(3.5, 0)), -1.0);
  EXPECT_DOUBLE_EQ(r(Eigen::Vector2d(0, -7)), -2.0);
  EXPECT_THROW(r(Eigen::Vector3d::Zero()), udil::InvalidArgument);
}

TEST(GoalDistance, FinalSpreadWeightingDividesEachEntryByTheFinalStatesSpread) {
  // Final states (0, 1) and (4, 1): goal (2, 1), sd (2, 0) -> the second entry's sd is floored at
  // 1e-3 * 2, so it weighs 500 and the first 0.5.
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 0, 0,  //
      0, 1;
  b << 4, 2,  //
      4, 1;
  const udil::GoalDistanceReward r({a, b}, {.weighting = udil::GoalWeighting::final_spread});
  EXPECT_EQ(r.goal(), Eigen::Vector2d(2, 1));
  EXPECT_NEAR(r.weights()(0), 0.5, 1e-12);
  EXPECT_NEAR(r.weights()(1), 500.0, 1e-9);
  // Start distances: |(-2, -1) .* w| = sqrt(1 + 250000), |(2, 1) .* w| the same.
  const double start = std::sqrt(1.0 + 250000.0);
  EXPECT_NEAR(r.scale(), 1.0 / start, 1e-12);
  EXPECT_NEAR(r(Eigen::Vector2d(4, 1)), -1.0 / start, 1e-12);
  EXPECT_THROW(udil::GoalDistanceReward({a, a}, {.weighting = udil::GoalWeighting::final_spread}),
               udil::InvalidArgument);
}

TEST(GoalDistance, MedianGoalIgnoresADemonstrationThatEndsShort) {
  // Final states (1, 5), (1.2, 5), (-3, 0): the mean (-0.27, 3.33) lies where no demonstration
  // ends, the median (1, 5) where two do. With four final states the median of a row is the mean
  // of its two middle values.
  auto ending_at = [](double x, double y) {
    Eigen::MatrixXd t(2, 2);
    t << 0, 0,  //
        x, y;
    return t;
  };
  const std::vector<Eigen::MatrixXd> three{ending_at(1, 5), ending_at(1.2, 5), ending_at(-3, 0)};
  const udil::GoalDistanceReward mean(three);
  EXPECT_NEAR(mean.goal()(1), 10.0 / 3.0, 1e-12);
  const udil::GoalDistanceReward median(three, {.goal = udil::GoalStatistic::median});
  EXPECT_EQ(median.goal(), Eigen::Vector2d(1, 5));
  EXPECT_DOUBLE_EQ(median(Eigen::Vector2d(1, 5)), 0.0);
  // Start distances |(1, 5)| each: scale 1 / sqrt(26).
  EXPECT_NEAR(median.scale(), 1.0 / std::sqrt(26.0), 1e-12);
  auto four = three;
  four.push_back(ending_at(2, 6));
  EXPECT_EQ(udil::GoalDistanceReward(four, {.goal = udil::GoalStatistic::median}).goal(),
            Eigen::Vector2d(1.1, 5));
  // final_spread then measures the spread about the median: rms of (0, 0.2, -4) and (0, 0, -5).
  const udil::GoalDistanceReward weighted(
      three, {.goal = udil::GoalStatistic::median, .weighting = udil::GoalWeighting::final_spread});
  EXPECT_NEAR(weighted.weights()(0), 1.0 / std::sqrt((0.04 + 16.0) / 3.0), 1e-12);
  EXPECT_NEAR(weighted.weights()(1), 1.0 / std::sqrt(25.0 / 3.0), 1e-12);
}

TEST(GoalDistance, RejectsUnusableDemonstrations) {
  EXPECT_THROW(udil::GoalDistanceReward({}), udil::InvalidArgument);
  EXPECT_THROW(udil::GoalDistanceReward({Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 3)}),
               udil::InvalidArgument);
  EXPECT_THROW(udil::GoalDistanceReward({Eigen::MatrixXd::Ones(3, 2)}), udil::InvalidArgument);
}

TEST(GoalDistance, EnvironmentRewardsTheEmbeddedNextStateAndKeepsTheMetric) {
  using udil::toy::PointMass;
  // Demonstrations embedded by f = the x coordinate only: goal x = 0.
  Eigen::MatrixXd demo(2, 1);
  demo << 0.8, 0.0;
  const auto embed = [](const PointMass::Observation& s) {
    return Eigen::VectorXd::Constant(1, s.x());
  };
  udil::GoalDistanceEnvironment env(PointMass{}, udil::GoalDistanceReward({demo}), embed);
  static_assert(udil::EnvironmentWithMetric<decltype(env)>);
  const auto start = env.reset(3);
  const auto s = env.step(PointMass::Action(1.0, 1.0));
  EXPECT_DOUBLE_EQ(s.reward, -std::abs(start.x() + 0.1) / 0.8);
  EXPECT_EQ(s.observation, start + PointMass::Observation(0.1, 0.1));
  EXPECT_DOUBLE_EQ(env.task_metric(), env.inner().task_metric());
}

}  // namespace
