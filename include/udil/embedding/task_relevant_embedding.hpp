#pragma once
/// @file
/// The task-relevant embedding of the expert state (paper, section 4.3 and appendix "Finding the
/// expert embedding"): label expert transitions (s_t, s_{t+skip}) 1 and pseudo-random pairs of
/// demonstration states 0, estimate the MI of every state dimension's transition with the label,
/// and keep the dimensions up to the elbow of the sorted cumulative MI curve.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <udil/core/demonstrations.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/embedding/expert_encoder.hpp>
#include <udil/stats/elbow.hpp>
#include <udil/stats/mi_estimator.hpp>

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
  int frame_skip = 15;                              ///< Steps between s and s' of an expert transition (paper appendix: 15).
  int k = 3;                                        ///< Neighbours of the Ross estimator (scikit-learn's default 3).
  std::uint64_t seed = 0;                           ///< Seed of the pseudo-random pairs.
  TransitionForm transition_form = TransitionForm::pair;  ///< The variable whose MI with the label is measured (paper: the pair).
  EmbeddingSize size = EmbeddingSize::elbow;        ///< How the number of kept dimensions is chosen (paper: the elbow).
  Eigen::Index top_d = 0;                           ///< Number of dimensions kept when size == top_d (1 .. state dimension).
  double sensitivity = 1.0;                         ///< Kneedle sensitivity S of the elbow (kneed: 1).
  int threads = 1;                                  ///< Worker threads over state dimensions (the result does not depend on it).
};

/// The result: per-dimension MI, the curve, the elbow and the encoder f.
struct TaskRelevantEmbedding {
  Eigen::VectorXd mi;                  ///< MI (nats) between dimension n's transition and the expert/random label.
  std::vector<Eigen::Index> order;     ///< Dimensions by decreasing MI (ties: lower index first).
  Eigen::VectorXd cumulative;          ///< cumulative[j] = summed MI of the j best dimensions, j = 0..state_dim.
  std::optional<Eigen::Index> elbow;   ///< The elbow j of `cumulative` (Kneedle, concave increasing), if there is one.
  std::vector<Eigen::Index> selected;  ///< The kept dimensions, increasing (= encoder.dims()).
  ExpertEncoder encoder;               ///< f: state -> z = the selected dimensions.
  Eigen::Index transitions = 0;        ///< Expert transitions used (as many pseudo-random ones were drawn).
};

namespace detail {

inline void check_demonstrations(const Demonstrations& demos, const EmbeddingOptions& options) {
  const std::string where = "udil::find_task_relevant_embedding(" + demos.source + ")";
  if (options.frame_skip < 1)
    throw InvalidArgument(where + ": frame_skip must be >= 1, got " + std::to_string(options.frame_skip));
  if (options.threads < 1)
    throw InvalidArgument(where + ": threads must be >= 1, got " + std::to_string(options.threads));
  if (demos.trajectories.empty()) throw InvalidArgument(where + ": there are no trajectories");
  const Eigen::Index dim = demos.state_dim();
  if (dim < 1) throw InvalidArgument(where + ": the states have no dimensions");
  for (std::size_t t = 0; t < demos.trajectories.size(); ++t) {
    const Eigen::MatrixXd& s = demos.trajectories[t].states;
    if (s.cols() != dim)
      throw InvalidArgument(where + ": trajectory " + std::to_string(t) + " has states of " +
                            std::to_string(s.cols()) + " dimensions, trajectory 0 of " + std::to_string(dim));
    for (Eigen::Index c = 0; c < s.cols(); ++c)
      for (Eigen::Index r = 0; r < s.rows(); ++r)
        if (!std::isfinite(s(r, c)))
          throw InvalidArgument(where + ": trajectory " + std::to_string(t) + ", step " + std::to_string(r) +
                                ", dimension " + std::to_string(c) + " is not finite");
  }
  if (options.size == EmbeddingSize::top_d && (options.top_d < 1 || options.top_d > dim))
    throw InvalidArgument(where + ": top_d must be in [1, " + std::to_string(dim) + "], got " +
                          std::to_string(options.top_d));
}

}  // namespace detail

