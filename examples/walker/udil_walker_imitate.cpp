// udil-walker-imitate: cross-domain imitation on the planar walkers (the paper's section 5.2). A
// learner body (hopper, walker, cheetah) learns to move from another body's states-only
// demonstrations, by UDIL, its ablations or GWIL; the score is the distance its torso travels in
// +x over the fixed horizon.
#include <CLI/CLI.hpp>

#include "common/allocator.hpp"
#include "common/body_option.hpp"
#include "common/embedding_option.hpp"
#include "common/imitation.hpp"

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "walker/environment.hpp"
#include "walker/imitation.hpp"
#include "walker/observation.hpp"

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
  std::optional<udil::AffineEncoder<Eigen::Dynamic, float>> oracle;
  if (run.method == Method::udil_oracle) oracle = oracle_encoder(entries.state, entries.embedding);
  udil::examples::run_adversarial<LearnerEnv>(expert.embedded, paper_config(o), run, "distance",
                                              entries, std::move(oracle));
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
  app.add_option("--encoder-lr", o.encoder_lr,
                 "Adam step size of g (default: 1e-3, walker learner 1e-4)");
  app.add_option("--encoder-every", o.encoder_every,
                 "D steps per g step (default: 100, walker learner 10)")
      ->check(CLI::PositiveNumber);
  app.add_option("--encoder-start", o.encoder_start,
                 "env steps before g's first step; until then D and the policy learn with g at "
                 "its initialisation (the paper: 0)")
      ->capture_default_str();
  app.add_option("--encoder-bias", o.encoder_bias,
                 "learn a bias in g (default: true for a cheetah learner only)");
  app.add_option("--encoder-bound", o.encoder_bound,
                 "bound on |W_ij| and |b_i| of g (the paper: 5)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--gradient-penalty", o.gradient_penalty, "WGAN-GP coefficient of D (DAC: 10)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  udil::examples::add_discriminator_input_option(app, o.discriminator);
  udil::examples::add_encoder_loss_option(app, o.encoder_loss);
  app.add_flag("--encoder-fits-change-only", o.encoder_fits_change_only,
               "g fools D through the change z' - z alone (D and the reward still see the level "
               "z); needs --discriminator-input difference or standardized-difference");
  app.add_option("--decorrelation", o.encoder_decorrelation,
                 "weight of -log det of the correlation of g's outputs over each batch in g's "
                 "loss: keeps g's outputs from folding onto one direction (the paper: 0)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--time-in-embedding", o.time_in_embedding,
               "D sees each transition's time in its episode (t / T, T the demonstrations' "
               "length) beside z, from the demonstration's row and the learner's step count, "
               "never from g (the paper: no)");
  app.add_flag("--time-in-policy", o.time_in_policy,
               "the policy and its critics see the time t / T after the state (with "
               "--time-in-embedding the reward depends on it; the paper: no)");
  udil::examples::add_encoder_range_option(app, o.encoder_range);
  app.add_option("--encoder-initial-weight", o.encoder_initial_weight,
                 "where g's weights start, strictly inside --encoder-range (default: its centre, "
                 "0 or bound / 2)");
  app.add_option("--encoder-logit-bound", o.encoder_logit_bound,
                 "keep g's raw parameters theta within +- this (W = squash(theta)), so an entry "
                 "driven to an end of its range can come back (default: unbounded, the paper)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--standardize-encoder-inputs", o.standardize_encoder_inputs,
               "g acts on the learner's states standardised by the warm-up's mean and sd (the "
               "paper: raw states)");
  app.add_flag("--uncentered-encoder-inputs", o.uncentered_encoder_inputs,
               "with --standardize-encoder-inputs: divide by the warm-up's sd only, keeping each "
               "entry's zero (a learner ahead of its start has a positive torso_x)");
  app.add_flag("--step-scaled-encoder-inputs", o.step_scaled_encoder_inputs,
               "with --standardize-encoder-inputs: divide each entry by the sd of its change per "
               "step on the warm-up, not of its value (a steadily drifting torso_x then weighs "
               "as much per step as a jumping velocity)");
  app.add_option("--expert-subsampling", o.expert_subsampling,
                 "keep every k-th expert transition (DAC: 20; 1 keeps all)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (o.demos.empty()) o.demos = std::string(UDIL_WALKER_DATA_DIR) + "/" + o.expert + "_demos.npz";
  try {
    with_body(o.learner, [&]<class Body>() { run<PlanarEnvironment<Body>>(o); });
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-walker-imitate: %s\n", e.what());
    return 1;
  }
}
