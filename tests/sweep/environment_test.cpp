#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>
#include <set>

#include "sweep/environment.hpp"
#include "sweep/rollout.hpp"

namespace {

using namespace udil::sweep;

template <class Body>
class SweepBodyTest : public ::testing::Test {};
using Bodies = ::testing::Types<Gripper, Shortstick, Mediumstick, Longstick>;
TYPED_TEST_SUITE(SweepBodyTest, Bodies);

bool inside_arena(const Pose& block) {
  const double half =
      0.5 * arena::block_side * (std::abs(std::cos(block.angle)) + std::abs(std::sin(block.angle)));
  const double tolerance = 0.01;  // Box2D's contact slop, scaled back to arena units, is 0.0005
  return std::abs(block.position.x()) + half <= arena::wall_inner + tolerance &&
         std::abs(block.position.y()) + half <= arena::wall_inner + tolerance;
}

TYPED_TEST(SweepBodyTest, DimensionsAndEpisodeLength) {
  SweepEnvironment<TypeParam> env;
  EXPECT_EQ(env.observation_dim(), TypeParam::has_fingers ? 17 : 16);
  EXPECT_EQ(env.action_dim(), TypeParam::has_fingers ? 3 : 2);
  env.reset(7);
  typename SweepEnvironment<TypeParam>::Action a = SweepEnvironment<TypeParam>::Action::Zero();
  const int expected = std::is_same_v<TypeParam, Longstick> ? 50 : 100;
  for (int t = 1; t <= expected; ++t) {
    const auto s = env.step(a);
    EXPECT_FALSE(s.terminated);
    EXPECT_EQ(s.truncated, t == expected) << "step " << t;
  }
  EXPECT_THROW(env.step(a), udil::InvalidArgument);
  env.reset(7);
  a(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(env.step(a), udil::InvalidArgument);
}

TYPED_TEST(SweepBodyTest, BlocksStayInsideAndSpeedIsBounded) {
  SweepEnvironment<TypeParam> env;
  RandomPolicy<TypeParam> policy(11);
  double max_speed = 0.0, max_move = 0.0;
  int steps = 0;
  for (std::uint64_t episode = 0; steps < 10000; ++episode) {
    env.reset(episode);
    while (env.steps_taken() < TypeParam::horizon && steps < 10000) {
      const ArenaState before = env.state();
      auto action = policy.act(before);
      if (episode % 2 == 1) action(0) = 1.0;  // every other episode drives into walls and blocks
      env.step(action);
      ++steps;
      const ArenaState after = env.state();
      for (const auto& b : after.blocks)
        ASSERT_TRUE(inside_arena(b)) << "block at " << b.position.transpose();
      max_speed = std::max(max_speed, after.robot_velocity.norm());
      max_move = std::max(max_move, (after.robot.position - before.robot.position).norm());
    }
  }
  // a0 is clipped to 0.8 units/s; contacts may add a little (Box2D's solver is not exact).
  EXPECT_LE(max_speed, drive::max_speed * 1.05);
  EXPECT_LE(max_move, drive::max_speed / arena::steps_per_second * 1.05);
  EXPECT_GT(max_speed,
            drive::max_speed * 0.95);  // the bound is reached, so it is the clip that holds
}

TYPED_TEST(SweepBodyTest, ObservationLayoutMatchesTheReference) {
  SweepEnvironment<TypeParam> env({.layout = Layout::demo});
  const auto o = env.reset(0);
  const ArenaState s = env.state();
  EXPECT_NEAR(o(0), arena::robot_start_x, 1e-6);
  EXPECT_NEAR(o(1), arena::robot_start_y, 1e-6);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(o(2 + 2 * i), arena::demo_x[i], 1e-6);
    EXPECT_NEAR(o(3 + 2 * i), 0.0, 1e-6);
    const double d = std::hypot(arena::demo_x[i] - arena::robot_start_x, arena::robot_start_y);
    EXPECT_NEAR(o(10 + i), d / (2 * std::numbers::sqrt2), 1e-6);
    EXPECT_NEAR(o(13 + i), 1.0 / (2 * std::numbers::sqrt2), 1e-6);
  }
  EXPECT_NEAR(o(8), 1.0, 1e-9);  // cos(0)
  EXPECT_NEAR(o(9), 0.0, 1e-9);  // sin(0)
  if constexpr (TypeParam::has_fingers) {
    EXPECT_NEAR(o(16), 1.0, 1e-6);  // fingers start open
  }
  // After moving, the observation still reads the state in the same order.
  typename SweepEnvironment<TypeParam>::Action a = SweepEnvironment<TypeParam>::Action::Zero();
  a(0) = 0.5;
  a(1) = 0.3;
  const auto o2 = env.step(a).observation;
  const ArenaState s2 = env.state();
  EXPECT_EQ(o2(0), s2.robot.position.x());
  EXPECT_EQ(o2(1), s2.robot.position.y());
  EXPECT_EQ(o2(8), std::cos(s2.robot.angle));
  EXPECT_EQ(o2(9), std::sin(s2.robot.angle));
  EXPECT_NE(s2.robot.angle, s.robot.angle);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(o2(2 + 2 * i), s2.blocks[i].position.x());
    EXPECT_EQ(o2(3 + 2 * i), s2.blocks[i].position.y());
    EXPECT_DOUBLE_EQ(o2(10 + i), (s2.robot.position - s2.blocks[i].position).norm() / arena::d_max);
    EXPECT_DOUBLE_EQ(o2(13 + i), std::abs(s2.blocks[i].position.y() - 1.0) / arena::d_max);
  }
}

