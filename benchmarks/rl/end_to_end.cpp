// End-to-end training throughput (issue 14): one real, uninterrupted training run of a learner,
// set up by the example programs' own code, timed from the first env call after its warm-up (the
// random-action phase) to its end. Prints env steps per CPU second (CLOCK_PROCESS_CPUTIME_ID; one
// BLAS thread, so that is the work done) and per wall second, and where the time went: inside the
// environment's reset/step, between the steps of an episode, and after an episode's last step
// (for the DAC learners, that episode's discriminator, g and TD3 updates). Evaluation is off.
//   td3-walker  TD3 on the hopper's own reward (udil-walker train-expert's settings)
//   dac-walker  UDIL, hopper from the shipped cheetah demonstrations, learned g
//               (udil-walker-imitate's defaults)
//   dac-sweep   UDIL, Longstick from the Gripper's demonstrations, learned g
//               (udil-sweep-imitate --method udil)
//   goal-sweep  simplified UDIL, goal distance in f (udil-sweep-imitate --method goal)
// The last two lines are `env_steps_per_cpu_second X` and `env_steps_per_wall_second Y`; the
// lines before them (key value) are for benchmarks/rl/run_end_to_end.sh.
#include <CLI/CLI.hpp>

#include "common/allocator.hpp"
#include "common/imitation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <udil/core/environment.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/rl/dac_learner.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/td3.hpp>

#include "sweep/environment.hpp"
#include "sweep/imitation.hpp"
#include "walker/environment.hpp"
#include "walker/imitation.hpp"
#include "walker/training.hpp"

namespace {

// The process's CPU seconds (CLOCK_PROCESS_CPUTIME_ID; a system call, about 1.5 us here).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The timed region's CPU seconds cut at every env call; the three parts add up to the whole.
struct Phases {
  double env = 0.0;            // inside reset and step
  double in_episode = 0.0;     // from a call's return to the next call, within an episode
  double after_episode = 0.0;  // from an episode's last step to the next reset (or the end)
};

// What a stopwatch measured.
struct Timing {
  std::uint64_t steps = 0;                  // env steps in the timed region
  double cpu = 0.0, wall = 0.0;             // seconds
  Phases phases;                            // zero without phases
  double start_wall = 0.0;                  // steady clock at the start
  double start_unix = 0.0, end_unix = 0.0;  // system clock, to line up runs side by side
};

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// `Env` with a stopwatch: timing starts at the first call after `warmup` env steps, so the
// learner's own loop runs unchanged and uninterrupted. With `phases`, every call is cut out of
// the timed region by the CPU clock (two readings per call; main prints their cost).
template <udil::Environment Env>
class Timed {
 public:
  using Observation = typename Env::Observation;
  using Action = typename Env::Action;

  Timed() = default;
  explicit Timed(Env env) : env_(std::move(env)) {}

  Eigen::Index observation_dim() const { return env_.observation_dim(); }
  Eigen::Index action_dim() const { return env_.action_dim(); }
  Observation reset(std::uint64_t seed) {
    enter();
    Observation o = env_.reset(seed);
    leave(false);
    return o;
  }
  udil::Step<Observation> step(const Action& action) {
    enter();
    udil::Step<Observation> s = env_.step(action);
    ++steps_;
    leave(s.terminated || s.truncated);
    return s;
  }
  double task_metric() const requires udil::EnvironmentWithMetric<Env> {
    return env_.task_metric();
  }

  // Times from the first call after `warmup` env steps on; cuts every call out if `phases`.
  void arm(std::uint64_t warmup, bool phases) {
    armed_ = true;
    warmup_ = warmup;
    phases_on_ = phases;
  }
  // Ends the timed region now. Throws if it never started (fewer env steps than the warm-up).
  Timing stop() {
    const double cpu = cpu_seconds(), wall = wall_seconds();
    if (!started_) throw udil::InvalidArgument("end_to_end: the run ended within its warm-up");
    started_ = false;
    if (phases_on_) gap(cpu);
    timing_.steps = steps_ - warmup_;
    timing_.cpu = cpu - start_cpu_;
    timing_.wall = wall - timing_.start_wall;
    timing_.end_unix = unix_seconds();
    return timing_;
  }

 private:
  void gap(double now) {
    (episode_over_ ? timing_.phases.after_episode : timing_.phases.in_episode) += now - last_;
  }
  void enter() {
    if (!started_) {
      if (!armed_ || steps_ < warmup_) return;
      armed_ = false;  // one timed region per run
      started_ = true;
      timing_.start_unix = unix_seconds();
      timing_.start_wall = wall_seconds();
      start_cpu_ = entered_ = cpu_seconds();
      return;
    }
    if (!phases_on_) return;
    entered_ = cpu_seconds();
    gap(entered_);
  }
  void leave(bool episode_over) {
    if (!started_ || !phases_on_) return;
    last_ = cpu_seconds();
    timing_.phases.env += last_ - entered_;
    episode_over_ = episode_over;
  }

