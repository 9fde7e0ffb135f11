// Same seed, same trajectory, bit for bit; different seeds, different starts.
#include <gtest/gtest.h>

#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

template <class Env>
class WalkerDeterminism : public ::testing::Test {};
using Envs = ::testing::Types<HopperEnvironment, Walker2dEnvironment, CheetahEnvironment>;
TYPED_TEST_SUITE(WalkerDeterminism, Envs);

template <class Env>
Eigen::MatrixXd rollout(Env& env, std::uint64_t seed, int steps) {
  udil::Rng rng(seed * 31 + 7);
  Eigen::MatrixXd states(steps + 1, env.observation_dim());
  states.row(0) = env.reset(seed).transpose();
  for (int t = 0; t < steps; ++t) {
    const typename Env::Action a(udil::random_action(Env::Action::SizeAtCompileTime, rng));
    const auto s = env.step(a);
    states.row(t + 1) = s.observation.transpose();
    states(t + 1, 0) += 0.0 * s.reward;
  }
  return states;
}

TYPED_TEST(WalkerDeterminism, SameSeedSameTrajectoryBitForBit) {
  TypeParam a, b;
  const Eigen::MatrixXd first = rollout(a, 42, 400);
  rollout(a, 7, 50);  // an unrelated episode in between must leave no trace
  const Eigen::MatrixXd again = rollout(a, 42, 400);
  const Eigen::MatrixXd other_env = rollout(b, 42, 400);
  EXPECT_EQ(std::memcmp(first.data(), again.data(), sizeof(double) * first.size()), 0);
  EXPECT_EQ(std::memcmp(first.data(), other_env.data(), sizeof(double) * first.size()), 0);
}

TYPED_TEST(WalkerDeterminism, DifferentSeedsStartDifferently) {
  TypeParam env;
  const auto o1 = env.reset(1), o2 = env.reset(2);
  EXPECT_GT((o1 - o2).norm(), 1e-6);
  // The reset noise is small: both starts are near the nominal pose.
  EXPECT_LT((o1 - o2).head(env.layout().position_dim()).cwiseAbs().maxCoeff(), 0.25);
}

}  // namespace
