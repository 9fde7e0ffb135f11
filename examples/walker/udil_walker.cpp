// udil-walker: render, train experts for, and record demonstrations of the planar walkers.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/td3.hpp>
#include <udil/rl/training_log.hpp>

#include "common/allocator.hpp"
#include "common/animation.hpp"
#include "common/body_option.hpp"
#include "common/render.hpp"
#include "common/resume.hpp"
#include "walker/draw.hpp"
#include "walker/environment.hpp"
#include "walker/expert.hpp"
#include "walker/training.hpp"

namespace {

using namespace udil::walker;

/// Who drives the body in a render without an expert.
enum class RenderPolicy { zero, random };

struct RenderOptions {
  std::string body = "hopper";
  RenderPolicy policy = RenderPolicy::random;
  std::string expert;
  std::string out = "walker.gif";
  int steps = 200;
  int frame_every = 2;
  std::uint64_t seed = 0;
};

// Mean return, distance and upright fraction of `policy` over `episodes` deterministic episodes
// (reset seeds base..). Upright is the healthy-bonus test (hopper and walker only).
template <class Env, class Policy>
void report_policy(Env& env, const Policy& policy, int episodes, std::uint64_t base_seed) {
  double total_return = 0.0;
  std::uint64_t upright_steps = 0, steps = 0;
  std::vector<double> distances;
  for (int e = 0; e < episodes; ++e) {
    auto o = env.reset(base_seed + static_cast<std::uint64_t>(e));
    bool done = false;
    while (!done) {
      const auto s = env.step(policy.act(o));
      total_return += s.reward;
      upright_steps += is_upright(env.spec().healthy, s.observation(1), s.observation(2)) ? 1 : 0;
      ++steps;
      o = s.observation;
      done = s.terminated || s.truncated;
    }
    distances.push_back(env.task_metric());
  }
  const udil::Evaluation d = udil::summarise(distances);
  std::printf(
      "%s evaluation over %d episodes (reset seeds %llu..): return %.1f, distance %.2f +- %.2f m",
      env.spec().name.c_str(), episodes, static_cast<unsigned long long>(base_seed),
      total_return / episodes, d.mean, d.standard_error);
  if (env.spec().healthy_bonus > 0)
    std::printf(", upright %.3f of steps",
                static_cast<double>(upright_steps) / static_cast<double>(steps));
  std::printf("\n");
}

struct EvaluateOptions {
  std::string body = "hopper";
  std::string expert;
  int episodes = 5;
  std::uint64_t seed = 1000;
};

template <class Env>
void evaluate(const EvaluateOptions& o) {
  Env env;
  report_policy(env, ExpertPolicy::load(o.expert), o.episodes, o.seed);
}

// A rollout of a simple policy (or an expert), written as a PNG of the last state or an animation.
template <class Env>
void render(const RenderOptions& o) {
  Env env;
  env.reset(o.seed);
  udil::Rng rng(o.seed + 1);
  std::unique_ptr<ExpertPolicy> expert;
  if (!o.expert.empty()) expert = std::make_unique<ExpertPolicy>(ExpertPolicy::load(o.expert));
  const DrawOptions draw;
  std::unique_ptr<udil::examples::AnimationWriter> anim;
  const double seconds_per_frame = env.spec().control_step * o.frame_every;
  const bool png = udil::examples::is_png_path(o.out);
  if (!png)
    anim = std::make_unique<udil::examples::AnimationWriter>(
        o.out, draw.width, draw.height,
        std::max(1, static_cast<int>(std::lround(1.0 / seconds_per_frame))));
  const auto caption = [&](int t) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s  t = %d  x = %.2f m", env.spec().name.c_str(), t,
                  env.task_metric());
    return std::string(buf);
  };
  for (int t = 0; t <= o.steps; ++t) {
    if (anim && t % o.frame_every == 0)
      anim->add_frame(draw_walker(env.spec(), env.link_poses(), draw, caption(t)));
    if (t == o.steps) break;
    typename Env::Action a = Env::Action::Zero();
    if (expert)
      a = expert->act(env.observation());
    else if (o.policy == RenderPolicy::random)
      a = udil::random_action(a.size(), rng);
    env.step(a);
  }
  if (anim) anim->close();
  if (png) draw_walker(env.spec(), env.link_poses(), draw, caption(o.steps)).write_png(o.out);
  std::printf("%s: %d steps of the %s policy, distance %.3f m\n", env.spec().name.c_str(), o.steps,
              expert                             ? "expert"
              : o.policy == RenderPolicy::random ? "random"
                                                 : "zero",
              env.task_metric());
}

