#pragma once
/// @file
/// The setup of a cross-domain sweep run, shared by udil-sweep-imitate and the end-to-end
/// benchmark (benchmarks/rl/end_to_end.cpp): the expert's task-relevant embedding, and the
/// goal-distance environment of the simplified UDIL.

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <udil/baselines/goal_distance.hpp>
#include <udil/core/demonstrations.hpp>
#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/embedding/expert_encoder.hpp>
#include <udil/embedding/task_relevant_embedding.hpp>

namespace udil::sweep {

/// The block dimensions have the same indices in every body's observation (robot x, y first; the
/// Gripper's finger opening is last), so the expert's f selects the same entries of a learner
/// state. Throws InvalidArgument if one of f's entries is beyond the learner's observation.
inline ExpertEncoder shared_layout_encoder(Eigen::Index learner_dim, const ExpertEncoder& f) {
  for (const Eigen::Index d : f.dims())
    if (d >= learner_dim)
      throw InvalidArgument("expert dimension " + std::to_string(d) +
                            " has no counterpart in the learner's " + std::to_string(learner_dim) +
                            "-dimensional observation");
  return ExpertEncoder(learner_dim, f.dims());
}

/// The encoder keeping the first `count` of `input_dim` entries.
inline ExpertEncoder first_dims(Eigen::Index input_dim, Eigen::Index count) {
  std::vector<Eigen::Index> dims(static_cast<std::size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) dims[static_cast<std::size_t>(i)] = i;
  return ExpertEncoder(input_dim, dims);
}

/// The expert side of a sweep run: f and the demonstrations through it.
struct ExpertEmbedding {
  ExpertEncoder f;                        ///< The task-relevant embedding (or all shared entries).
  std::vector<Eigen::MatrixXd> embedded;  ///< Each demonstration through f (T_i x d).
};

/// Part 1, from the expert's demonstrations alone: the task-relevant embedding as `options` say,
/// or with `full_state` the first min(expert, learner) entries (the shared full state of the
/// XIRL-style baseline).
inline ExpertEmbedding embed_expert(const Demonstrations& demos, const EmbeddingOptions& options,
                                    bool full_state, Eigen::Index learner_dim) {
  ExpertEmbedding e{find_task_relevant_embedding(demos, options).encoder, {}};
  if (full_state)
    e.f = first_dims(demos.state_dim(), std::min(demos.state_dim(), learner_dim));
  for (const Trajectory& t : demos.trajectories) e.embedded.push_back(e.f.encode(t.states));
  return e;
}

/// `env` rewarded by the goal distance in f of the learner's states (the simplified UDIL, or the
/// XIRL-style baseline with "goal-full"'s f), its goal and weights as `options` say.
template <Environment Env>
auto goal_distance_environment(Env env, const ExpertEmbedding& expert,
                               const GoalDistanceOptions& options = {}) {
  const ExpertEncoder f_learner = shared_layout_encoder(env.observation_dim(), expert.f);
  return GoalDistanceEnvironment(
      std::move(env), GoalDistanceReward(expert.embedded, options),
      [f_learner](const typename Env::Observation& s) { return f_learner(s); });
}

}  // namespace udil::sweep
