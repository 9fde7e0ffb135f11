#include <gtest/gtest.h>

#include <toy/cross_domain_point_mass.hpp>
#include <toy/point_mass.hpp>

namespace {

using udil::toy::CrossDomainPointMass;
using udil::toy::PointMass;

TEST(PointMass, ExpertReachesTheGoalAndEpisodesTruncateAtTheHorizon) {
  PointMass env;
  auto o = env.reset(11);
  const double start = o.norm();
  EXPECT_GE(start, 0.5);
  EXPECT_LE(start, 1.0);
  udil::Step<PointMass::Observation> s;
  double previous = start;
  for (int t = 0; t < 15; ++t) {
    s = env.step(env.expert_action(o));
    o = s.observation;
    EXPECT_LT(o.norm(), previous);  // the expert never stands still
    previous = o.norm();
    EXPECT_EQ(s.truncated, t == 14);
    EXPECT_FALSE(s.terminated);
    EXPECT_DOUBLE_EQ(s.reward, -o.norm());
  }
  EXPECT_LT(o.norm(), 0.05);
  EXPECT_NEAR(env.task_metric(), 1.0 - o.norm() / start, 1e-12);
  EXPECT_GT(env.task_metric(), 0.95);
  // Actions are clipped to [-1, 1] per dimension.
  env.reset(11);
  const PointMass::Observation start_position = PointMass().reset(11);
  const PointMass::Observation moved =
      env.step(PointMass::Action(5.0, -5.0)).observation - start_position;
  EXPECT_NEAR(moved.x(), 0.1, 1e-12);
  EXPECT_NEAR(moved.y(), -0.1, 1e-12);
}

TEST(CrossDomainPointMass, ObservationIsPermutedNegatedScaledWithUncontrollableDistractors) {
  CrossDomainPointMass a, b;
  const auto oa = a.reset(5), ob = b.reset(5);
  EXPECT_EQ(oa, ob);
  const auto p = a.task().position();
  EXPECT_DOUBLE_EQ(oa(0), -2.0 * p.y());
  EXPECT_DOUBLE_EQ(oa(2), 0.5 * p.x());
  for (int t = 0; t < 10; ++t) {
    const auto sa = a.step(Eigen::Vector2d(1, 0));
    const auto sb = b.step(Eigen::Vector2d(-1, 1));
    // Same seed: the distractors agree whatever the actions; the controlled part differs.
    EXPECT_EQ(sa.observation(1), sb.observation(1));
    EXPECT_EQ(sa.observation(3), sb.observation(3));
    EXPECT_NE(sa.observation(2), sb.observation(2));
    EXPECT_DOUBLE_EQ(sa.observation(2), 0.5 * a.task().position().x());
  }
  EXPECT_DOUBLE_EQ(a.task_metric(), a.task().task_metric());
}

}  // namespace
