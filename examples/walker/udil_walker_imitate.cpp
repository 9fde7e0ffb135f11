// udil-walker-imitate: cross-domain imitation on the planar walkers (the paper's section 5.2). A
// learner body (hopper, walker, cheetah) learns to move from another body's states-only
// demonstrations, by UDIL, its ablations or GWIL; the score is the distance its torso travels in
// +x over the fixed horizon.
#include <CLI/CLI.hpp>

#include "common/adversarial_options.hpp"
#include "common/allocator.hpp"
#include "common/body_option.hpp"
#include "common/embedding_option.hpp"
#include "common/imitation.hpp"

#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "walker/environment.hpp"
#include "walker/imitation.hpp"
#include "walker/observation.hpp"
#include "walker/training.hpp"

namespace {

using namespace udil::walker;
using Options = ImitationOptions;
using udil::examples::Method;

template <class LearnerEnv>
void run(const Options& o) {
  const udil::examples::ImitationRun& run = o.run;
  const udil::Demonstrations demos = load_expert_demonstrations(o);
  const LearnerEnv learner_env;
  std::printf("expert %s: %zu demonstrations; learner %s, method %s, %llu env steps, seed %llu\n",
              o.expert.c_str(), demos.trajectories.size(), o.learner.c_str(),
              udil::examples::method_name(run.method).c_str(),
              static_cast<unsigned long long>(run.steps),
              static_cast<unsigned long long>(run.seed));
  if (run.method == Method::gwil) {
    udil::examples::run_gwil<LearnerEnv>(demos.trajectories.front().states,
                                         learner_env.spec().horizon, run, "distance");
    return;
  }
  // Part 1: what matters, from the expert's demonstrations alone.
  ExpertEmbedding expert = embed_expert(demos, o);
  udil::examples::EntryNames entries{observation_names(learner_env.spec()), expert.names};
  std::printf(
      "embedding (%s) of %td dimensions:", udil::examples::embedding_size_name(o.embedding).c_str(),
      expert.embedding.encoder.output_dim());
  for (const std::string& name : entries.embedding) std::printf(" %s", name.c_str());
  std::printf("\n");
  udil::DacConfig config = paper_config(o);
  config.learner_horizon = static_cast<std::uint64_t>(learner_env.spec().horizon);
  config.encoder_support = encoder_support(o.encoder_support, entries.state, entries.embedding);
  std::optional<udil::AffineEncoder<Eigen::Dynamic, float>> g;  // the oracle's, fixed
  if (run.method == Method::udil_oracle) g = oracle_encoder(entries.state, entries.embedding);
  if (!o.end_when_fallen) {
    udil::examples::run_adversarial<LearnerEnv>(expert.embedded, config, run, "distance", entries,
                                                g);
    return;
  }
  config.absorbing_terminals = true;
  using Ending = EndWhenFallen<LearnerEnv>;
  udil::examples::run_adversarial<Ending>(expert.embedded, config, run, "distance", entries, g, [] {
    return std::pair{Ending(LearnerEnv{}, true), Ending(LearnerEnv{}, false)};
  });
}

}  // namespace

int main(int argc, char** argv) {
  udil::examples::keep_freed_memory_for_reuse();
  Options o;
  o.run.steps = 100'000;
  o.run.eval_interval = 10'000;
  o.run.eval_episodes = 5;
  CLI::App app{
      "Cross-domain imitation on the planar walkers: learn to move from another body's "
      "demonstrations"};
  udil::examples::add_body_option(app, "--expert", o.expert, body_names, "body that demonstrated");
  udil::examples::add_body_option(app, "--learner", o.learner, body_names, "body that learns");
  udil::examples::add_method_option(
      app, o.run.method, {"udil", "udil-frozen-g", "udil-states", "udil-oracle", "gwil"},
      "udil (learned g), udil-frozen-g, udil-states (D on single states, no time-invariance "
      "constraint), udil-oracle (g fixed to the learner's entries named as the embedding's), gwil "
      "(Gromov-Wasserstein imitation from the first demonstration, full states)");
  udil::examples::add_embedding_option(app, o.embedding);
  app.add_option("--demos", o.demos,
                 "expert demonstrations (default: the shipped set of --expert)");
  app.add_option(
         "--demo-count", o.demo_count,
         "use only the first N demonstrations (0: all; 1 is the single-trajectory ablation)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  udil::examples::add_run_options(app, o.run);
  app.add_flag("--end-when-fallen", o.end_when_fallen,
               "udil methods: training episodes end when the hopper or walker is not upright (Gym's "
               "termination), into DAC's absorbing state; evaluations run the whole horizon "
               "(default: fixed horizon)");
  app.add_option("--encoder-support", o.encoder_support,
                 "udil, udil-states: which learner entries each of g's embedding entries may "
                 "weigh: all (the paper), same-kind (a position or angle entry the positions and "
                 "angles, a velocity entry the velocities) or counterpart (only the learner's "
                 "entry of its name, so g learns a scale: a diagnostic rung between the oracle and "
                 "the learned g)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, EncoderSupport>{{"all", EncoderSupport::all},
                                                {"same-kind", EncoderSupport::same_kind},
                                                {"counterpart", EncoderSupport::counterpart}}))
      ->default_str("all");
  udil::examples::add_adversarial_options(
      app, o.adversarial,
      "the paper's for the learner: 1e-3, 100, false for the hopper; 1e-3, 100, true for the "
      "cheetah; 1e-4, 10, false for the walker");
  CLI11_PARSE(app, argc, argv);
  if (o.end_when_fallen && o.run.method == Method::gwil) {
    std::fprintf(stderr, "udil-walker-imitate: --end-when-fallen: gwil has no absorbing state\n");
    return 1;
  }
  if (o.encoder_support != EncoderSupport::all && o.run.method != Method::udil &&
      o.run.method != Method::udil_states) {
    std::fprintf(stderr,
                 "udil-walker-imitate: --encoder-support: needs a learned g (--method udil or "
                 "udil-states)\n");
    return 1;
  }
  if (o.demos.empty()) o.demos = std::string(UDIL_WALKER_DATA_DIR) + "/" + o.expert + "_demos.npz";
  try {
    with_body(o.learner, [&]<class Body>() { run<PlanarEnvironment<Body>>(o); });
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-walker-imitate: %s\n", e.what());
    return 1;
  }
}