  Env env_;
  std::uint64_t steps_ = 0, warmup_ = 0;
  bool armed_ = false, phases_on_ = true, started_ = false, episode_over_ = false;
  double start_cpu_ = 0.0, entered_ = 0.0, last_ = 0.0;  // CPU seconds
  Timing timing_;
};

struct Options {
  std::string learner = "dac-walker";
  int hidden = 256;
  std::uint64_t steps = 5000;
  std::uint64_t seed = 0;
  Eigen::Index batch = 0;  // td3-walker; 0: the shipped experts' choice for the width
  bool phases = true;
};

// What a run reports.
struct RunInfo {
  std::string description;
  std::uint64_t warmup = 0;               // untimed env steps (random actions) before the timing
  std::string update_args;                // the matching td3_update command line
  Eigen::Index discriminator_hidden = 0;  // 0: no discriminator
  double checksum = 0.0;  // sum of the actor's parameters at the end (same seed, same sum)
  Timing timing;
};

// The run settings of udil-*-imitate for the benchmark's seed and width (method: udil).
udil::examples::ImitationRun imitation_run(const Options& o) {
  udil::examples::ImitationRun run;
  run.seed = o.seed;
  run.hidden = o.hidden;
  run.eval_interval = 0;  // DacLearner: never evaluate (training throughput only)
  return run;
}

std::string update_args(const char* mode, int hidden, Eigen::Index batch, Eigen::Index obs,
                        Eigen::Index act, Eigen::Index embedding = 0) {
  std::string s = std::string("--mode ") + mode + " --hidden " + std::to_string(hidden) +
                  " --batch " + std::to_string(batch) + " --obs " + std::to_string(obs) +
                  " --act " + std::to_string(act);
  if (embedding > 0) s += " --embedding " + std::to_string(embedding);
  return s;
}

double actor_sum(const udil::Td3<float>& td3) {
  return td3.actor().parameters().template cast<double>().sum();
}

// A DacLearner as the example programs build it, trained for its warm-up + o.steps env steps.
template <class Env>
RunInfo train_adversarial(const std::vector<Eigen::MatrixXd>& expert, const udil::DacConfig& config,
                          const Options& o, std::string description) {
  udil::DacLearner<Env> learner =
      udil::examples::make_adversarial_learner<Env>(expert, config, imitation_run(o));
  const udil::DacConfig& c = learner.config();
  // td3_update --mode dac draws one batch size for D and for TD3.
  if (c.discriminator_batch != c.td3.batch_size)
    throw udil::InvalidArgument("end_to_end: D's and TD3's batch sizes differ");
  RunInfo info;
  info.description = std::move(description);
  info.warmup = c.td3.random_steps;
  info.update_args =
      update_args("dac", o.hidden, c.td3.batch_size, learner.environment().observation_dim(),
                  learner.environment().action_dim(), expert.front().cols());
  info.discriminator_hidden = c.discriminator.hidden.front();
  learner.environment().arm(info.warmup, o.phases);
  learner.train(info.warmup + o.steps);  // whole episodes: may end up to one episode later
  info.timing = learner.environment().stop();
  info.checksum = actor_sum(learner.td3());
  return info;
}

// TD3 on `env`'s reward for config.random_steps + o.steps env steps, by udil::run_agent as the
// programs train experts and goal-distance learners.
template <class Env>
RunInfo train_td3(Env env, const udil::Td3Config& config, const Options& o,
                  std::string description) {
  udil::Rng rng(o.seed);
  udil::Td3<float> agent(env.observation_dim(), env.action_dim(), config, rng);
  const std::uint64_t total = config.random_steps + o.steps;
  udil::ReplayBuffer<float> buffer(
      env.observation_dim(), env.action_dim(),
      static_cast<Eigen::Index>(std::min<std::uint64_t>(total, config.buffer_capacity)));
  RunInfo info;
  info.description = std::move(description);
  info.warmup = config.random_steps;
  info.update_args =
      update_args("td3", o.hidden, config.batch_size, env.observation_dim(), env.action_dim());
  env.arm(info.warmup, o.phases);
  udil::run_agent(env, agent, buffer, total, rng);
  info.timing = env.stop();
  info.checksum = actor_sum(agent);
  return info;
}

RunInfo run(const Options& o) {
  using namespace udil;
  if (o.learner == "td3-walker") {
    // make_experts.sh: the 64-wide hopper with batch 100 and 5000 random steps, the 256-wide
    // walker with batch 256.
    const Eigen::Index batch = o.batch > 0 ? o.batch : (o.hidden <= 64 ? 100 : 256);
    return train_td3(Timed<walker::HopperEnvironment>(),
                     walker::expert_td3_config({o.hidden, o.hidden}, batch, 5000), o,
                     "TD3 on the hopper's own reward, batch " + std::to_string(batch));
  }
  if (o.learner == "dac-walker") {
    walker::ImitationOptions w;  // udil-walker-imitate's defaults: cheetah -> hopper, elbow
    w.run = imitation_run(o);
    w.demos = std::string(UDIL_WALKER_DATA_DIR) + "/" + w.expert + "_demos.npz";
    const Demonstrations demos = walker::load_expert_demonstrations(w);
    const walker::ExpertEmbedding expert = walker::embed_expert(demos, w);
    std::string names;
    for (const std::string& n : expert.names) names += " " + n;
    return train_adversarial<Timed<walker::HopperEnvironment>>(
        expert.embedded, walker::paper_config(w), o,
        "UDIL, hopper from the cheetah's demonstrations, learned g, embedding" + names);
  }
  // The sweep arena: Longstick from the Gripper's demonstrations.
  const Demonstrations demos =
      load_demonstrations(std::string(UDIL_SWEEP_DATA_DIR) + "/gripper_demos.npz");
  const sweep::ExpertEmbedding expert =
      sweep::embed_expert(demos, {.seed = o.seed}, false, sweep::Longstick::observation_dim);
  const std::string embedding = ", embedding of " + std::to_string(expert.f.output_dim());
  const DacConfig defaults;  // named: GCC 12 misreads a temporary's string as uninitialised
  if (o.learner == "dac-sweep")
    return train_adversarial<Timed<sweep::LongstickEnvironment>>(
        expert.embedded, defaults, o,
        "UDIL, Longstick from the Gripper's demonstrations, learned g" + embedding);
  return train_td3(Timed(sweep::goal_distance_environment(sweep::LongstickEnvironment{}, expert)),
                   examples::imitation_td3_config(imitation_run(o)), o,
                   "goal distance, Longstick from the Gripper's demonstrations" + embedding);
}

}  // namespace

