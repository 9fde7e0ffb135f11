#pragma once
/// @file
/// Validation of the demonstrations and options given to find_task_relevant_embedding.

#include <cmath>
#include <string>

#include <udil/core/demonstrations.hpp>
#include <udil/core/errors.hpp>
#include <udil/embedding/embedding_options.hpp>

namespace udil {

namespace detail {

inline void check_demonstrations(const Demonstrations& demos, const EmbeddingOptions& options) {
  const std::string where = "udil::find_task_relevant_embedding(" + demos.source + ")";
  if (options.frame_skip < 1)
    throw InvalidArgument(where + ": frame_skip must be >= 1, got " +
                          std::to_string(options.frame_skip));
  if (options.threads < 1)
    throw InvalidArgument(where + ": threads must be >= 1, got " + std::to_string(options.threads));
  if (demos.trajectories.empty()) throw InvalidArgument(where + ": there are no trajectories");
  const Eigen::Index dim = demos.state_dim();
  if (dim < 1) throw InvalidArgument(where + ": the states have no dimensions");
  for (std::size_t t = 0; t < demos.trajectories.size(); ++t) {
    const Eigen::MatrixXd& s = demos.trajectories[t].states;
    if (s.cols() != dim)
      throw InvalidArgument(where + ": trajectory " + std::to_string(t) + " has states of " +
                            std::to_string(s.cols()) + " dimensions, trajectory 0 of " +
                            std::to_string(dim));
    for (Eigen::Index c = 0; c < s.cols(); ++c)
      for (Eigen::Index r = 0; r < s.rows(); ++r)
        if (!std::isfinite(s(r, c)))
          throw InvalidArgument(where + ": trajectory " + std::to_string(t) + ", step " +
                                std::to_string(r) + ", dimension " + std::to_string(c) +
                                " is not finite");
  }
  if (options.size == EmbeddingSize::top_d && (options.top_d < 1 || options.top_d > dim))
    throw InvalidArgument(where + ": top_d must be in [1, " + std::to_string(dim) + "], got " +
                          std::to_string(options.top_d));
}

}  // namespace detail

}  // namespace udil