std::uint64_t hash_trajectory(const udil::Trajectory& t) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the bytes of every observation
  for (Eigen::Index i = 0; i < t.states.size(); ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(t.states.data()[i]);
    for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xff)) * 1099511628211ULL;
  }
  return h;
}

TYPED_TEST(SweepBodyTest, SameSeedSameTrajectoryBitForBit) {
  const auto run = [](std::uint64_t env_seed) {
    SweepEnvironment<TypeParam> env;
    RandomPolicy<TypeParam> policy(5);
    run_episode(env, policy, 99);  // a previous episode must not leak into the next
    return hash_trajectory(run_episode(env, policy, env_seed));
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(SweepArena, LayoutsFollowTheReference) {
  udil::Rng rng(0);
  const auto demo = initial_blocks(Layout::demo, rng);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(demo[i].position, Eigen::Vector2d(arena::demo_x[i], 0.0));
  std::set<double> columns_seen;
  for (int k = 0; k < 200; ++k) {
    const auto blocks = initial_blocks(Layout::test, rng);
    std::set<double> xs;
    for (const auto& b : blocks) {
      EXPECT_EQ(b.position.y(), blocks[0].position.y());  // one shared y
      EXPECT_GE(b.position.y(), -0.1);
      EXPECT_LT(b.position.y(), 0.5);
      EXPECT_EQ(b.angle, 0.0);
      EXPECT_TRUE(std::find(arena::test_x_choices.begin(), arena::test_x_choices.end(),
                            b.position.x()) != arena::test_x_choices.end());
      xs.insert(b.position.x());
      columns_seen.insert(b.position.x());
    }
    EXPECT_EQ(xs.size(), 3u);  // without replacement
  }
  EXPECT_EQ(columns_seen.size(), 4u);
}

TEST(SweepArena, GoalZoneAndRewards) {
  ArenaState s;
  for (int i = 0; i < 3; ++i) s.blocks[i].position = {arena::demo_x[i], 0.0};
  EXPECT_EQ(sparse_reward(s), 0.0);
  EXPECT_DOUBLE_EQ(dense_reward(s), -1.0);
  s.blocks[0].position.y() = 0.867;  // bottom edge at 0.7606: inside
  EXPECT_TRUE(block_in_goal(s.blocks[0]));
  s.blocks[1].position.y() = 0.865;  // bottom edge at 0.7587: outside
  EXPECT_FALSE(block_in_goal(s.blocks[1]));
  EXPECT_DOUBLE_EQ(sparse_reward(s), 1.0 / 3.0);
  // Dense: d = |y - 1| up to 0.88, then 0.
  EXPECT_DOUBLE_EQ(dense_reward(s), -(std::abs(0.867 - 1) + std::abs(0.865 - 1) + 1.0) / 3.0);
  s.blocks[0].position.y() = 0.89;
  EXPECT_DOUBLE_EQ(dense_reward(s), -(std::abs(0.865 - 1) + 1.0) / 3.0);
  // A block turned by 45 degrees needs its corner inside too.
  s.blocks[2].position.y() = 0.9;
  s.blocks[2].angle = std::numbers::pi / 4;
  EXPECT_FALSE(block_in_goal(s.blocks[2]));
  s.blocks[2].angle = 0.0;
  EXPECT_TRUE(block_in_goal(s.blocks[2]));
  EXPECT_DOUBLE_EQ(sparse_reward(s), 2.0 / 3.0);
}

TEST(SweepArena, PushedBlockCountsAsInsideAndRewardsTakeTheirValues) {
  // Demo layout: the middle block at (0, 0) lies straight ahead of the robot at (0, -0.6).
  SweepEnvironment<Shortstick> sparse({.layout = Layout::demo, .reward = RewardKind::sparse});
  SweepEnvironment<Shortstick> dense({.layout = Layout::demo, .reward = RewardKind::dense});
  sparse.reset(0);
  dense.reset(0);
  const SweepEnvironment<Shortstick>::Action forward(1.0, 0.0);
  udil::Step<SweepEnvironment<Shortstick>::Observation> s, d;
  for (int t = 0; t < 20; ++t) {
    s = sparse.step(forward);
    d = dense.step(forward);
  }
  const ArenaState state = sparse.state();
  EXPECT_TRUE(block_in_goal(state.blocks[1])) << state.blocks[1].position.transpose();
  EXPECT_FALSE(block_in_goal(state.blocks[0]));
  EXPECT_EQ(blocks_in_goal(state), 1);
  EXPECT_DOUBLE_EQ(s.reward, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(sparse.task_metric(), 1.0 / 3.0);
  // The untouched blocks are at y = 0 (d = 1 each) and the pushed one is above 0.88 (d = 0).
  EXPECT_GT(state.blocks[1].position.y(), 0.88);
  EXPECT_NEAR(d.reward, -2.0 / 3.0, 1e-6);
  EXPECT_NEAR(s.observation(3 + 2), state.blocks[1].position.y(), 0.0);
}

TEST(SweepArena, GripperFingersFollowA2) {
  SweepEnvironment<Gripper> env({.layout = Layout::demo});
  env.reset(0);
  auto o = env.observation();
  EXPECT_NEAR(o(16), 1.0, 1e-6);  // open at the start
  const SweepEnvironment<Gripper>::Action close(0.0, 0.0, 1.0), open(0.0, 0.0, -1.0),
      half(0.0, 0.0, 0.2);
  for (int t = 0; t < 8; ++t) o = env.step(close).observation;
  EXPECT_LT(o(16), 0.02);
  EXPECT_NEAR(env.state().finger_left, 0.0, 0.01);
  EXPECT_NEAR(env.state().finger_right, 0.0, 0.01);
  for (int t = 0; t < 8; ++t) o = env.step(half).observation;
  // Target pi/8 - 0.2 per finger: opening (pi/8 - 0.2) * 2 / (pi/4).
  EXPECT_NEAR(o(16), (std::numbers::pi / 8 - 0.2) * 2 / (std::numbers::pi / 4), 0.03);
  for (int t = 0; t < 8; ++t) o = env.step(open).observation;
  EXPECT_GT(o(16), 0.98);
  EXPECT_NEAR(env.state().finger_left, std::numbers::pi / 8, 0.01);
  EXPECT_NEAR(env.state().finger_right, -std::numbers::pi / 8, 0.01);
}

TEST(SweepArena, TurnRateSaturates) {
  SweepEnvironment<Shortstick> env({.layout = Layout::demo});
  env.reset(0);
  double previous = 0.0;
  for (int t = 0; t < 3; ++t) env.step(SweepEnvironment<Shortstick>::Action(0.0, 1.0));
  previous = env.state().robot.angle;
  env.step(SweepEnvironment<Shortstick>::Action(0.0, 1.0));
  // At most 2.5 rad/s: 0.3125 rad per env step once up to speed.
  EXPECT_NEAR(env.state().robot.angle - previous, drive::max_turn_rate / arena::steps_per_second,
              0.01);
}

}  // namespace

namespace {

TEST(SweepRollout, ObservationPolicySeesTheObservation) {
  using namespace udil::sweep;
  SweepEnvironment<Shortstick> env({.layout = Layout::demo});
  int calls = 0;
  // Drive forward while the robot is below y = 0.2, then stop: reads the observation's robot y.
  ObservationPolicy<Shortstick, std::function<Eigen::Vector2d(const Eigen::VectorXd&)>> policy(
      [&](const Eigen::VectorXd& o) {
        ++calls;
        EXPECT_EQ(o.size(), 16);
        return Eigen::Vector2d(o(1) < 0.2 ? 1.0 : 0.0, 0.0);
      });
  const udil::Trajectory t = run_episode(env, policy, 0);
  EXPECT_EQ(calls, Shortstick::horizon);
  EXPECT_EQ(t.states.rows(), Shortstick::horizon + 1);
  EXPECT_NEAR(t.states(Shortstick::horizon, 1), 0.2, 0.12);
}

}  // namespace
