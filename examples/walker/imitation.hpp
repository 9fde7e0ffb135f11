#pragma once
/// @file
/// The setup of a cross-domain walker run, shared by udil-walker-imitate and the end-to-end
/// benchmark (benchmarks/rl/end_to_end.cpp): the run's options, the paper's g settings per learner
/// body, and the expert's demonstrations with their task-relevant embedding.

#include <algorithm>
#include <cstdint>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <udil/core/demonstrations.hpp>
#include <udil/core/errors.hpp>
#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/discriminator.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/rl/dac_learner.hpp>

#include "common/imitation.hpp"
#include "walker/bodies.hpp"
#include "walker/observation.hpp"

namespace udil::walker {

/// What udil-walker-imitate's command line sets.
struct ImitationOptions {
  std::string expert = "cheetah";  ///< Body that demonstrated.
  std::string learner = "hopper";  ///< Body that learns.
  std::string demos;   ///< Demonstrations file (the programs default to the shipped set).
  int demo_count = 0;  ///< Use only the first N demonstrations (0: all).
  EmbeddingOptions embedding;       ///< Its size (the seed is the run's).
  examples::ImitationRun run;       ///< Steps, seed, evaluation, widths, logs.
  // g's settings; unset means the paper's value for the learner body (appendix, table 3).
  std::optional<double> encoder_lr;  ///< Adam step size of g.
  std::optional<int> encoder_every;  ///< D steps per g step.
  std::uint64_t encoder_start = 0;   ///< Env steps before g's first step.
  std::optional<bool> encoder_bias;  ///< Learn a bias in g.
  double encoder_bound = 5.0;        ///< Bound on |W_ij| and |b_i| of g (paper: 5).
  WeightRange encoder_range = WeightRange::symmetric;  ///< Interval of g's entries.
  std::optional<double> encoder_initial_weight{};        ///< Where g's weights start.
  std::optional<double> encoder_logit_bound{};           ///< Bound on g's raw parameters.
  bool uncentered_encoder_inputs = false;                ///< Standardise g's inputs by sd only.
  bool step_scaled_encoder_inputs = false;  ///< Scale g's inputs by the sd of their steps.
  bool standardize_encoder_inputs = false;  ///< g on standardised learner states (paper: raw).
  double gradient_penalty = 10.0;           ///< WGAN-GP coefficient of D (DAC: 10).
  DiscriminatorConfig discriminator;        ///< Only its input options are used.
  EncoderLoss encoder_loss = EncoderLoss::minimax;  ///< g's objective (paper: minimax).
  bool encoder_fits_change_only = false;  ///< g fools D through z' - z alone.
  double encoder_decorrelation = 0.0;      ///< Weight of the price on g's output correlation.
  bool time_in_embedding = false;          ///< D sees each transition's time in its episode.
  bool time_in_policy = false;             ///< The policy and critics see the time.
  int expert_subsampling = 20;  ///< Keep every k-th expert transition (DAC: 20).
};

/// The paper's g settings per learner body: Adam step 1e-3 (walker 1e-4), one g step per 100 D
/// steps (walker 10), a bias for the cheetah only; D and the expert data as chosen.
inline DacConfig paper_config(const ImitationOptions& o) {
  DacConfig c;
  c.expert_subsampling = o.expert_subsampling;
  c.encoder_loss = o.encoder_loss;
  c.encoder_fits_change_only = o.encoder_fits_change_only;
  c.encoder_decorrelation = o.encoder_decorrelation;
  c.time_in_embedding = o.time_in_embedding;
  c.time_in_policy = o.time_in_policy;
  c.encoder_bound = o.encoder_bound;
  c.encoder_range = o.encoder_range;
  c.encoder_initial_weight = o.encoder_initial_weight;
  c.encoder_logit_bound = o.encoder_logit_bound;
  c.center_encoder_inputs = !o.uncentered_encoder_inputs;
  c.scale_encoder_inputs_by_step = o.step_scaled_encoder_inputs;
  c.standardize_encoder_inputs = o.standardize_encoder_inputs;
  c.discriminator.features = o.discriminator.features;
  c.discriminator.standardize_inputs = o.discriminator.standardize_inputs;
  const bool walker = o.learner == "walker";
  c.encoder_learning_rate = o.encoder_lr.value_or(walker ? 1e-4 : 1e-3);
  c.encoder_every = o.encoder_every.value_or(walker ? 10 : 100);
  c.encoder_start_steps = o.encoder_start;
  c.encoder_bias = o.encoder_bias.value_or(o.learner == "cheetah");
  c.discriminator.gradient_penalty = o.gradient_penalty;
  return c;
}

/// The spec of a body named hopper, walker or cheetah (for dimension checks and entry names).
inline BodySpec body_spec(const std::string& body) {
  return with_body(body, []<class Body>() { return Body::spec(); });
}

/// The paper's oracle g: the learner's own entries with the names of the embedding's (the walkers
/// share torso_x, torso_height and torso_angle; joints only where the bodies have the same link).
inline AffineEncoder<Eigen::Dynamic, float> oracle_encoder(
    const std::vector<std::string>& learner_names, const std::vector<std::string>& embedded) {
  std::vector<Eigen::Index> dims;
  for (const std::string& name : embedded) {
    const auto at = std::find(learner_names.begin(), learner_names.end(), name);
    if (at == learner_names.end())
      throw InvalidArgument("--method udil-oracle: the learner has no entry '" + name +
                            "' of the embedding (choose a smaller --embedding)");
    dims.push_back(at - learner_names.begin());
  }
  return AffineEncoder<Eigen::Dynamic, float>::selection(
      static_cast<Eigen::Index>(learner_names.size()), dims);
}

/// `o.demos`, checked against the expert body's observation size and cut to `o.demo_count`.
inline Demonstrations load_expert_demonstrations(const ImitationOptions& o) {
  Demonstrations demos = load_demonstrations(o.demos);
  const BodySpec expert_spec = body_spec(o.expert);
  const std::size_t names = observation_names(expert_spec).size();
  if (demos.state_dim() != static_cast<Eigen::Index>(names))
    throw InvalidArgument(o.demos + ": states of dimension " + std::to_string(demos.state_dim()) +
                          ", the " + expert_spec.name + " observes " + std::to_string(names));
  if (o.demo_count > 0) {
    if (static_cast<std::size_t>(o.demo_count) > demos.trajectories.size())
      throw InvalidArgument("--demo-count " + std::to_string(o.demo_count) + ": " + o.demos +
                            " holds " + std::to_string(demos.trajectories.size()));
    demos.trajectories.resize(static_cast<std::size_t>(o.demo_count));
  }
  return demos;
}

/// The expert side of a UDIL run (part 1, from the demonstrations alone).
struct ExpertEmbedding {
  TaskRelevantEmbedding embedding;        ///< What matters, as found.
  std::vector<std::string> names;         ///< The expert's name of each embedding entry.
  std::vector<Eigen::MatrixXd> embedded;  ///< Each demonstration through f (T_i x d).
};

/// The task-relevant embedding of `demos` (the expert of `o`) of `o.embedding`'s size, and the
/// demonstrations embedded by it.
inline ExpertEmbedding embed_expert(const Demonstrations& demos, const ImitationOptions& o) {
  EmbeddingOptions options = o.embedding;
  options.seed = o.run.seed;
  ExpertEmbedding e{find_task_relevant_embedding(demos, options), {}, {}};
  const std::vector<std::string> names = observation_names(body_spec(o.expert));
  for (const Eigen::Index d : e.embedding.selected)
    e.names.push_back(names[static_cast<std::size_t>(d)]);
  for (const Trajectory& t : demos.trajectories)
    e.embedded.push_back(e.embedding.encoder.encode(t.states));
  return e;
}

}  // namespace udil::walker
