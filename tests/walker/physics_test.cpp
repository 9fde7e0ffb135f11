// Physics of the Box2D walkers: rest under zero action, bounded under random action, joint
// limits, no sinking into the ground, reward formula.
#include <gtest/gtest.h>

#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

template <class Env>
class WalkerPhysics : public ::testing::Test {};
using Envs = ::testing::Types<HopperEnvironment, Walker2dEnvironment, CheetahEnvironment>;
TYPED_TEST_SUITE(WalkerPhysics, Envs);

template <class Env>
typename Env::Action random_action(udil::Rng& rng) {
  return typename Env::Action(udil::random_action(Env::Action::SizeAtCompileTime, rng));
}

TYPED_TEST(WalkerPhysics, ZeroActionComesToRest) {
  TypeParam env;
  env.reset(3);
  const ObservationLayout lay = env.layout();
  double max_speed_late = 0.0, max_abs = 0.0;
  for (int t = 0; t < 1000; ++t) {
    const auto s = env.step(TypeParam::Action::Zero());
    ASSERT_TRUE(s.observation.allFinite()) << "step " << t;
    max_abs = std::max(max_abs, s.observation.cwiseAbs().maxCoeff());
    if (t >= 900)
      max_speed_late =
          std::max(max_speed_late, s.observation.tail(lay.position_dim()).cwiseAbs().maxCoeff());
  }
  // At rest: every velocity (m/s, rad/s) tiny over the last 100 steps; nothing flew away.
  EXPECT_LT(max_speed_late, 1e-2);
  EXPECT_LT(max_abs, 50.0);
  EXPECT_LT(std::abs(env.task_metric()), 1.5);  // at most it falls over, about one body length
  EXPECT_GT(env.lowest_point(), -0.02);         // resting on the ground, not sunk into it
}

TYPED_TEST(WalkerPhysics, ContactsGripWithTheLargerFrictionAsInMuJoCo) {
  TypeParam env;
  env.reset(5);
  udil::Rng rng(5);
  int contacts = 0;
  for (int t = 0; t < 300; ++t) {
    env.step(random_action<TypeParam>(rng));
    for (const auto& [link, friction] : env.ground_contacts()) {
      const LinkSpec& l = env.spec().links[static_cast<std::size_t>(link)];
      const double expected = std::max(env.spec().friction, l.friction.value_or(0.0));
      EXPECT_FLOAT_EQ(friction, expected) << l.name << " at step " << t;
      ++contacts;
    }
  }
  EXPECT_GT(contacts, 0);
}

TEST(WalkerPhysics, HopperFootHasHopperXmlFriction) {
  HopperEnvironment env;
  env.reset(0);
  for (int t = 0; t < 50; ++t) env.step(HopperEnvironment::Action::Zero());
  const auto contacts = env.ground_contacts();
  const int foot = static_cast<int>(env.spec().links.size()) - 1;
  ASSERT_TRUE(std::any_of(contacts.begin(), contacts.end(),
                          [&](const auto& c) { return c.first == foot; }));
  for (const auto& [link, friction] : contacts)
    EXPECT_FLOAT_EQ(friction, link == foot ? 2.0 : 0.9) << "link " << link;
}

TYPED_TEST(WalkerPhysics, RandomActionsStayFiniteBoundedAndWithinLimits) {
  TypeParam env;
  const BodySpec& spec = env.spec();
  const ObservationLayout lay = env.layout();
  udil::Rng rng(11);
  for (std::uint64_t episode = 0; episode < 2; ++episode) {
    env.reset(episode);
    double worst_limit = 0.0, lowest = 1e9, max_abs = 0.0;
    for (int t = 0; t < spec.horizon; ++t) {
      const auto s = env.step(random_action<TypeParam>(rng));
      ASSERT_TRUE(s.observation.allFinite() && std::isfinite(s.reward)) << "step " << t;
      EXPECT_FALSE(s.terminated);
      EXPECT_EQ(s.truncated, t == spec.horizon - 1);
      max_abs = std::max(max_abs, s.observation.cwiseAbs().maxCoeff());
      for (int j = 0; j < TypeParam::joint_count; ++j) {
        const LinkSpec& l = spec.links[static_cast<std::size_t>(j) + 1];
        const double q = s.observation(lay.joint_angle(j));
        worst_limit = std::max({worst_limit, l.lower - q, q - l.upper});
      }
      lowest = std::min(lowest, env.lowest_point());
    }
    EXPECT_LT(max_abs, 100.0) << "episode " << episode;
    EXPECT_LT(worst_limit, 0.05) << "a joint left its range by more than 0.05 rad";
    EXPECT_GT(lowest, -0.03) << "the body sank into the ground";
    EXPECT_LT(std::abs(env.task_metric()), 20.0);
  }
}

