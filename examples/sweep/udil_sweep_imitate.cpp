// udil-sweep-imitate: cross-domain imitation on the sweep arena. A learner body learns SweepToTop
// from another body's states-only demonstrations, by UDIL, its ablations, the goal-distance
// baselines or GWIL, and reports the task score (fraction of blocks in the goal zone at the
// episode's end).
#include <CLI/CLI.hpp>

#include "common/allocator.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <udil/baselines/goal_distance.hpp>
#include <udil/baselines/gwil.hpp>
#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/rl/dac_learner.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/td3.hpp>

#include "sweep/environment.hpp"

namespace {

using namespace udil::sweep;

struct Options {
  std::string expert = "gripper";
  std::string learner = "longstick";
  std::string method = "udil";
  std::string demos;  // default: the shipped set of the expert body
  std::uint64_t steps = 20'000;
  std::uint64_t seed = 0;
  int eval_episodes = 20;
  std::uint64_t eval_interval = 5'000;
  int hidden = 256;
  std::string csv;
};

// The block dimensions have the same indices in every body's observation (robot x, y first; the
// Gripper's finger opening is last), so the expert's f selects the same entries of a learner state.
udil::ExpertEncoder shared_layout_encoder(Eigen::Index learner_dim, const udil::ExpertEncoder& f) {
  for (const Eigen::Index d : f.dims())
    if (d >= learner_dim)
      throw udil::InvalidArgument("expert dimension " + std::to_string(d) +
                                  " has no counterpart in the learner's " +
                                  std::to_string(learner_dim) + "-dimensional observation");
  return udil::ExpertEncoder(learner_dim, f.dims());
}

udil::ExpertEncoder first_dims(Eigen::Index input_dim, Eigen::Index count) {
  std::vector<Eigen::Index> dims(static_cast<std::size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) dims[static_cast<std::size_t>(i)] = i;
  return udil::ExpertEncoder(input_dim, dims);
}

udil::Td3Config td3_config(const Options& o) {
  udil::Td3Config c = udil::dac_td3_config();
  c.actor_hidden = {o.hidden, o.hidden};
  c.critic_hidden = {o.hidden, o.hidden};
  return c;
}

// Trains `learner` (DacLearner or GwilLearner) for o.steps in chunks of o.eval_interval and reports
// each evaluation as it appears, plus a final one if the last chunk ended between evaluations.
template <class Learner, class Report>
void train_and_report(Learner& learner, const Options& o, const Report& report) {
  std::size_t reported = 0;
  for (std::uint64_t done = 0; done < o.steps;) {
    learner.train(std::min(o.eval_interval, o.steps - done));
    done = learner.env_steps();
    for (; reported < learner.learning_curve().size(); ++reported) {
      const auto& p = learner.learning_curve()[reported];
      report(p.env_steps, udil::Evaluation{{}, p.mean, p.standard_error});
    }
  }
  if (learner.learning_curve().empty() ||
      learner.learning_curve().back().env_steps != learner.env_steps())
    report(learner.env_steps(), learner.evaluate_policy());
}

template <class Env>
int run(const Options& o) {
  const udil::Demonstrations demos = udil::load_demonstrations(o.demos);
  Env probe;
  const Eigen::Index learner_dim = probe.observation_dim();

  // Part 1: what matters, from the expert's demonstrations alone.
  const udil::TaskRelevantEmbedding embedding =
      udil::find_task_relevant_embedding(demos, {.seed = o.seed});
  udil::ExpertEncoder f = embedding.encoder;
  if (o.method == "goal-full")
    f = first_dims(demos.state_dim(), std::min(demos.state_dim(), learner_dim));
  std::vector<Eigen::MatrixXd> expert;
  for (const udil::Trajectory& t : demos.trajectories) expert.push_back(f.encode(t.states));
  std::printf("expert %s: %zu demonstrations, embedding of %td dimensions:", o.expert.c_str(),
              demos.trajectories.size(), f.output_dim());
  for (const Eigen::Index d : f.dims()) std::printf(" %td", d);
  std::printf("\nlearner %s, method %s, %llu env steps, seed %llu\n", o.learner.c_str(),
              o.method.c_str(), static_cast<unsigned long long>(o.steps),
              static_cast<unsigned long long>(o.seed));

  std::FILE* csv = o.csv.empty() ? nullptr : std::fopen(o.csv.c_str(), "w");
  if (!o.csv.empty() && !csv) throw udil::FileError(o.csv, "cannot open for writing");
  if (csv) std::fprintf(csv, "env_steps,score_mean,score_standard_error\n");
  const auto report = [&](std::uint64_t steps, const udil::Evaluation& e) {
    std::printf("steps %8llu  score %.3f +- %.3f\n", static_cast<unsigned long long>(steps), e.mean,
                e.standard_error);
    if (csv)
      std::fprintf(csv, "%llu,%.6f,%.6f\n", static_cast<unsigned long long>(steps), e.mean,
                   e.standard_error);
    std::fflush(stdout);
  };
  const std::uint64_t eval_seed = 1'000'000;

  if (o.method == "goal" || o.method == "goal-full") {
    // Simplified UDIL (goal distance in f) or the XIRL-style baseline on the shared full state.
    const udil::ExpertEncoder f_learner = shared_layout_encoder(learner_dim, f);
    udil::GoalDistanceEnvironment env(
        Env{}, udil::GoalDistanceReward(expert),
        [f_learner](const typename Env::Observation& s) { return f_learner(s); });
    udil::Rng rng(o.seed);
    udil::Td3<float> agent(env.observation_dim(), env.action_dim(), td3_config(o), rng);
    udil::ReplayBuffer<float> buffer(env.observation_dim(), env.action_dim(),
                                     static_cast<Eigen::Index>(o.steps) + 1);
    Env eval_env;
    const auto evaluate = [&](std::uint64_t steps) {
      report(steps, udil::evaluate(
                        eval_env,
                        [&](const typename Env::Observation& s) {
                          return typename Env::Action(agent.act(s));
                        },
                        o.eval_episodes, eval_seed));
    };
    udil::Td3Callbacks callbacks;
    callbacks.evaluation_interval = o.eval_interval;
    callbacks.on_evaluation = evaluate;
    udil::run_td3(env, agent, buffer, o.steps, rng, callbacks);
    if (o.steps % o.eval_interval != 0) evaluate(o.steps);
  } else if (o.method == "gwil") {
    // GWIL (the paper's other baseline): one demonstration, the full expert state against the
    // full learner state; nothing of part 1 is used.
    udil::GwilConfig config;
    config.td3 = td3_config(o);
    config.td3.actor_lr_halving_period = 0;
    // The pseudo-rewards of an episode's points sum to minus the GW loss; scaled by the number of
    // learner points they are of order one per step.
    config.reward_scale = Env::episode_steps + 1;
    config.evaluation_interval = o.eval_interval;
    config.evaluation_episodes = o.eval_episodes;
    config.evaluation_seed = eval_seed;
    udil::GwilLearner<Env> learner(Env{}, Env{}, demos.trajectories.front().states, config, o.seed);
    train_and_report(learner, o, report);
    std::printf(
        "GW loss %.4g, solver iterations %.1f, converged %.2f (means since the last "
        "evaluation)\n",
        learner.statistics().gw_loss, learner.statistics().solver_iterations,
        learner.statistics().converged_fraction);
  } else {
    udil::DacConfig config;
    config.td3 = td3_config(o);
    config.evaluation_interval = o.eval_interval;
    config.evaluation_episodes = o.eval_episodes;
    config.evaluation_seed = eval_seed;
    if (o.method == "udil-frozen-g") config.train_encoder = false;
    if (o.method == "udil-states") config.discriminator.transitions = false;
    udil::DacLearner<Env> learner(Env{}, Env{}, expert, config, o.seed);
    train_and_report(learner, o, report);
    std::printf("discriminator accuracy %.3f, |W| of g %.3f\n",
                learner.statistics().discriminator_accuracy,
                static_cast<double>(learner.encoder().weights().norm()));
  }
  if (csv) std::fclose(csv);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  udil::examples::keep_freed_memory_for_reuse();
  Options o;
  CLI::App app{
      "Cross-domain imitation on the sweep arena: learn from another body's demonstrations"};
  const std::vector<std::string> bodies{"gripper", "shortstick", "mediumstick", "longstick"};
  app.add_option("--expert", o.expert, "body that demonstrated")
      ->check(CLI::IsMember(bodies))
      ->capture_default_str();
  app.add_option("--learner", o.learner, "body that learns")
      ->check(CLI::IsMember(bodies))
      ->capture_default_str();
  app.add_option(
         "--method", o.method,
         "udil (learned g), udil-frozen-g, udil-states (D on single states), goal (simplified "
         "UDIL: goal distance in f), goal-full (goal distance in the full shared state), gwil "
         "(Gromov-Wasserstein imitation from the first demonstration, full states)")
      ->check(CLI::IsMember({"udil", "udil-frozen-g", "udil-states", "goal", "goal-full", "gwil"}))
      ->capture_default_str();
  app.add_option("--demos", o.demos,
                 "expert demonstrations (default: the shipped set of --expert)");
  app.add_option("--steps", o.steps, "learner env steps")->capture_default_str();
  app.add_option("--seed", o.seed, "seed of everything stochastic")->capture_default_str();
  app.add_option("--eval-episodes", o.eval_episodes, "episodes per evaluation")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--eval-interval", o.eval_interval, "env steps between evaluations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--hidden", o.hidden, "width of the two hidden layers of actor and critics")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--csv", o.csv, "learning curve as CSV");
  CLI11_PARSE(app, argc, argv);
  if (o.demos.empty()) o.demos = std::string(UDIL_SWEEP_DATA_DIR) + "/" + o.expert + ".npz";
  try {
    if (o.learner == "gripper") return run<GripperEnv>(o);
    if (o.learner == "shortstick") return run<ShortstickEnv>(o);
    if (o.learner == "mediumstick") return run<MediumstickEnv>(o);
    return run<LongstickEnv>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-sweep-imitate: %s\n", e.what());
    return 1;
  }
}
