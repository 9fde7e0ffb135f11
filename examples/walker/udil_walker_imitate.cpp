// udil-walker-imitate: cross-domain imitation on the planar walkers (the paper's section 5.2). A
// learner body (hopper, walker, cheetah) learns to move from another body's states-only
// demonstrations, by UDIL, its ablations or GWIL; the score is the distance its torso travels in
// +x over the fixed horizon.
#include <CLI/CLI.hpp>

#include "common/allocator.hpp"
#include "common/imitation.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>

#include "walker/environment.hpp"
#include "walker/observation.hpp"

namespace {

using namespace udil::walker;

struct Options {
  std::string expert = "cheetah";
  std::string learner = "hopper";
  std::string demos;   // default: the shipped set of the expert body
  int demo_count = 0;  // 0: all
  std::string embedding = "elbow";
  udil::examples::ImitationRun run;
  // g's settings; unset means the paper's value for the learner body (appendix, table 3).
  std::optional<double> encoder_lr;
  std::optional<int> encoder_every;
  std::optional<bool> encoder_bias;
  double encoder_bound = 5.0;
  udil::WeightRange encoder_range = udil::WeightRange::symmetric;
  double gradient_penalty = 10.0;
  udil::DiscriminatorConfig discriminator;  // the input options
  udil::EncoderLoss encoder_loss = udil::EncoderLoss::minimax;
  int expert_subsampling = 20;
};

// The paper's g settings per learner body: Adam step 1e-3 (walker 1e-4), one g step per 100 D
// steps (walker 10), a bias for the cheetah only; D and the expert data as chosen.
udil::DacConfig paper_config(const Options& o) {
  udil::DacConfig c;
  c.expert_subsampling = o.expert_subsampling;
  c.encoder_loss = o.encoder_loss;
  c.encoder_bound = o.encoder_bound;
  c.encoder_range = o.encoder_range;
  c.discriminator.transition_difference = o.discriminator.transition_difference;
  c.discriminator.standardize_inputs = o.discriminator.standardize_inputs;
  const bool walker = o.learner == "walker";
  c.encoder_learning_rate = o.encoder_lr.value_or(walker ? 1e-4 : 1e-3);
  c.encoder_every = o.encoder_every.value_or(walker ? 10 : 100);
  c.encoder_bias = o.encoder_bias.value_or(o.learner == "cheetah");
  c.discriminator.gradient_penalty = o.gradient_penalty;
  return c;
}

udil::EmbeddingOptions embedding_options(const std::string& choice, std::uint64_t seed) {
  udil::EmbeddingOptions e{.seed = seed};
  if (choice == "elbow") return e;
  if (choice == "all") {
    e.size = udil::EmbeddingSize::all;
    return e;
  }
  e.size = udil::EmbeddingSize::top_d;
  try {
    std::size_t used = 0;
    e.top_d = std::stoi(choice, &used);
    if (used != choice.size() || e.top_d < 1) throw std::invalid_argument(choice);
  } catch (const std::exception&) {
    throw udil::InvalidArgument("--embedding: '" + choice +
                                "' is not elbow, all or a positive number of dimensions");
  }
  return e;
}

// The expert's body spec (for the dimension check and the names of its observation entries).
BodySpec body_spec(const std::string& body) {
  if (body == "hopper") return Hopper::spec();
  if (body == "walker") return Walker2d::spec();
  return Cheetah::spec();
}

// The paper's oracle g: the learner's own entries with the names of the embedding's (the walkers
// share torso_x, torso_height and torso_angle; joints only where the bodies have the same link).
udil::AffineEncoder<Eigen::Dynamic, float> oracle_encoder(
    const std::vector<std::string>& learner_names, const std::vector<std::string>& embedded) {
  std::vector<Eigen::Index> dims;
  for (const std::string& name : embedded) {
    const auto at = std::find(learner_names.begin(), learner_names.end(), name);
    if (at == learner_names.end())
      throw udil::InvalidArgument("--method udil-oracle: the learner has no entry '" + name +
                                  "' of the embedding (choose a smaller --embedding)");
    dims.push_back(at - learner_names.begin());
  }
  return udil::AffineEncoder<Eigen::Dynamic, float>::selection(
      static_cast<Eigen::Index>(learner_names.size()), dims);
}

template <class LearnerEnv>
void run(const Options& o) {
  const udil::examples::ImitationRun& run = o.run;
  udil::Demonstrations demos = udil::load_demonstrations(o.demos);
  const BodySpec expert_spec = body_spec(o.expert);
  const std::vector<std::string> names = observation_names(expert_spec);
  if (demos.state_dim() != static_cast<Eigen::Index>(names.size()))
    throw udil::InvalidArgument(o.demos + ": states of dimension " +
                                std::to_string(demos.state_dim()) + ", the " + expert_spec.name +
                                " observes " + std::to_string(names.size()));
  if (o.demo_count > 0) {
    if (static_cast<std::size_t>(o.demo_count) > demos.trajectories.size())
      throw udil::InvalidArgument("--demo-count " + std::to_string(o.demo_count) + ": " + o.demos +
                                  " holds " + std::to_string(demos.trajectories.size()));
    demos.trajectories.resize(static_cast<std::size_t>(o.demo_count));
  }
  const LearnerEnv learner_env;
  std::printf("expert %s: %zu demonstrations; learner %s, method %s, %llu env steps, seed %llu\n",
              o.expert.c_str(), demos.trajectories.size(), o.learner.c_str(), run.method.c_str(),
              static_cast<unsigned long long>(run.steps),
              static_cast<unsigned long long>(run.seed));
  if (run.method == "gwil") {
    udil::examples::CurveReport report(run.csv, "distance");
    udil::examples::run_gwil<LearnerEnv>(demos.trajectories.front().states,
                                         learner_env.spec().horizon, run, report);
    return;
  }
  // Part 1: what matters, from the expert's demonstrations alone.
  const udil::TaskRelevantEmbedding embedding =
      udil::find_task_relevant_embedding(demos, embedding_options(o.embedding, run.seed));
  udil::examples::EntryNames entries{observation_names(learner_env.spec()), {}};
  std::printf("embedding (%s) of %td dimensions:", o.embedding.c_str(),
              embedding.encoder.output_dim());
  for (const Eigen::Index d : embedding.selected) {
    entries.embedding.push_back(names[static_cast<std::size_t>(d)]);
    std::printf(" %s", entries.embedding.back().c_str());
  }
  std::printf("\n");
  std::vector<Eigen::MatrixXd> expert;
  for (const udil::Trajectory& t : demos.trajectories)
    expert.push_back(embedding.encoder.encode(t.states));
  std::optional<udil::AffineEncoder<Eigen::Dynamic, float>> oracle;
  if (run.method == "udil-oracle") oracle = oracle_encoder(entries.state, entries.embedding);
  udil::examples::run_adversarial<LearnerEnv>(expert, paper_config(o), run, "distance", entries,
                                              std::move(oracle));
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
  const std::vector<std::string> bodies{"hopper", "walker", "cheetah"};
  app.add_option("--expert", o.expert, "body that demonstrated")
      ->check(CLI::IsMember(bodies))
      ->capture_default_str();
  app.add_option("--learner", o.learner, "body that learns")
      ->check(CLI::IsMember(bodies))
      ->capture_default_str();
  app.add_option("--method", o.run.method,
                 "udil (learned g), udil-frozen-g, udil-states (D on single states, no "
                 "time-invariance constraint), udil-oracle (g fixed to the learner's entries "
                 "named as the embedding's), gwil (Gromov-Wasserstein imitation from the first "
                 "demonstration, full states)")
      ->check(CLI::IsMember({"udil", "udil-frozen-g", "udil-states", "udil-oracle", "gwil"}))
      ->capture_default_str();
  app.add_option("--embedding", o.embedding,
                 "expert dimensions UDIL keeps: elbow (the paper), a number d (the d of highest "
                 "MI) or all")
      ->capture_default_str();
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
  udil::examples::add_encoder_range_option(app, o.encoder_range);
  app.add_option("--expert-subsampling", o.expert_subsampling,
                 "keep every k-th expert transition (DAC: 20; 1 keeps all)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (o.demos.empty()) o.demos = std::string(UDIL_WALKER_DATA_DIR) + "/" + o.expert + "_demos.npz";
  try {
    if (o.learner == "hopper")
      run<HopperEnvironment>(o);
    else if (o.learner == "walker")
      run<Walker2dEnvironment>(o);
    else
      run<CheetahEnvironment>(o);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-walker-imitate: %s\n", e.what());
    return 1;
  }
}