struct TrainOptions {
  std::string body = "hopper";
  std::uint64_t steps = 100000;
  std::uint64_t seed = 0;
  std::vector<Eigen::Index> hidden = {256, 256};
  Eigen::Index batch = 256;
  std::uint64_t random_steps = 10000;
  std::string out;
  std::string log;
  std::string snapshot_dir;
  std::uint64_t save_every = 10000;
  int eval_episodes = 5;
  bool end_when_fallen = false;
  std::string checkpoint;
  std::uint64_t checkpoint_interval = 50000;
  bool allow_changed_settings = false;
};

// TD3 on `env` (an Env, or one wrapped so that episodes end when fallen) with `o`'s settings.
template <class Env, class TrainEnv>
void train_expert_on(TrainEnv env, const TrainOptions& o) {
  const udil::Td3Config config = expert_td3_config(o.hidden, o.batch, o.random_steps);
  udil::Rng rng(o.seed);
  udil::Td3<float> agent(env.observation_dim(), env.action_dim(), config, rng);
  // Sampling depends on the stored count only: the capacity need not follow --steps, and a
  // checkpoint also continues into a longer run.
  udil::ReplayBuffer<float> buffer(env.observation_dim(), env.action_dim(), config.buffer_capacity);
  udil::RunSchedule schedule;
  udil::RunObserver observer;
  const std::optional<std::uint64_t> resumed = udil::examples::checkpoint_agent_run(
      o.checkpoint, o.checkpoint_interval, o.steps, agent, buffer, rng, schedule, observer,
      o.allow_changed_settings);
  const std::uint64_t done = resumed.value_or(0);
  std::ofstream log;
  if (!o.log.empty()) {
    // A continued run keeps the episodes logged by its checkpoint.
    const std::vector<std::string> kept =
        resumed ? udil::log_lines_up_to(o.log, done) : std::vector<std::string>{};
    log.open(o.log, std::ios::trunc);
    if (!log) throw udil::FileError(o.log, "cannot open for writing");
    if (kept.empty()) log << "env_steps,return,distance\n";
    for (const std::string& line : kept) log << line << '\n';
    log << std::flush;
  }
  observer.on_episode = [&](std::uint64_t t, double episode_return) {
    std::printf("%s step %llu return %.1f distance %.2f\n", env.spec().name.c_str(),
                static_cast<unsigned long long>(t), episode_return, env.task_metric());
    std::fflush(stdout);
    if (log) log << t << ',' << episode_return << ',' << env.task_metric() << '\n' << std::flush;
  };
  // Snapshots of the actor, so a run stopped early (e.g. by a time budget) still leaves an expert.
  // With a snapshot directory every snapshot is also kept, as <dir>/<body>_<steps>.ckpt, so the
  // best one can be chosen afterwards (TD3's final actor is not always its best).
  schedule.evaluation_interval = o.out.empty() && o.snapshot_dir.empty() ? 0 : o.save_every;
  observer.on_evaluation = [&](std::uint64_t t) {
    const ExpertPolicy snapshot(agent.actor());
    if (!o.out.empty()) snapshot.save(o.out);
    if (!o.snapshot_dir.empty())
      snapshot.save(o.snapshot_dir + "/" + env.spec().name + "_" + std::to_string(t) + ".ckpt");
  };
  udil::run_agent(env, agent, buffer, o.steps - done, rng, schedule, observer, done);
  const ExpertPolicy expert(agent.actor());
  if (!o.out.empty()) expert.save(o.out);
  Env eval_env;
  report_policy(eval_env, expert, o.eval_episodes, 1000);
}

// Trains a TD3 expert on the true reward; logs every episode; evaluates the deterministic policy
// on the unwrapped (fixed-horizon) environment.
template <class Env>
void train_expert(const TrainOptions& o) {
  if (o.end_when_fallen)
    train_expert_on<Env>(EndWhenFallen<Env>(), o);
  else
    train_expert_on<Env>(Env(), o);
}

struct DemoOptions {
  std::string body = "hopper";
  std::string expert;
  std::string out;
  int count = 20;
  std::uint64_t seed = 0;
};