/// Finds the task-relevant dimensions of the expert state from the demonstrations alone.
inline TaskRelevantEmbedding find_task_relevant_embedding(const Demonstrations& demos,
                                                          const EmbeddingOptions& options = {}) {
  detail::check_demonstrations(demos, options);
  const MIEstimator<double> estimator(options.k);  // validates k
  const Eigen::Index dim = demos.state_dim();
  const Eigen::Index total = demos.total_states();

  // All states stacked, and the expert pairs (row of s, row of s') in that stacking.
  Eigen::MatrixXd states(total, dim);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pairs;
  Eigen::Index offset = 0;
  for (const Trajectory& t : demos.trajectories) {
    states.middleRows(offset, t.states.rows()) = t.states;
    for (Eigen::Index r = 0; r + options.frame_skip < t.states.rows(); ++r)
      pairs.emplace_back(offset + r, offset + r + options.frame_skip);
    offset += t.states.rows();
  }
  const auto m = static_cast<Eigen::Index>(pairs.size());
  if (m < 2)
    throw InvalidArgument("udil::find_task_relevant_embedding(" + demos.source + "): " + std::to_string(m) +
                          " expert transitions; need at least 2 (trajectories longer than frame_skip = " +
                          std::to_string(options.frame_skip) + ")");
  // As many pseudo-random pairs: two states drawn independently from all demonstration states.
  Rng rng(options.seed);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto a = static_cast<Eigen::Index>(rng.uniform_index(static_cast<std::uint64_t>(total)));
    const auto b = static_cast<Eigen::Index>(rng.uniform_index(static_cast<std::uint64_t>(total)));
    pairs.emplace_back(a, b);
  }
  Eigen::VectorXi labels(2 * m);
  labels.head(m).setOnes();
  labels.tail(m).setZero();

  TaskRelevantEmbedding out;
  out.transitions = m;
  out.mi.resize(dim);
  const auto work = [&](Eigen::Index worker, Eigen::Index workers) {
    const bool pair_form = options.transition_form == TransitionForm::pair;
    Eigen::MatrixXd x(2 * m, pair_form ? 2 : 1);
    for (Eigen::Index n = worker; n < dim; n += workers) {
      for (Eigen::Index i = 0; i < 2 * m; ++i) {
        const auto& [a, b] = pairs[static_cast<std::size_t>(i)];
        if (pair_form) {
          x(i, 0) = states(a, n);
          x(i, 1) = states(b, n);
        } else {
          x(i, 0) = states(b, n) - states(a, n);
        }
      }
      out.mi[n] = estimator.estimate(x, labels);
    }
  };
  const Eigen::Index workers = std::min<Eigen::Index>(options.threads, dim);
  std::vector<std::thread> pool;
  for (Eigen::Index w = 1; w < workers; ++w) pool.emplace_back(work, w, workers);
  work(0, workers);
  for (auto& t : pool) t.join();

  out.order.resize(static_cast<std::size_t>(dim));
  std::iota(out.order.begin(), out.order.end(), Eigen::Index{0});
  std::stable_sort(out.order.begin(), out.order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return out.mi[a] > out.mi[b]; });
  out.cumulative.setZero(dim + 1);
  for (Eigen::Index j = 0; j < dim; ++j) out.cumulative[j + 1] = out.cumulative[j] + out.mi[out.order[static_cast<std::size_t>(j)]];
  const Eigen::VectorXd x_axis = Eigen::VectorXd::LinSpaced(dim + 1, 0.0, static_cast<double>(dim));
  out.elbow = ElbowSelector(ElbowOptions{.sensitivity = options.sensitivity}).find(x_axis, out.cumulative);

  // Without an elbow (or at 0) the curve singles out nothing, so every dimension is kept.
  Eigen::Index keep = dim;
  if (options.size == EmbeddingSize::top_d) keep = options.top_d;
  else if (options.size == EmbeddingSize::elbow && out.elbow && *out.elbow > 0) keep = *out.elbow;
  out.selected.assign(out.order.begin(), out.order.begin() + keep);
  out.encoder = ExpertEncoder(dim, out.selected);
  out.selected = out.encoder.dims();
  return out;
}

}  // namespace udil
