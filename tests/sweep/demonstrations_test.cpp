#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>

#include "sweep/rollout.hpp"

namespace {

using namespace udil::sweep;

// The shipped sets: `udil-sweep demos --count 20 --seed 0 --out-dir examples/sweep/data`.
constexpr int shipped_count = 20;

template <class Body>
std::string shipped_path() {
  return std::string(UDIL_SWEEP_DATA_DIR) + "/" + std::string(Body::name) + "_demos.npz";
}

template <class Body>
class SweepShippedDemos : public ::testing::Test {};
using Bodies = ::testing::Types<Gripper, Shortstick, Mediumstick, Longstick>;
TYPED_TEST_SUITE(SweepShippedDemos, Bodies);

TYPED_TEST(SweepShippedDemos, RegenerateExactly) {
  const udil::Demonstrations shipped = udil::load_demonstrations(shipped_path<TypeParam>());
  const udil::Demonstrations fresh = record_demonstrations<TypeParam>(shipped_count, 0);
  ASSERT_EQ(shipped.trajectories.size(), fresh.trajectories.size());
  for (std::size_t i = 0; i < fresh.trajectories.size(); ++i) {
    const auto& a = shipped.trajectories[i];
    const auto& b = fresh.trajectories[i];
    ASSERT_EQ(a.states.rows(), TypeParam::horizon + 1);
    ASSERT_EQ(a.states.cols(), TypeParam::observation_dim);
    EXPECT_TRUE(a.states == b.states) << "trajectory " << i;  // bit for bit
    EXPECT_TRUE(a.actions == b.actions) << "trajectory " << i;
    EXPECT_TRUE(a.rewards == b.rewards) << "trajectory " << i;
  }
}

// Scores of the scripted experts on a fixed set of TestLayout seeds (measured: see docs/sweep.md).
TEST(SweepExperts, ScoresOnFixedSeeds) {
  EXPECT_GE(scripted_score<Gripper>(20, 0), 0.8);
  EXPECT_GE(scripted_score<Shortstick>(20, 0), 0.95);
  EXPECT_GE(scripted_score<Mediumstick>(20, 0), 0.9);
  EXPECT_GE(scripted_score<Longstick>(20, 0), 0.85);
  // A random policy almost never scores: the experts' scores come from their plans.
  SweepEnvironment<Gripper> env;
  RandomPolicy<Gripper> random(0);
  double random_score = 0.0;
  for (int i = 0; i < 20; ++i) {
    run_episode(env, random, static_cast<std::uint64_t>(i));
    random_score += env.task_metric() / 20;
  }
  EXPECT_LT(random_score, 0.2);
}

// The task-relevant embedding of the scripted experts' demonstrations (paper: the 9 block
// dimensions, x, y and distance to the goal of each block, and none of the robot's own).
const std::vector<Eigen::Index> block_dims = {2, 3, 4, 5, 6, 7, 13, 14, 15};

TEST(SweepEmbedding, GripperDemonstrationsSelectExactlyTheBlockDimensions) {
  const auto demos = udil::load_demonstrations(shipped_path<Gripper>());
  const auto e = udil::find_task_relevant_embedding(demos, {});
  EXPECT_EQ(e.selected, block_dims);
}

TEST(SweepEmbedding, LongstickDemonstrationsSelectExactlyTheBlockDimensions) {
  // 100 demonstrations (the program's default count): with the 20 shipped ones the Longstick's
  // shorter episodes (50 steps) give too few transitions and the selection is noisy
  // (docs/sweep.md).
  const auto demos = record_demonstrations<Longstick>(100, 0);
  const auto e = udil::find_task_relevant_embedding(demos, {});
  EXPECT_EQ(e.selected, block_dims);
}

}  // namespace