int main(int argc, char** argv) {
  const double program_start = wall_seconds();
  udil::examples::keep_freed_memory_for_reuse();  // as the example programs do
  Options o;
  CLI::App app{"End-to-end training throughput: env steps per CPU and wall second of a real run"};
  app.add_option("--learner", o.learner, "td3-walker, dac-walker, dac-sweep or goal-sweep")
      ->check(CLI::IsMember({"td3-walker", "dac-walker", "dac-sweep", "goal-sweep"}))
      ->capture_default_str();
  app.add_option("--hidden", o.hidden, "width of the two hidden layers of actor and critics")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--steps", o.steps, "timed env steps after the warm-up")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "seed of everything stochastic")->capture_default_str();
  app.add_option("--batch", o.batch,
                 "td3-walker minibatch (default: 100 at width 64 or less, else 256, as "
                 "make_experts.sh trains the hopper and the walker)");
  app.add_flag("!--no-phases", o.phases,
               "do not cut the env calls out of the timed region (no clock readings per call)");
  CLI11_PARSE(app, argc, argv);
  try {
    constexpr int readings = 2000;
    const double first = cpu_seconds();
    for (int i = 1; i < readings; ++i) cpu_seconds();
    const double clock_ns = 1e9 * (cpu_seconds() - first) / readings;

    const RunInfo info = run(o);
    const Timing& t = info.timing;
    const auto steps = static_cast<double>(t.steps);
    const auto us = [&](double seconds) { return 1e6 * seconds / steps; };
    const Phases& p = t.phases;
    std::printf("end_to_end %s: %s; hidden %d, seed %llu\n", o.learner.c_str(),
                info.description.c_str(), o.hidden, static_cast<unsigned long long>(o.seed));
    std::printf("untimed: setup and %llu warm-up env steps, %.2f s wall; evaluation off\n",
                static_cast<unsigned long long>(info.warmup), t.start_wall - program_start);
    std::printf("timed: %llu env steps in %.3f s CPU, %.3f s wall\n",
                static_cast<unsigned long long>(t.steps), t.cpu, t.wall);
    if (o.phases) {
      std::printf("  inside env reset/step        %8.3f s CPU  %8.1f us/step\n", p.env, us(p.env));
      std::printf("  between steps of an episode  %8.3f s CPU  %8.1f us/step\n", p.in_episode,
                  us(p.in_episode));
      std::printf("  after an episode's last step %8.3f s CPU  %8.1f us/step\n", p.after_episode,
                  us(p.after_episode));
      std::printf("  (CPU clock readings: %.0f ns each, two per env call)\n", clock_ns);
    }
    std::printf("td3_update_args %s\n", info.update_args.c_str());
    std::printf("discriminator_hidden %td\n", info.discriminator_hidden);
    std::printf("env_steps %llu\n", static_cast<unsigned long long>(t.steps));
    std::printf("cpu_seconds %.6f\nwall_seconds %.6f\n", t.cpu, t.wall);
    if (o.phases) {
      std::printf("env_cpu_us_per_step %.3f\n", us(p.env));
      std::printf("outside_env_cpu_us_per_step %.3f\n", us(p.in_episode) + us(p.after_episode));
    }
    std::printf("timed_start_unix %.6f\ntimed_end_unix %.6f\n", t.start_unix, t.end_unix);
    std::printf("checksum %.9g\n", info.checksum);
    std::printf("env_steps_per_cpu_second %.1f\n", steps / t.cpu);
    std::printf("env_steps_per_wall_second %.1f\n", steps / t.wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "end_to_end: %s\n", e.what());
    return 1;
  }
  return 0;
}
