// udil-sweep-imitate: cross-domain imitation on the sweep arena. A learner body learns SweepToTop
// from another body's states-only demonstrations, by UDIL, its ablations, the goal-distance
// baselines or GWIL, and reports the task score (fraction of blocks in the goal zone at the
// episode's end).
#include <CLI/CLI.hpp>

#include "common/adversarial_options.hpp"
#include "common/allocator.hpp"
#include "common/body_option.hpp"
#include "common/embedding_option.hpp"
#include "common/imitation.hpp"
#include "common/resume.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <udil/baselines/goal_distance.hpp>
#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/rl/sac.hpp>
#include <udil/rl/td3.hpp>

#include "sweep/environment.hpp"
#include "sweep/imitation.hpp"

namespace {

using namespace udil::sweep;

using udil::examples::Method;

enum class Agent { td3, sac };

// Which learner entries each of g's embedding entries may weigh (DacConfig::encoder_support).
enum class EncoderSupport {
  all,          // every one (the paper)
  embedded,     // those at f's indices: the learner's counterparts of the embedded entries
  counterpart,  // only its own counterpart, the learner's entry at f's index for it
};

struct Options {
  std::string expert = "gripper";
  std::string learner = "longstick";
  std::string demos;         // default: the shipped set of the expert body
  Agent agent = Agent::td3;  // policy learner of the goal and reward methods
  udil::examples::ImitationRun run;
  udil::GoalDistanceOptions goal;
  udil::EmbeddingOptions embedding;  // its size (the seed is the run's)
  udil::examples::AdversarialOptions adversarial;  // D and g of the udil methods (DAC's defaults)
  bool encoder_from_oracle = false;  // --method udil: g trainable, started at the oracle's map
  EncoderSupport encoder_support = EncoderSupport::all;  // --method udil, udil-states
};

// `Agent` (TD3 or SAC) on `env`'s reward, evaluated on the task score of a fresh arena of the
// learner's body; checkpointed and continued from its checkpoint like the other learners.
template <class Env, class Agent, class TrainEnv>
void train_agent(TrainEnv env, const typename Agent::Config& config,
                 const udil::examples::ImitationRun& run) {
  udil::Rng rng(run.seed);
  Agent agent(env.observation_dim(), env.action_dim(), config, rng);
  // Its capacity does not depend on --steps, so a checkpoint also continues into a longer run.
  udil::ReplayBuffer<float> buffer(env.observation_dim(), env.action_dim(), config.buffer_capacity);
  udil::RunSchedule schedule;
  udil::RunObserver observer;
  const std::optional<std::uint64_t> resumed = udil::examples::checkpoint_agent_run(
      run.checkpoint, run.checkpoint_interval, run.steps, agent, buffer, rng, schedule, observer,
      run.allow_changed_settings);
  const std::uint64_t done = resumed.value_or(0);
  udil::examples::CurveReport report(run.csv, "score", run.steps, resumed);
  Env eval_env;
  const auto evaluate = [&](std::uint64_t steps) {
    report(
        steps,
        udil::evaluate(
            eval_env,
            [&](const typename Env::Observation& s) { return typename Env::Action(agent.act(s)); },
            run.eval_episodes, run.eval_seed),
        // The networks' size: it moves with every update, so two runs that train alike agree.
        {{"actor_weight_norm", static_cast<double>(agent.actor().parameters().norm())},
         {"critic_weight_norm", static_cast<double>(agent.critic1().parameters().norm())}});
  };
  schedule.evaluation_interval = run.eval_interval;
  observer.on_evaluation = evaluate;
  udil::run_agent(env, agent, buffer, run.steps - done, rng, schedule, observer, done);
  if (run.steps % run.eval_interval != 0) evaluate(run.steps);
}

// The goal and reward methods' policy learner, as --agent says.
template <class Env, class TrainEnv>
void train(TrainEnv env, const Options& o) {
  if (o.agent == Agent::sac)
    train_agent<Env, udil::Sac<float>>(std::move(env), udil::examples::imitation_sac_config(o.run),
                                       o.run);
  else
    train_agent<Env, udil::Td3<float>>(std::move(env), udil::examples::imitation_td3_config(o.run),
                                       o.run);
}

template <class Env>
int run(const Options& o) {
  const udil::examples::ImitationRun& run = o.run;
  const udil::Demonstrations demos = udil::load_demonstrations(o.demos);
  Env probe;
  const Eigen::Index learner_dim = probe.observation_dim();

  // Part 1: what matters, from the expert's demonstrations alone.
  udil::EmbeddingOptions embedding = o.embedding;
  embedding.seed = run.seed;
  const ExpertEmbedding expert =
      embed_expert(demos, embedding, run.method == Method::goal_full, learner_dim);
  const udil::ExpertEncoder& f = expert.f;
  std::printf("expert %s: %zu demonstrations, embedding of %td dimensions:", o.expert.c_str(),
              demos.trajectories.size(), f.output_dim());
  for (const Eigen::Index d : f.dims()) std::printf(" %td", d);
  std::printf("\nlearner %s, method %s, %llu env steps, seed %llu\n", o.learner.c_str(),
              udil::examples::method_name(run.method).c_str(),
              static_cast<unsigned long long>(run.steps),
              static_cast<unsigned long long>(run.seed));
  if (run.method == Method::goal || run.method == Method::goal_full) {
    // Simplified UDIL (goal distance in f) or the XIRL-style baseline on the shared full state.
    udil::examples::refuse_several_starts(run, "a goal distance has no D and no g");
    train<Env>(goal_distance_environment(Env{}, expert, o.goal), o);
  } else if (run.method == Method::reward || run.method == Method::reward_dense) {
    // The ceiling: the same policy learner on the arena's own reward.
    udil::examples::refuse_several_starts(run, "the arena's reward has no D and no g");
    train<Env>(
        Env({.reward = run.method == Method::reward ? RewardKind::sparse : RewardKind::dense}), o);
  } else if (run.method == Method::gwil) {
    udil::examples::run_gwil<Env>(demos.trajectories.front().states, Env::horizon, run, "score");
  } else {
    udil::DacConfig config = o.adversarial.resolve();
    config.learner_horizon = static_cast<std::uint64_t>(Env::horizon);  // Longstick 50, others 100
    // The oracle g: the learner's own entries at f's (the bodies share the blocks' layout).
    using Encoder = udil::AffineEncoder<Eigen::Dynamic, float>;
    const std::vector<Eigen::Index> counterparts = shared_layout_encoder(learner_dim, f).dims();
    // The goal methods' knowledge that f's indices name the learner's entries too: embedding
    // entry k may weigh all of those entries, or only the one at f's k-th index.
    if (o.encoder_support != EncoderSupport::all) {
      config.encoder_support.setConstant(f.output_dim(), learner_dim, false);
      for (std::size_t k = 0; k < counterparts.size(); ++k)
        for (std::size_t j = 0; j < counterparts.size(); ++j)
          if (o.encoder_support == EncoderSupport::embedded || j == k)
            config.encoder_support(static_cast<Eigen::Index>(k), counterparts[j]) = true;
    }
    std::optional<Encoder> g;
    if (run.method == Method::udil_oracle) g = Encoder::selection(learner_dim, counterparts);
    if (o.encoder_from_oracle) {
      // Does training keep g at the true map, or leave it for another that fools D as well?
      udil::Rng rng(run.seed);
      g.emplace(udil::encoder_config(config, learner_dim, f.output_dim()), rng);
      g->set_weights(Encoder::selection(learner_dim, counterparts).weights());
    }
    udil::examples::run_adversarial<Env>(expert.embedded, config, run, "score", {}, std::move(g));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  udil::examples::keep_freed_memory_for_reuse();
  Options o;
  CLI::App app{
      "Cross-domain imitation on the sweep arena: learn from another body's demonstrations"};
  udil::examples::add_body_option(app, "--expert", o.expert, body_names, "body that demonstrated");
  udil::examples::add_body_option(app, "--learner", o.learner, body_names, "body that learns");
  udil::examples::add_method_option(
      app, o.run.method,
      {"udil", "udil-frozen-g", "udil-states", "udil-oracle", "goal", "goal-full", "gwil",
       "reward", "reward-dense"},
      "udil (learned g), udil-frozen-g, udil-states (D on single states), udil-oracle (g fixed to "
      "the learner's own entries at f's: the bodies share the blocks' layout), goal (simplified UDIL: "
      "goal distance in f), goal-full (goal distance in the full shared state), gwil "
      "(Gromov-Wasserstein imitation from the first demonstration, full states); reward and "
      "reward-dense train on the arena's own sparse or dense reward (no imitation: the ceiling)");
  app.add_option("--demos", o.demos,
                 "expert demonstrations (default: the shipped set of --expert)");
  udil::examples::add_embedding_option(app, o.embedding);
  udil::examples::add_run_options(app, o.run);
  udil::examples::add_adversarial_options(app, o.adversarial);
  app.add_flag("--encoder-from-oracle", o.encoder_from_oracle,
               "--method udil: g is learned but starts at the oracle's map (the Longstick's own "
               "entries at f's dimensions), to see whether training keeps it; needs raw g inputs "
               "and a range that holds 0 and 1 inside (symmetric)");
  app.add_option("--encoder-support", o.encoder_support,
                 "--method udil, udil-states: which learner entries each embedding entry of g may "
                 "weigh: all (the paper), embedded (the learner's entries at f's indices, which "
                 "the bodies' shared layout makes the blocks'), counterpart (only the one at its "
                 "own index: g learns a scale per entry, and an offset with --encoder-bias)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, EncoderSupport>{
          {"all", EncoderSupport::all},
          {"embedded", EncoderSupport::embedded},
          {"counterpart", EncoderSupport::counterpart}}))
      ->default_str("all");
  app.add_option("--agent", o.agent,
                 "policy learner of the goal and reward methods: td3 (DAC's settings) or sac "
                 "(XIRL's learner; batch 256, Adam 3e-4)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Agent>{{"td3", Agent::td3}, {"sac", Agent::sac}}))
      ->default_str("td3");
  app.add_option("--goal", o.goal.goal,
                 "goal methods: the goal among the demonstrations' final embedded states, their "
                 "mean (XIRL) or their median (robust to demonstrations that end short)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, udil::GoalStatistic>{
          {"mean", udil::GoalStatistic::mean}, {"median", udil::GoalStatistic::median}}))
      ->default_str("mean");
  app.add_option("--goal-weighting", o.goal.weighting,
                 "goal methods: none (XIRL's distance) or final-spread (each entry of z - goal "
                 "divided by the demonstrations' final-state spread)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, udil::GoalWeighting>{
          {"none", udil::GoalWeighting::none},
          {"final-spread", udil::GoalWeighting::final_spread}}))
      ->default_str("none");
  CLI11_PARSE(app, argc, argv);
  const Method m = o.run.method;
  if (o.agent != Agent::td3 && !(m == Method::goal || m == Method::goal_full ||
                                 m == Method::reward || m == Method::reward_dense)) {
    std::fprintf(stderr,
                 "udil-sweep-imitate: --agent sac: only the goal and reward methods take another "
                 "policy learner (the adversarial learners and GWIL are built on TD3)\n");
    return 2;
  }
  if (o.encoder_from_oracle &&
      (m != Method::udil || o.adversarial.config.standardize_encoder_inputs)) {
    std::fprintf(stderr,
                 "udil-sweep-imitate: --encoder-from-oracle: only with --method udil and raw g "
                 "inputs (the oracle's weights act on raw states)\n");
    return 2;
  }
  if (o.encoder_support != EncoderSupport::all && m != Method::udil && m != Method::udil_states) {
    std::fprintf(stderr,
                 "udil-sweep-imitate: --encoder-support: only with --method udil or udil-states "
                 "(the methods that train g)\n");
    return 2;
  }
  if (o.demos.empty()) o.demos = std::string(UDIL_SWEEP_DATA_DIR) + "/" + o.expert + "_demos.npz";
  try {
    return with_body(o.learner, [&]<class Body>() { return run<SweepEnvironment<Body>>(o); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-sweep-imitate: %s\n", e.what());
    return 1;
  }
}
