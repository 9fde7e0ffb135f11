// Throughput of full TD3 updates (twin critics, target networks, delayed actor, minibatch
// sampling from a replay buffer), float, one thread. Last line: `updates_per_second X`.
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/td3.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"TD3 update throughput"};
  Eigen::Index hidden = 256, batch = 256, observation_dim = 17, action_dim = 6;
  long updates = 1000, warmup = 50;
  app.add_option("--hidden", hidden, "width of both hidden layers of actor and critics");
  app.add_option("--batch", batch, "minibatch size");
  app.add_option("--updates", updates, "timed updates");
  app.add_option("--warmup", warmup, "untimed updates before timing");
  app.add_option("--obs", observation_dim, "observation size");
  app.add_option("--act", action_dim, "action size");
  CLI11_PARSE(app, argc, argv);

  udil::Rng rng(0);
  udil::Td3Config config;
  config.actor_hidden = {hidden, hidden};
  config.critic_hidden = {hidden, hidden};
  config.batch_size = batch;
  udil::Td3<float> agent(observation_dim, action_dim, config, rng);
  udil::ReplayBuffer<float> buffer(observation_dim, action_dim, 10000);
  Eigen::VectorXd o(observation_dim), a(action_dim), o2(observation_dim);
  for (int i = 0; i < 10000; ++i) {
    for (auto* v : {&o, &a, &o2})
      for (Eigen::Index k = 0; k < v->size(); ++k) (*v)(k) = rng.uniform(-1, 1);
    buffer.add(o, a, rng.uniform(), o2, false);
  }
  udil::TransitionBatch<float> minibatch;
  const auto one = [&] {
    buffer.sample(batch, rng, minibatch);
    return agent.update(minibatch, rng).critic;
  };
  double sink = 0;
  for (long i = 0; i < warmup; ++i) sink += one();
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < updates; ++i) sink += one();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("udil td3 update: hidden %ld batch %ld obs %ld act %ld, %ld updates in %.3f s (loss sum %.3g)\n",
              static_cast<long>(hidden), static_cast<long>(batch), static_cast<long>(observation_dim),
              static_cast<long>(action_dim), updates, seconds, sink);
  std::printf("updates_per_second %.1f\n", static_cast<double>(updates) / seconds);
}