// Records `count` full-horizon expert trajectories (states only: the initial observation and the
// 1000 that follow) with reset seeds seed, seed + 1, ...
template <class Env>
void record_demos(const DemoOptions& o) {
  Env env;
  const ExpertPolicy expert = ExpertPolicy::load(o.expert);
  udil::Demonstrations demos;
  demos.source = env.spec().name + " expert " + o.expert;
  std::vector<double> distances;
  for (int e = 0; e < o.count; ++e) {
    udil::Trajectory tr;
    tr.states.resize(env.spec().horizon + 1, env.observation_dim());
    auto obs = env.reset(o.seed + static_cast<std::uint64_t>(e));
    tr.states.row(0) = obs.transpose();
    for (int t = 0; t < env.spec().horizon; ++t) {
      obs = env.step(expert.act(obs)).observation;
      tr.states.row(t + 1) = obs.transpose();
    }
    distances.push_back(env.task_metric());
    demos.trajectories.push_back(std::move(tr));
  }
  udil::save_demonstrations(o.out, demos);
  const udil::Evaluation d = udil::summarise(distances);
  std::printf("%s: %d demonstrations to %s, distance %.2f +- %.2f m\n", env.spec().name.c_str(),
              o.count, o.out.c_str(), d.mean, d.standard_error);
}

struct EmbeddingCommandOptions {
  std::string body = "hopper";
  std::string demos;
};

// The task-relevant embedding of a demonstration set: per-dimension MI (named) and the selection.
template <class Env>
void embedding(const EmbeddingCommandOptions& o) {
  const Env env;
  const std::vector<std::string> names = observation_names(env.spec());
  const udil::Demonstrations demos = udil::load_demonstrations(o.demos);
  if (demos.state_dim() != env.observation_dim())
    throw udil::InvalidArgument(o.demos + ": states of dimension " +
                                std::to_string(demos.state_dim()) + ", the " + env.spec().name +
                                " observes " + std::to_string(env.observation_dim()));
  const udil::TaskRelevantEmbedding r = udil::find_task_relevant_embedding(demos);
  std::printf("%s: MI per dimension (nats), by decreasing MI\n", env.spec().name.c_str());
  for (Eigen::Index d : r.order)
    std::printf("  %2ld %-28s %.4f\n", static_cast<long>(d),
                names[static_cast<std::size_t>(d)].c_str(), r.mi(d));
  std::printf("elbow: %s\nselected:", r.elbow ? std::to_string(*r.elbow).c_str() : "none");
  for (Eigen::Index d : r.selected) std::printf(" %s", names[static_cast<std::size_t>(d)].c_str());
  std::printf("\n");
}

// Calls f.template operator()<Env>() for the environment of the body named `body`.
template <class F>
void with_environment(const std::string& body, F&& f) {
  with_body(body, [&]<class Body>() { f.template operator()<PlanarEnvironment<Body>>(); });
}

}  // namespace

