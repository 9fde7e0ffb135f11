// Scratch diagnostic (not committed): TD3 on a body's dense reward with the replay buffer seeded
// by N scripted-expert episodes. Usage: prefill_probe BODY N STEPS SEED HIDDEN
#include <udil/rl/evaluation.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/td3.hpp>
#include <udil/rl/dac_learner.hpp>
#include <cstdio>
#include <cstdlib>
#include "sweep/bodies.hpp"
#include "sweep/environment.hpp"
#include "sweep/experts.hpp"
#include "sweep/rollout.hpp"
using namespace udil;
using namespace udil::sweep;
template <class Body>
int probe(int n, std::uint64_t steps, std::uint64_t seed, int hidden, double beta, double sigma) {
  using Env = SweepEnvironment<Body>;
  Env env({.reward = RewardKind::dense});
  Td3Config c = dac_td3_config();
  c.actor_hidden = c.critic_hidden = {hidden, hidden};
  if (const char* g = std::getenv("DISCOUNT")) c.discount = std::atof(g);
  Rng rng(seed);
  Td3<float> agent(env.observation_dim(), env.action_dim(), c, rng);
  ReplayBuffer<float> buffer(env.observation_dim(), env.action_dim(), c.buffer_capacity);
  ScriptedExpert<Body> expert;
  for (int i = 0; i < n; ++i) {
    auto o = env.reset(5000 + i);
    expert.reset();
    for (int k = 0; k < Body::horizon; ++k) {
      auto a = expert.act(env.state());
      auto s = env.step(a);
      buffer.add(o, a, s.reward, s.observation, s.terminated);
      o = s.observation;
    }
  }
  Env eval_env;
  RunCallbacks cb;
  cb.evaluation_interval = 10000;
  cb.on_evaluation = [&](std::uint64_t t) {
    auto e = evaluate(eval_env, [&](const typename Env::Observation& s) { return typename Env::Action(agent.act(s)); }, 20, 1000000);
    std::printf("%llu,%f\n", (unsigned long long)t, e.mean);
    std::fflush(stdout);
  };
  TransitionBatch<float> batch;
  std::uint64_t t = 0;
  const int A = Body::action_dim;
  while (t < steps) {
    Eigen::VectorXd o = env.reset(rng());
    Eigen::VectorXd noise = Eigen::VectorXd::Zero(A);
    bool done = false;
    while (!done && t < steps) {
      for (int j = 0; j < A; ++j) noise(j) = beta * noise(j) + std::sqrt(1 - beta * beta) * sigma * rng.normal();
      Eigen::VectorXd a = t < c.random_steps ? random_action(A, rng) : Eigen::VectorXd((agent.act(o) + noise).cwiseMax(-1.0).cwiseMin(1.0));
      auto s = env.step(typename Env::Action(a));
      buffer.add(o, a, s.reward, s.observation, s.terminated);
      o = s.observation;
      done = s.terminated || s.truncated;
      ++t;
      if (t >= c.random_steps) {
        agent.apply_learning_rate_schedule(t);
        buffer.sample(c.batch_size, rng, batch);
        agent.update(batch, rng);
      }
      if (t % 10000 == 0) cb.on_evaluation(t);
    }
  }
  for (int e = 0; e < 3; ++e) {
    auto o = eval_env.reset(1000000 + e);
    std::printf("episode %d blocks x %.2f %.2f %.2f y %.2f\n", e, o(2), o(4), o(6), o(3));
    for (int k = 0; k < Body::horizon; ++k) {
      auto s = eval_env.step(typename Env::Action(agent.act(o)));
      o = s.observation;
      if (k % 5 == 4)
        std::printf("  t %3d robot %5.2f %5.2f head %5.2f | blocks (%5.2f %5.2f) (%5.2f %5.2f) (%5.2f %5.2f)\n", k + 1, o(0), o(1),
                    std::atan2(-o(9), o(8)), o(2), o(3), o(4), o(5), o(6), o(7));
    }
  }
  return 0;
}
int main(int argc, char** argv) {
  std::string body = argv[1];
  int n = std::atoi(argv[2]);
  std::uint64_t steps = std::strtoull(argv[3], nullptr, 10), seed = std::strtoull(argv[4], nullptr, 10);
  int hidden = std::atoi(argv[5]);
  double beta = std::atof(argv[6]), sigma = std::atof(argv[7]);
  return with_body(body, [&]<class B>() { return probe<B>(n, steps, seed, hidden, beta, sigma); });
}
