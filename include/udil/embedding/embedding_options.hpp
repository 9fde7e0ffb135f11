#pragma once
/// @file
/// The settings of udil::find_task_relevant_embedding (see task_relevant_embedding.hpp).

#include <Eigen/Core>
#include <cstdint>

namespace udil {

/// What the MI of one state dimension n is measured on.
enum class TransitionForm {
  pair,        ///< The 2-D variable (s_n, s'_n), each column scaled to unit variance (the paper).
  difference,  ///< The 1-D variable s'_n - s_n.
};

/// How many dimensions the encoder keeps.
enum class EmbeddingSize {
  elbow,  ///< Up to and including the elbow of the cumulative MI curve (the paper).
  top_d,  ///< The `top_d` dimensions of highest MI (the paper's embedding-size ablation).
  all,    ///< Every dimension (the ablation without the embedding).
};

/// Settings of find_task_relevant_embedding.
struct EmbeddingOptions {
  int frame_skip = 15;     ///< Steps between s and s' of an expert transition (paper appendix: 15).
  int k = 3;               ///< Neighbours of the Ross estimator (scikit-learn's default 3).
  std::uint64_t seed = 0;  ///< Seed of the pseudo-random pairs.
  TransitionForm transition_form = TransitionForm::pair;  ///< The variable whose MI with the label
                                                          ///< is measured (paper: the pair).
  EmbeddingSize size =
      EmbeddingSize::elbow;  ///< How the number of kept dimensions is chosen (paper: the elbow).
  Eigen::Index top_d = 0;  ///< Number of dimensions kept when size == top_d (1 .. state dimension).
  double sensitivity = 1.0;  ///< Kneedle sensitivity S of the elbow (kneed: 1).
  int threads = 1;  ///< Worker threads over state dimensions (the result does not depend on it).
};

}  // namespace udil
