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

#include "common/adversarial_options.hpp"
#include "common/imitation.hpp"
#include "walker/bodies.hpp"
#include "walker/observation.hpp"

namespace udil::walker {

/// Which learner entries each of g's embedding entries may weigh (`DacConfig::encoder_support`).
enum class EncoderSupport {
  all,          ///< every one (the paper)
  same_kind,    ///< those of its kind, positions and angles or velocities (`same_kind_support`)
  counterpart,  ///< only the learner's entry of its name: g learns a scale (a diagnostic rung)
};

/// What udil-walker-imitate's command line sets.
struct ImitationOptions {
  std::string expert = "cheetah";  ///< Body that demonstrated.
  std::string learner = "hopper";  ///< Body that learns.
  std::string demos;   ///< Demonstrations file (the programs default to the shipped set).
  int demo_count = 0;  ///< Use only the first N demonstrations (0: all).
  EmbeddingOptions embedding;       ///< Its size (the seed is the run's).
  examples::ImitationRun run;       ///< Steps, seed, evaluation, widths, logs.
  /// D's and g's settings; g's step size, schedule and bias default to the paper's for the
  /// learner body (appendix, table 3; see `paper_config`).
  examples::AdversarialOptions adversarial;
  /// Training episodes of an adversarial learner end when the body falls (Gym's termination for
  /// the hopper and the walker), into DAC's absorbing state; evaluations still run the horizon.
  bool end_when_fallen = false;
  /// udil, udil-states: which learner entries g's embedding entries may weigh.
  EncoderSupport encoder_support = EncoderSupport::all;
};

/// The paper's g settings of the learner body (`Body::paper_encoder`: Adam step 1e-3, walker 1e-4;
/// one g step per 100 D steps, walker 10; a bias for the cheetah only) where the options leave
/// them.
inline DacConfig paper_config(const ImitationOptions& o) {
  const PaperEncoderSettings p =
      with_body(o.learner, []<class Body>() { return Body::paper_encoder; });
  return o.adversarial.resolve(p.learning_rate, p.discriminator_steps_per_step, p.bias);
}

/// The spec of a body named hopper, walker or cheetah (for dimension checks and entry names).
inline BodySpec body_spec(const std::string& body) {
  return with_body(body, []<class Body>() { return Body::spec(); });
}

/// The learner's entry of each embedding entry's name (the walkers share torso_x, torso_height and
/// torso_angle; joints only where the bodies have the same link); `option` names the choice that
/// needs them.
inline std::vector<Eigen::Index> counterparts(const std::vector<std::string>& learner_names,
                                              const std::vector<std::string>& embedded,
                                              const std::string& option) {
  std::vector<Eigen::Index> dims;
  for (const std::string& name : embedded) {
    const auto at = std::find(learner_names.begin(), learner_names.end(), name);
    if (at == learner_names.end())
      throw InvalidArgument(option + ": the learner has no entry '" + name +
                            "' of the embedding (choose a smaller --embedding)");
    dims.push_back(at - learner_names.begin());
  }
  return dims;
}

/// The paper's oracle g: the learner's own entries with the names of the embedding's.
inline AffineEncoder<Eigen::Dynamic, float> oracle_encoder(
    const std::vector<std::string>& learner_names, const std::vector<std::string>& embedded) {
  return AffineEncoder<Eigen::Dynamic, float>::selection(
      static_cast<Eigen::Index>(learner_names.size()),
      counterparts(learner_names, embedded, "--method udil-oracle"));
}

/// g's support for `choice` (empty for `EncoderSupport::all`: every entry).
inline Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> encoder_support(
    EncoderSupport choice, const std::vector<std::string>& learner_names,
    const std::vector<std::string>& embedded) {
  if (choice == EncoderSupport::same_kind) return same_kind_support(learner_names, embedded);
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> support;
  if (choice == EncoderSupport::counterpart) {
    const std::vector<Eigen::Index> dims =
        counterparts(learner_names, embedded, "--encoder-support counterpart");
    support.setConstant(static_cast<Eigen::Index>(embedded.size()),
                        static_cast<Eigen::Index>(learner_names.size()), false);
    for (std::size_t k = 0; k < dims.size(); ++k)
      support(static_cast<Eigen::Index>(k), dims[k]) = true;
  }
  return support;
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
