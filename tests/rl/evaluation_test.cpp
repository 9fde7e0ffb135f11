#include <gtest/gtest.h>

#include <toy/point_mass.hpp>
#include <udil/rl/evaluation.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

TEST(Evaluation, SummaryHasMeanAndStandardError) {
  const auto e = udil::summarise({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  // sample std = sqrt(5/3), / sqrt(4)
  EXPECT_NEAR(e.standard_error, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
  EXPECT_EQ(udil::summarise({7.0}).standard_error, 0.0);
  EXPECT_THROW(udil::summarise({}), udil::InvalidArgument);
}

TEST(Evaluation, ScoresByTaskMetricWithSeededEpisodes) {
  udil::toy::PointMass env;
  const auto expert = [&](const udil::toy::PointMass::Observation& o) {
    return env.expert_action(o);
  };
  const auto still = [](const udil::toy::PointMass::Observation&) {
    return Eigen::Vector2d::Zero().eval();
  };
  const auto good = udil::evaluate(env, expert, 10, 100);
  const auto bad = udil::evaluate(env, still, 10, 100);
  EXPECT_EQ(good.values.size(), 10u);
  EXPECT_GT(good.mean, 0.95);
  EXPECT_NEAR(bad.mean, 0.0, 1e-12);
  EXPECT_EQ(udil::evaluate(env, expert, 10, 100).values, good.values);
}

TEST(Evaluation, APolicyOfTheObservationAndTheStepGetsEachStepFromZero) {
  udil::toy::PointMass env;
  std::vector<std::int64_t> steps;
  const auto timed = [&](const udil::toy::PointMass::Observation& o, std::int64_t t) {
    steps.push_back(t);
    return env.expert_action(o);
  };
  const auto e = udil::evaluate(env, timed, 2, 100, 3);
  EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 1, 2, 0, 1, 2}));
  EXPECT_EQ(e.values.size(), 2u);
}

}  // namespace
