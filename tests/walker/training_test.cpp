// EndWhenFallen: the expert-training wrapper ends an episode exactly at the first step that is
// not upright, and otherwise passes the environment's steps through unchanged.
#include <gtest/gtest.h>

#include "walker/training.hpp"

namespace {

using namespace udil::walker;

template <class Env>
class WalkerEndWhenFallen : public ::testing::Test {};
using Envs = ::testing::Types<HopperEnvironment, Walker2dEnvironment, CheetahEnvironment>;
TYPED_TEST_SUITE(WalkerEndWhenFallen, Envs);

TYPED_TEST(WalkerEndWhenFallen, EndsAtTheFirstStepThatIsNotUprightAndChangesNothingElse) {
  TypeParam plain;
  EndWhenFallen<TypeParam> wrapped;
  const BodySpec& spec = plain.spec();
  EXPECT_EQ((plain.reset(5) - wrapped.reset(5)).cwiseAbs().maxCoeff(), 0.0);
  udil::Rng rng(7);
  int ended_at = -1;
  for (int t = 0; t < spec.horizon; ++t) {
    const typename TypeParam::Action a(udil::random_action(TypeParam::Action::SizeAtCompileTime, rng));
    const auto p = plain.step(a);
    const auto w = wrapped.step(a);
    ASSERT_EQ((p.observation - w.observation).cwiseAbs().maxCoeff(), 0.0) << "step " << t;
    ASSERT_EQ(p.reward, w.reward) << "step " << t;
    const bool upright = is_upright(spec.healthy, p.observation(ObservationLayout::torso_height),
                                    p.observation(ObservationLayout::torso_angle));
    ASSERT_EQ(w.terminated, spec.healthy_bonus > 0 && !upright) << "step " << t;
    if (w.terminated) {
      ended_at = t;
      break;
    }
  }
  // Random actions topple hopper and walker within the horizon; the cheetah has no upright test.
  if (spec.healthy_bonus > 0)
    EXPECT_GE(ended_at, 0);
  else
    EXPECT_EQ(ended_at, -1);
  EXPECT_EQ(plain.task_metric(), wrapped.task_metric());
}

}  // namespace
