// The observation layout: sizes, names, positions consistent with the link poses, velocities
// consistent with the positions' finite differences.
#include <gtest/gtest.h>

#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

template <class Env>
class WalkerObservation : public ::testing::Test {};
using Envs = ::testing::Types<HopperEnvironment, Walker2dEnvironment, CheetahEnvironment>;
TYPED_TEST_SUITE(WalkerObservation, Envs);

TEST(WalkerObservation, DimensionsAreThoseOfTheIssue) {
  EXPECT_EQ(HopperEnvironment{}.observation_dim(), 12);
  EXPECT_EQ(HopperEnvironment{}.action_dim(), 3);
  EXPECT_EQ(Walker2dEnvironment{}.observation_dim(), 18);
  EXPECT_EQ(Walker2dEnvironment{}.action_dim(), 6);
  EXPECT_EQ(CheetahEnvironment{}.observation_dim(), 18);
  EXPECT_EQ(CheetahEnvironment{}.action_dim(), 6);
}

TEST(WalkerObservation, NamesFollowTheLayout) {
  const auto names = observation_names(Hopper::spec());
  const std::vector<std::string> expected = {
      "torso_x", "torso_height", "torso_angle", "thigh_angle", "leg_angle", "foot_angle",
      "torso_x_velocity", "torso_height_velocity", "torso_angle_velocity", "thigh_angle_velocity",
      "leg_angle_velocity", "foot_angle_velocity"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(observation_names(Cheetah::spec())[8], "ffoot_angle");
}

TEST(WalkerObservation, SameKindSupportPairsPositionsWithPositionsAndVelocitiesWithVelocities) {
  const auto walker = observation_names(Walker2d::spec());
  EXPECT_FALSE(is_velocity_name("torso_x"));
  EXPECT_TRUE(is_velocity_name("torso_x_velocity"));
  EXPECT_FALSE(is_velocity_name("_velocit"));
  const auto support = same_kind_support(walker, {"torso_x", "thigh_angle_velocity"});
  ASSERT_EQ(support.rows(), 2);
  ASSERT_EQ(support.cols(), 18);
  // The walker's 9 positions and angles come first, then their 9 velocities.
  EXPECT_EQ(support.row(0).head(9).count(), 9);
  EXPECT_EQ(support.row(0).tail(9).count(), 0);
  EXPECT_EQ(support.row(1).head(9).count(), 0);
  EXPECT_EQ(support.row(1).tail(9).count(), 9);
}

TEST(WalkerObservation, NominalPoseMatchesTheClassicModel) {
  // Without reset noise the torso starts where the classic models put it, joints at 0.
  BodySpec spec = Hopper::spec();
  spec.reset_position_noise = spec.reset_velocity_noise = 0.0;
  HopperEnvironment env(spec);
  const auto o = env.reset(0);
  EXPECT_NEAR(o(0), 0.0, 1e-6);
  EXPECT_NEAR(o(1), 1.25, 1e-6);
  EXPECT_NEAR(o.segment(2, 4).norm(), 0.0, 1e-6);
  EXPECT_NEAR(o.tail(6).norm(), 0.0, 1e-6);
  // Hopper foot capsule bottom is 0.04 above the ground in hopper.xml.
  EXPECT_NEAR(env.lowest_point(), 0.04, 1e-5);
  BodySpec cheetah = Cheetah::spec();
  cheetah.reset_position_noise = cheetah.reset_velocity_noise = 0.0;
  CheetahEnvironment c(cheetah);
  EXPECT_NEAR(c.reset(0)(1), 0.7, 1e-6);
}

TYPED_TEST(WalkerObservation, PositionsAgreeWithTheLinkPoses) {
  TypeParam env;
  const BodySpec& spec = env.spec();
  udil::Rng rng(4);
  env.reset(4);
  for (int t = 0; t < 200; ++t) {
    const typename TypeParam::Action a(udil::random_action(TypeParam::Action::SizeAtCompileTime, rng));
    const auto o = env.step(a).observation;
    if (t % 50 != 49) continue;
    // Forward kinematics from the observation must reproduce Box2D's link poses (joints hold).
    const Eigen::VectorXd q = o.segment(3, TypeParam::joint_count);
    const auto fk = forward_kinematics(spec, o(0), o(1), o(2), q);
    const auto sim = env.link_poses();
    for (std::size_t i = 0; i < fk.size(); ++i) {
      EXPECT_LT((fk[i].origin - sim[i].origin).norm(), 0.03) << spec.links[i].name << " t " << t;
      EXPECT_NEAR(fk[i].angle, sim[i].angle, 1e-4) << spec.links[i].name << " t " << t;
    }
  }
}

TYPED_TEST(WalkerObservation, VelocitiesAreTheRatesOfThePositions) {
  // One Box2D step per env step: Box2D moves positions by dt times the new velocities, so the rate
  // of every position coordinate must match its velocity entry (up to the solver's position
  // corrections at contacts and limits).
  BodySpec spec = TypeParam{}.spec();
  spec.control_step /= spec.substeps;
  spec.substeps = 1;
  TypeParam env(spec);
  const ObservationLayout lay = env.layout();
  udil::Rng rng(8);
  auto prev = env.reset(6);
  double worst = 0.0, scale = 0.0;
  for (int t = 0; t < 300; ++t) {
    typename TypeParam::Action a;
    for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = rng.uniform(-0.3, 0.3);
    const auto o = env.step(a).observation;
    for (int i = 0; i < lay.position_dim(); ++i) {
      const double rate = (o(i) - prev(i)) / spec.control_step;
      worst = std::max(worst, std::abs(rate - o(lay.velocity(i))));
      scale = std::max(scale, std::abs(rate));
    }
    prev = o;
  }
  EXPECT_GT(scale, 0.1);  // something moved
  EXPECT_LT(worst, 0.1 * scale + 0.05);
}

}  // namespace