TYPED_TEST(WalkerPhysics, RewardEqualsItsFormulaOnRecordedSteps) {
  TypeParam env;
  const BodySpec& spec = env.spec();
  udil::Rng rng(5);
  auto before = env.reset(9);
  int upright_steps = 0;
  for (int t = 0; t < 300; ++t) {
    // Actions beyond [-1, 1] are clipped before both the physics and the control cost.
    const typename TypeParam::Action a = 1.5 * random_action<TypeParam>(rng);
    const auto s = env.step(a);
    const double forward = (s.observation(0) - before(0)) / spec.control_step;
    const double h = s.observation(1), angle = s.observation(2);
    const bool upright = h > spec.healthy.min_height && h < spec.healthy.max_height &&
                         std::abs(angle) < spec.healthy.max_angle;
    const double expected = forward -
                            spec.control_cost * a.cwiseMax(-1.0).cwiseMin(1.0).squaredNorm() +
                            (upright ? spec.healthy_bonus : 0.0);
    EXPECT_NEAR(s.reward, expected, 1e-9 * (1.0 + std::abs(expected))) << "step " << t;
    upright_steps += upright;
    before = s.observation;
  }
  if (spec.healthy_bonus > 0.0) {
    EXPECT_GT(upright_steps, 0);
  }
}

TYPED_TEST(WalkerPhysics, TaskMetricIsTorsoDisplacementInX) {
  TypeParam env;
  const double x0 = env.reset(2)(0);
  udil::Rng rng(1);
  typename TypeParam::Observation o;
  for (int t = 0; t < 100; ++t) o = env.step(random_action<TypeParam>(rng)).observation;
  EXPECT_DOUBLE_EQ(env.task_metric(), o(0) - x0);
  EXPECT_NE(env.task_metric(), 0.0);
}

TYPED_TEST(WalkerPhysics, RejectsBadUse) {
  TypeParam env;
  EXPECT_THROW(env.step(TypeParam::Action::Zero()), udil::InvalidArgument);  // before reset
  env.reset(0);
  typename TypeParam::Action a = TypeParam::Action::Zero();
  a(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(env.step(a), udil::InvalidArgument);
  BodySpec spec = env.spec();
  spec.links.pop_back();
  EXPECT_THROW(TypeParam{spec}, udil::InvalidArgument);  // joint count differs from the type
  spec = env.spec();
  spec.links[1].lower = 0.1;  // range must contain the nominal angle
  EXPECT_THROW(TypeParam{spec}, udil::InvalidArgument);
}

TEST(WalkerPhysics, HorizonIsFixedAtOneThousandSteps) {
  HopperEnvironment env;
  env.reset(0);
  int steps = 0;
  bool truncated = false;
  while (!truncated) {
    const auto s =
        env.step(HopperEnvironment::Action::Constant(-1.0));  // falls: still no early end
    EXPECT_FALSE(s.terminated);
    truncated = s.truncated;
    ++steps;
  }
  EXPECT_EQ(steps, 1000);
  EXPECT_THROW(env.step(HopperEnvironment::Action::Zero()), udil::InvalidArgument);
}

TEST(WalkerPhysics, ActuationMovesTheJointTheCommandedWay) {
  // A positive action is a CCW torque on the child: the joint angle must grow from the nominal.
  CheetahEnvironment env;
  BodySpec spec = env.spec();
  spec.reset_position_noise = spec.reset_velocity_noise = 0.0;
  for (int j = 0; j < CheetahEnvironment::joint_count; ++j) {
    CheetahEnvironment e(spec);
    e.reset(0);
    CheetahEnvironment::Action a = CheetahEnvironment::Action::Zero();
    a(j) = 1.0;
    const double q = e.step(a).observation(3 + j);
    CheetahEnvironment::Action b = -a;
    CheetahEnvironment e2(spec);
    e2.reset(0);
    const double q2 = e2.step(b).observation(3 + j);
    EXPECT_GT(q, q2 + 0.01) << "joint " << j;
  }
}

}  // namespace
