// A short TD3 run with the library's agent on the cheetah's true reward must carry the torso
// further in +x than the uniformly random policy (bounded: 10000 env steps, 64-unit networks;
// about 10 s in Release). Seeds 3 and 4 with batches 64 and 100 all reached 1.9-4.7 m here.
#include <gtest/gtest.h>

#include <udil/rl/evaluation.hpp>
#include <udil/rl/td3.hpp>

#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

TEST(WalkerTd3, ShortRunBeatsTheRandomPolicyOnDistance) {
  BodySpec spec = Cheetah::spec();
  spec.horizon = 200;  // 10 s episodes keep the test short; the physics is unchanged
  CheetahEnvironment env(spec);

  // The random policy's distance over the evaluation seeds.
  udil::Rng action_rng(99);
  const auto random_policy = [&](const CheetahEnvironment::Observation&) {
    return CheetahEnvironment::Action(udil::random_action(CheetahEnvironment::Action::SizeAtCompileTime, action_rng));
  };
  const udil::Evaluation random = udil::evaluate(env, random_policy, 5, 1000);

  udil::Td3Config config;
  config.actor_hidden = config.critic_hidden = {64, 64};
  config.batch_size = 100;
  config.random_steps = 1000;
  udil::Rng rng(3);
  const udil::Td3<float> agent = udil::train_agent<udil::Td3<float>>(env, config, 10000, rng);
  const auto policy = [&](const CheetahEnvironment::Observation& o) -> CheetahEnvironment::Action {
    return agent.act(o);
  };
  const udil::Evaluation trained = udil::evaluate(env, policy, 5, 1000);

  // Random actions go nowhere (well under 1 m per 10 s); a trained cheetah runs forward.
  EXPECT_LT(std::abs(random.mean), 2.0);
  EXPECT_GT(trained.mean, random.mean + 2.0) << "trained " << trained.mean << " m, random " << random.mean << " m";
}

}  // namespace