int main(int argc, char** argv) {
  udil::examples::keep_freed_memory_for_reuse();
  CLI::App app{"udil-walker: the planar walker family (hopper, walker, cheetah) on Box2D"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows every default

  RenderOptions render_options;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Roll out a zero or random policy or an expert; write a PNG or a GIF/MP4");
  udil::examples::add_body_option(*render_cmd, "--body", render_options.body, body_names, "body");
  render_cmd->add_option("--policy", render_options.policy, "zero or random")
      ->transform(CLI::CheckedTransformer(std::map<std::string, RenderPolicy>{
          {"zero", RenderPolicy::zero}, {"random", RenderPolicy::random}}))
      ->default_str("random");
  render_cmd->add_option("--out", render_options.out,
                         "file ending in .png (the last state), .gif or .mp4 (ffmpeg)");
  render_cmd->add_option("--steps", render_options.steps, "env steps")->check(CLI::Range(0, 1000));
  render_cmd
      ->add_option("--frame-every", render_options.frame_every, "env steps per animation frame")
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--seed", render_options.seed, "reset and policy seed");

  render_cmd->add_option("--expert", render_options.expert, "expert file (overrides --policy)");

  TrainOptions train_options;
  CLI::App* train_cmd = app.add_subcommand("train-expert", "Train a TD3 expert on the true reward");
  udil::examples::add_body_option(*train_cmd, "--body", train_options.body, body_names, "body");
  train_cmd->add_option("--steps", train_options.steps, "env steps of training");
  train_cmd->add_option("--seed", train_options.seed, "seed of networks, exploration and resets");
  train_cmd->add_option("--hidden", train_options.hidden, "hidden widths of actor and critics");
  train_cmd->add_option("--batch", train_options.batch, "minibatch size");
  train_cmd->add_option("--random-steps", train_options.random_steps,
                        "initial uniformly random env steps");
  train_cmd->add_option("--out", train_options.out, "expert file to write (actor only)");
  train_cmd->add_option("--save-every", train_options.save_every,
                        "env steps between snapshots of the expert file");
  train_cmd
      ->add_option("--snapshot-dir", train_options.snapshot_dir,
                   "existing directory to keep every snapshot in")
      ->check(CLI::ExistingDirectory);
  train_cmd->add_option("--log", train_options.log,
                        "CSV of env_steps, return, distance per episode");
  train_cmd->add_flag(
      "--end-when-fallen", train_options.end_when_fallen,
      "training episodes end when the torso is not upright (Gym's termination; hopper, walker)");
  train_cmd->add_option("--eval-episodes", train_options.eval_episodes, "final evaluation episodes")
      ->check(CLI::PositiveNumber);
  train_cmd->add_option(
      "--checkpoint", train_options.checkpoint,
      "save the whole run (networks, optimisers, replay buffer, generator) here every "
      "--checkpoint-interval env steps, and continue from it if it exists (the --log "
      "keeps its episodes up to it)");
  train_cmd
      ->add_option("--checkpoint-interval", train_options.checkpoint_interval,
                   "env steps between checkpoints (taken at the next episode end)")
      ->check(CLI::PositiveNumber);
  train_cmd->add_flag("--allow-changed-settings", train_options.allow_changed_settings,
                      "continue a --checkpoint written under other TD3 settings (e.g. another "
                      "--batch) under this run's, listing the changes; without it such a "
                      "checkpoint is refused");

  EvaluateOptions evaluate_options;
  CLI::App* evaluate_cmd =
      app.add_subcommand("evaluate", "Return, distance and upright fraction of an expert");
  udil::examples::add_body_option(*evaluate_cmd, "--body", evaluate_options.body, body_names,
                                  "body");
  evaluate_cmd->add_option("--expert", evaluate_options.expert, "expert file from train-expert")
      ->required();
  evaluate_cmd->add_option("--episodes", evaluate_options.episodes, "episodes")
      ->check(CLI::PositiveNumber);
  evaluate_cmd->add_option("--seed", evaluate_options.seed,
                           "reset seed of the first episode (train-expert evaluates from 1000)");

  DemoOptions demo_options;
  CLI::App* demos_cmd =
      app.add_subcommand("demos", "Record expert demonstrations (states only, .npz)");
  udil::examples::add_body_option(*demos_cmd, "--body", demo_options.body, body_names, "body");
  demos_cmd->add_option("--expert", demo_options.expert, "expert file from train-expert")
      ->required();
  demos_cmd->add_option("--out", demo_options.out, "demonstrations file (.npz)")->required();
  demos_cmd->add_option("--count", demo_options.count, "trajectories")->check(CLI::PositiveNumber);
  demos_cmd->add_option("--seed", demo_options.seed, "reset seed of the first trajectory");

  EmbeddingCommandOptions embedding_options;
  CLI::App* embedding_cmd =
      app.add_subcommand("embedding", "Task-relevant embedding of a demonstration set");
  udil::examples::add_body_option(*embedding_cmd, "--body", embedding_options.body, body_names,
                                  "body");
  embedding_cmd->add_option("--demos", embedding_options.demos, "demonstrations file")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*render_cmd)
      with_environment(render_options.body, [&]<class Env>() { render<Env>(render_options); });
    else if (*train_cmd)
      with_environment(train_options.body, [&]<class Env>() { train_expert<Env>(train_options); });
    else if (*evaluate_cmd)
      with_environment(evaluate_options.body,
                       [&]<class Env>() { evaluate<Env>(evaluate_options); });
    else if (*demos_cmd)
      with_environment(demo_options.body, [&]<class Env>() { record_demos<Env>(demo_options); });
    else if (*embedding_cmd)
      with_environment(embedding_options.body,
                       [&]<class Env>() { embedding<Env>(embedding_options); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-walker: %s\n", e.what());
    return 1;
  }
  return 0;
}
