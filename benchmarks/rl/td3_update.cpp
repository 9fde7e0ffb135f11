// Throughput of full TD3 updates (twin critics, target networks, delayed actor, minibatch
// sampling from a replay buffer), float, one thread; with --mode dac, full DAC/UDIL updates: one
// discriminator step (batch B + B, gradient penalty), one encoder step to fool it, rewards
// recomputed from D for the TD3 minibatch, one TD3 update (the steps DacLearner takes).
// Timed by the process's CPU time (one thread, so that is the work done; other load on the machine
// inflates it far less than wall time); the wall time is printed too. Last line:
// `updates_per_second X` (timed updates / CPU seconds).
#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/discriminator.hpp>
#include <udil/nn/adam.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/td3.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"TD3 update throughput"};
  Eigen::Index hidden = 256, batch = 256, observation_dim = 17, action_dim = 6;
  long updates = 1000, warmup = 50;
  Eigen::Index embedding_dim = 2;
  std::string mode = "td3";
  app.add_option("--hidden", hidden, "width of both hidden layers of actor and critics");
  app.add_option("--batch", batch, "minibatch size");
  app.add_option("--updates", updates, "timed updates");
  app.add_option("--warmup", warmup, "untimed updates before timing");
  app.add_option("--obs", observation_dim, "observation size");
  app.add_option("--act", action_dim, "action size");
  app.add_option("--mode", mode, "td3: TD3 updates; dac: full DAC/UDIL updates")->check(CLI::IsMember({"td3", "dac"}));
  app.add_option("--embedding", embedding_dim, "expert embedding size (dac)");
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
  udil::TransitionBatch<float> minibatch, learner;
  udil::AffineEncoderConfig encoder_config;
  encoder_config.input_dim = observation_dim;
  encoder_config.output_dim = embedding_dim;
  udil::AffineEncoder<Eigen::Dynamic, float> encoder(encoder_config, rng);
  udil::nn::Adam<float> encoder_adam({}, encoder.parameter_count());
  udil::DiscriminatorConfig d_config;
  d_config.embedding_dim = embedding_dim;
  d_config.hidden = {hidden, hidden};
  udil::Discriminator<> discriminator(d_config, rng);
  const Eigen::MatrixXf expert = Eigen::MatrixXf::Random(2 * embedding_dim, 5000);
  Eigen::MatrixXf expert_batch(2 * embedding_dim, batch), z, z_next, inputs, rewards;
  const bool dac = mode == "dac";
  const auto one = [&] {
    if (dac) {
      buffer.sample(batch, rng, learner);
      for (Eigen::Index j = 0; j < batch; ++j)
        expert_batch.col(j) = expert.col(static_cast<Eigen::Index>(rng.uniform_index(5000)));
      encoder.forward(learner.observations, z);
      encoder.forward(learner.next_observations, z_next);
      udil::stack_transitions(z, z_next, inputs);
      discriminator.update(expert_batch, inputs, rng);
      encoder.zero_gradients();
      udil::add_fooling_gradient(encoder, discriminator, learner.observations, learner.next_observations);
      encoder_adam.step(encoder.parameters(), encoder.gradients());
    }
    buffer.sample(batch, rng, minibatch);
    if (dac) {
      encoder.forward(minibatch.observations, z);
      encoder.forward(minibatch.next_observations, z_next);
      udil::stack_transitions(z, z_next, inputs);
      discriminator.rewards(inputs, udil::RewardForm::airl, rewards);
      minibatch.rewards = rewards;
    }
    return agent.update(minibatch, rng).critic;
  };
  double sink = 0;
  for (long i = 0; i < warmup; ++i) sink += one();
  const auto cpu_seconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  for (long i = 0; i < updates; ++i) sink += one();
  const double cpu = cpu_seconds() - cpu_start;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("udil %s update: hidden %ld batch %ld obs %ld act %ld, %ld updates in %.3f s CPU, %.3f s wall (loss sum %.3g)\n",
              mode.c_str(), static_cast<long>(hidden), static_cast<long>(batch), static_cast<long>(observation_dim),
              static_cast<long>(action_dim), updates, cpu, wall, sink);
  std::printf("updates_per_second %.1f\n", static_cast<double>(updates) / cpu);
}
