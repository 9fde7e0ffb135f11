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
#include <udil/embedding/detail/check_demonstrations.hpp>
#include <udil/embedding/embedding_options.hpp>
#include <udil/embedding/expert_encoder.hpp>
#include <udil/stats/elbow.hpp>
#include <udil/stats/mi_estimator.hpp>

namespace udil {

/// The result: per-dimension MI, the curve, the elbow and the encoder f.
struct TaskRelevantEmbedding {
  Eigen::VectorXd mi;  ///< MI (nats) between dimension n's transition and the expert/random label.
  std::vector<Eigen::Index> order;  ///< Dimensions by decreasing MI (ties: lower index first).
  Eigen::VectorXd
      cumulative;  ///< cumulative[j] = summed MI of the j best dimensions, j = 0..state_dim.
  std::optional<Eigen::Index>
      elbow;  ///< The elbow j of `cumulative` (Kneedle, concave increasing), if there is one.
  std::vector<Eigen::Index> selected;  ///< The kept dimensions, increasing (= encoder.dims()).
  ExpertEncoder encoder;               ///< f: state -> z = the selected dimensions.
  Eigen::Index transitions =
      0;  ///< Expert transitions used (as many pseudo-random ones were drawn).
};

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
    throw InvalidArgument(
        "udil::find_task_relevant_embedding(" + demos.source + "): " + std::to_string(m) +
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
  for (Eigen::Index j = 0; j < dim; ++j)
    out.cumulative[j + 1] = out.cumulative[j] + out.mi[out.order[static_cast<std::size_t>(j)]];
  const Eigen::VectorXd x_axis = Eigen::VectorXd::LinSpaced(dim + 1, 0.0, static_cast<double>(dim));
  out.elbow =
      ElbowSelector(ElbowOptions{.sensitivity = options.sensitivity}).find(x_axis, out.cumulative);

  // Without an elbow (or at 0) the curve singles out nothing, so every dimension is kept.
  Eigen::Index keep = dim;
  if (options.size == EmbeddingSize::top_d)
    keep = options.top_d;
  else if (options.size == EmbeddingSize::elbow && out.elbow && *out.elbow > 0)
    keep = *out.elbow;
  out.selected.assign(out.order.begin(), out.order.begin() + keep);
  out.encoder = ExpertEncoder(dim, out.selected);
  out.selected = out.encoder.dims();
  return out;
}

}  // namespace udil
