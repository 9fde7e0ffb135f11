// The shipped experts and demonstrations (examples/walker/data) load, fit their environments,
// start from the documented reset seeds, and the experts move forward far beyond random actions.
#include <gtest/gtest.h>

#include <udil/io/demonstrations.hpp>

#include "walker/environment.hpp"
#include "walker/expert.hpp"

namespace {

using namespace udil::walker;

template <class Env>
class WalkerShippedData : public ::testing::Test {};
using Envs = ::testing::Types<HopperEnvironment, Walker2dEnvironment, CheetahEnvironment>;
TYPED_TEST_SUITE(WalkerShippedData, Envs);

std::string data_file(const std::string& name) {
  return std::string(UDIL_WALKER_DATA) + "/" + name;
}

TYPED_TEST(WalkerShippedData, DemonstrationsAreTwentyFullEpisodesFromSeedsZeroToNineteen) {
  TypeParam env;
  const udil::Demonstrations demos =
      udil::load_demonstrations(data_file(env.spec().name + "_demos.npz"));
  ASSERT_EQ(demos.trajectories.size(), 20u);
  double total_distance = 0.0, upright = 0.0;
  for (std::size_t i = 0; i < demos.trajectories.size(); ++i) {
    const Eigen::MatrixXd& s = demos.trajectories[i].states;
    ASSERT_EQ(s.rows(), env.spec().horizon + 1);
    ASSERT_EQ(s.cols(), env.observation_dim());
    EXPECT_TRUE(s.allFinite());
    // The first state is the reset observation of seed i (stored as float64: exact).
    const auto first = env.reset(i);
    EXPECT_EQ((s.row(0).transpose() - first).cwiseAbs().maxCoeff(), 0.0) << "trajectory " << i;
    // The expert moved forward in every demonstration.
    const double distance = s(s.rows() - 1, 0) - s(0, 0);
    EXPECT_GT(distance, 1.0) << "trajectory " << i;
    total_distance += distance;
    for (Eigen::Index t = 0; t < s.rows(); ++t)
      upright += is_upright(env.spec().healthy, s(t, ObservationLayout::torso_height),
                            s(t, ObservationLayout::torso_angle));
  }
  // Random actions reach at most a few metres, either way. Measured means: hopper 18.3 m,
  // walker 21.2 m, cheetah 237 m.
  const double expected = env.spec().name == "cheetah" ? 200.0 : 15.0;
  EXPECT_GT(total_distance / 20.0, expected);
  // The walker walks upright (measured: 0.994 of its states); the hopper swims (0.002).
  if (env.spec().name == "walker") {
    EXPECT_GT(upright / (20.0 * static_cast<double>(env.spec().horizon + 1)), 0.9);
  }
}

TYPED_TEST(WalkerShippedData, ExpertMovesForwardFarBeyondRandomActions) {
  TypeParam env;
  const ExpertPolicy expert = ExpertPolicy::load(data_file(env.spec().name + "_expert.ckpt"));
  ASSERT_EQ(expert.observation_dim(), env.observation_dim());
  ASSERT_EQ(expert.action_dim(), env.action_dim());
  auto o = env.reset(0);
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd a = expert.act(o);
    ASSERT_LE(a.cwiseAbs().maxCoeff(), 1.0);
    o = env.step(a).observation;
  }
  // Measured: hopper 1.11 m, walker 1.05 m, cheetah 19.1 m in 100 steps (random actions: at
  // most a few metres in 1000 steps).
  const double expected = env.spec().name == "cheetah" ? 10.0 : 0.6;
  EXPECT_GT(env.task_metric(), expected);
}

TEST(WalkerShippedData, MissingExpertFileIsAFileError) {
  EXPECT_THROW(ExpertPolicy::load(data_file("no_such_expert.ckpt")), udil::FileError);
}

}  // namespace
