#pragma once
/// @file
/// k-nearest-neighbour mutual-information estimators: Ross (2014) between a continuous variable
/// (scalar or vector) and a discrete label, and Kraskov-Stoegbauer-Grassberger (2004, algorithm 1)
/// between two continuous variables. Results in nats, clipped below at 0. Depends on Eigen only.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <udil/core/errors.hpp>
#include <udil/stats/detail/digamma.hpp>
#include <udil/stats/detail/kd_tree.hpp>
#include <udil/stats/detail/mi_support.hpp>
#include <udil/stats/detail/radix_sort.hpp>
#include <udil/stats/detail/sorted_line.hpp>

namespace udil {

/// Mutual information by k nearest neighbours, for Scalar = float or double (distances are
/// computed in Scalar, sums in double).
template <class Scalar>
class MIEstimator {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::MIEstimator<Scalar>: Scalar must be float or double.");

 public:
  /// A column vector of Scalar (one MI per column).
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  /// A dense matrix of Scalar, rows = samples.
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// `k` neighbours (scikit-learn's default 3); `threads` workers for estimate_columns (the result
  /// does not depend on it).
  explicit MIEstimator(int k = 3, int threads = 1) : k_(k), threads_(threads) {
    if (k < 1) throw InvalidArgument("udil::MIEstimator: k must be >= 1, got " + std::to_string(k));
    if (threads < 1)
      throw InvalidArgument("udil::MIEstimator: threads must be >= 1, got " +
                            std::to_string(threads));
  }

  /// The number of neighbours k.
  int k() const noexcept { return k_; }
  /// The number of worker threads used by estimate_columns.
  int threads() const noexcept { return threads_; }

  /// Ross's estimate of I(X; Y) in nats, X = the rows of `x` (one continuous variable of
  /// x.cols() >= 1 dimensions; max-norm and per-column unit variance when more than one), Y =
  /// `labels`. Samples whose label occurs once are dropped.
  template <class Derived>
  Scalar estimate(const Eigen::MatrixBase<Derived>& x,
                  const Eigen::Ref<const Eigen::VectorXi>& labels) const {
    check_x_labels(x, labels, "udil::MIEstimator::estimate");
    const detail::LabelClasses classes = detail::group_labels(labels);
    detail::SortedWorkspace<Scalar> ws;
    return ross(x.template cast<Scalar>(), classes, ws);
  }

  /// The Ross estimate of each column of `x` on its own against `labels`, in nats. Columns run on
  /// `threads()` workers; each column's result is the same as `estimate(x.col(j), labels)`.
  template <class Derived>
  Vector estimate_columns(const Eigen::MatrixBase<Derived>& x,
                          const Eigen::Ref<const Eigen::VectorXi>& labels) const {
    check_x_labels(x, labels, "udil::MIEstimator::estimate_columns");
    const detail::LabelClasses classes = detail::group_labels(labels);
    // Columns of a Scalar matrix are read in place; other types are converted once.
    if constexpr (std::is_same_v<typename Derived::Scalar, Scalar>) {
      const Eigen::Ref<const Matrix> xs(x.derived());
      return columns(xs, classes);
    } else {
      const Matrix xs = x.template cast<Scalar>();
      return columns(xs, classes);
    }
  }

  /// The KSG estimate (algorithm 1) of I(X; Y) in nats between two continuous variables given as
  /// rows of `x` and `y` (same number of rows; each column scaled to unit variance; max-norm).
  template <class DX, class DY>
  Scalar estimate_continuous(const Eigen::MatrixBase<DX>& x, const Eigen::MatrixBase<DY>& y) const {
    constexpr const char* where = "udil::MIEstimator::estimate_continuous";
    if (x.rows() != y.rows())
      throw InvalidArgument(std::string(where) + ": x has " + std::to_string(x.rows()) +
                            " rows but y has " + std::to_string(y.rows()));
    if (x.cols() < 1 || y.cols() < 1)
      throw InvalidArgument(std::string(where) + ": x and y need at least one column each");
    if (x.rows() <= k_)
      throw InvalidArgument(std::string(where) + ": " + std::to_string(x.rows()) +
                            " samples are too few for k = " + std::to_string(k_));
    detail::check_finite(x, where, "x");
    detail::check_finite(y, where, "y");
    const Eigen::Index n = x.rows(), dx = x.cols(), dy = y.cols();
    Matrix joint(n, dx + dy);
    joint.leftCols(dx) = x.template cast<Scalar>();
    joint.rightCols(dy) = y.template cast<Scalar>();
    detail::scale_columns(joint);
    const detail::KdTree<Scalar> joint_tree(joint);
    std::vector<Scalar> eps(static_cast<std::size_t>(n));
    std::vector<Scalar> scratch;
    for (Eigen::Index at = 0; at < n; ++at)
      eps[static_cast<std::size_t>(joint_tree.row_at(at))] =
          joint_tree.kth_neighbour_distance(at, k_, scratch);
    const double mean_x = mean_digamma_marginal(joint.leftCols(dx), eps);
    const double mean_y = mean_digamma_marginal(joint.rightCols(dy), eps);
    const double mi = detail::digamma_int(n) + detail::digamma_int(k_) - mean_x - mean_y;
    return static_cast<Scalar>(std::max(0.0, mi));
  }

 private:
  template <class Derived>
  static void check_x_labels(const Eigen::MatrixBase<Derived>& x,
                             const Eigen::Ref<const Eigen::VectorXi>& labels, const char* where) {
    if (x.rows() != labels.size())
      throw InvalidArgument(std::string(where) + ": x has " + std::to_string(x.rows()) +
                            " rows (samples) but labels has " + std::to_string(labels.size()));
    if (x.cols() < 1) throw InvalidArgument(std::string(where) + ": x has no columns");
    detail::check_finite(x, where, "x");
  }

  Vector columns(const Eigen::Ref<const Matrix>& xs, const detail::LabelClasses& classes) const {
    Vector out(xs.cols());
    const auto work = [&](Eigen::Index worker, Eigen::Index workers) {
      detail::SortedWorkspace<Scalar> ws;  // reused across this worker's columns
      for (Eigen::Index c = worker; c < xs.cols(); c += workers)
        out[c] = ross(xs.col(c), classes, ws);
    };
    const Eigen::Index workers =
        std::min<Eigen::Index>(threads_, std::max<Eigen::Index>(xs.cols(), 1));
    std::vector<std::thread> pool;
    for (Eigen::Index w = 1; w < workers; ++w) pool.emplace_back(work, w, workers);
    work(0, workers);
    for (auto& t : pool) t.join();
    return out;
  }

  // mean_i psi(n_i + 1), n_i = points other than i strictly closer than eps_i in this marginal.
  template <class Derived>
  static double mean_digamma_marginal(const Eigen::MatrixBase<Derived>& m,
                                      const std::vector<Scalar>& eps) {
    const Eigen::Index n = m.rows();
    double sum = 0.0;
    const auto add = [&](Eigen::Index within, Scalar e) {
      // `within` counts point i itself whenever eps_i > 0; n_i + 1 is then `within`.
      sum += detail::digamma_int(e > 0 ? within : 1);
    };
    if (m.cols() == 1) {
      const detail::SortedLine<Scalar> line(std::vector<Scalar>(m.col(0).begin(), m.col(0).end()));
      for (Eigen::Index i = 0; i < n; ++i)
        add(line.count_within(m(i, 0), eps[static_cast<std::size_t>(i)]),
            eps[static_cast<std::size_t>(i)]);
    } else {
      const Matrix points = m;
      const detail::KdTree<Scalar> tree(points);
      for (Eigen::Index at = 0; at < n; ++at) {
        const Scalar e = eps[static_cast<std::size_t>(tree.row_at(at))];
        add(tree.count_within(tree.point(at), e), e);
      }
    }
    return sum / static_cast<double>(n);
  }

  // The Ross estimate on the kept samples of `x` (any number of columns).
  template <class Derived>
  Scalar ross(const Eigen::MatrixBase<Derived>& x, const detail::LabelClasses& classes,
              detail::SortedWorkspace<Scalar>& ws) const {
    const Eigen::Index n = static_cast<Eigen::Index>(classes.rows.size());
    std::vector<int> k_of_class(classes.class_size.size());
    for (std::size_t c = 0; c < k_of_class.size(); ++c)
      k_of_class[c] = static_cast<int>(std::min<Eigen::Index>(k_, classes.class_size[c] - 1));
    double sum_m = 0.0;
    if (x.cols() == 1) {
      sum_m = sum_digamma_m_1d(x, classes, k_of_class, ws);
    } else {
      Matrix points(n, x.cols());
      for (Eigen::Index i = 0; i < n; ++i)
        points.row(i) = x.row(classes.rows[static_cast<std::size_t>(i)]);
      detail::scale_columns(points);
      std::vector<Scalar> radius(static_cast<std::size_t>(n));
      kth_in_class_tree(points, classes, k_of_class, radius);
      const detail::KdTree<Scalar> all(points);
      for (Eigen::Index at = 0; at < n; ++at) {
        const Scalar r = radius[static_cast<std::size_t>(all.row_at(at))];
        sum_m += detail::digamma_int(std::max<Eigen::Index>(1, all.count_within(all.point(at), r)));
      }
    }
    double sum_k = 0.0, sum_class = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto c = static_cast<std::size_t>(classes.cls[static_cast<std::size_t>(i)]);
      sum_k += detail::digamma_int(k_of_class[c]);
      sum_class += detail::digamma_int(classes.class_size[c]);
    }
    const double nd = static_cast<double>(n);
    const double mi = detail::digamma_int(n) + (sum_k - sum_class - sum_m) / nd;
    return static_cast<Scalar>(std::max(0.0, mi));
  }

  // 1-D, sum_i psi(m_i): one sort, then everything in sorted order. The k-th neighbour of the same
  // class is found by walking outwards in that class's (sorted) values; m_i by a galloping search
  // outwards in all values, O(log m_i) and cache friendly.
  template <class Derived>
  static double sum_digamma_m_1d(const Eigen::MatrixBase<Derived>& x,
                                 const detail::LabelClasses& classes,
                                 const std::vector<int>& k_of_class,
                                 detail::SortedWorkspace<Scalar>& ws) {
    const auto n = static_cast<Eigen::Index>(classes.rows.size());
    auto& items = ws.items;
    items.resize(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < items.size(); ++i)
      items[i] = {x(classes.rows[i], 0), classes.cls[i]};
    // Equal values may come in any order: they are indistinguishable in every distance below.
    detail::radix_sort_by_value(items, ws.scratch);
    auto& v = ws.values;
    v.resize(items.size());
    auto& by_class = ws.by_class;
    by_class.resize(k_of_class.size());
    for (auto& cv : by_class) cv.clear();
    auto& class_pos = ws.class_pos;
    class_pos.resize(items.size());
    for (std::size_t g = 0; g < items.size(); ++g) {
      v[g] = items[g].v;
      auto& cv = by_class[static_cast<std::size_t>(items[g].cls)];
      class_pos[g] = static_cast<Eigen::Index>(cv.size());
      cv.push_back(items[g].v);
    }
    double sum = 0.0;
    for (Eigen::Index g = 0; g < n; ++g) {
      const auto& cv = by_class[static_cast<std::size_t>(items[static_cast<std::size_t>(g)].cls)];
      const Scalar q = v[static_cast<std::size_t>(g)];
      const Scalar d = kth_distance_sorted(
          cv, class_pos[static_cast<std::size_t>(g)], q,
          k_of_class[static_cast<std::size_t>(items[static_cast<std::size_t>(g)].cls)]);
      // m_i = 1 (the sample itself) + the others strictly closer than d on either side.
      sum +=
          detail::digamma_int(1 + count_closer_left(v, g, q, d) + count_closer_right(v, g, q, d));
    }
    return sum;
  }

  // The k-th smallest |cv[j] - q| over j != p, for q = cv[p] in the sorted values cv (k < size).
  static Scalar kth_distance_sorted(const std::vector<Scalar>& cv, Eigen::Index p, Scalar q,
                                    int k) {
    const auto size = static_cast<Eigen::Index>(cv.size());
    Eigen::Index left = p, right = p + 1;  // next candidates: cv[left - 1] and cv[right]
    Scalar dist = 0;
    for (int step = 0; step < k; ++step) {
      const bool has_left = left > 0, has_right = right < size;
      const Scalar dl = has_left ? q - cv[static_cast<std::size_t>(left - 1)] : Scalar(0);
      const Scalar dr = has_right ? cv[static_cast<std::size_t>(right)] - q : Scalar(0);
      if (has_left && (!has_right || dl <= dr)) {
        dist = dl;
        --left;
      } else {
        dist = dr;
        ++right;
      }
    }
    return dist;
  }

  // #{j < g : q - v[j] < d}: gallop left until a value fails, then bisect the last stride. The
  // predicate is on the rounded difference itself, so it agrees with the distances above.
  static Eigen::Index count_closer_left(const std::vector<Scalar>& v, Eigen::Index g, Scalar q,
                                        Scalar d) {
    Eigen::Index stride = 1;
    while (g - stride >= 0 && q - v[static_cast<std::size_t>(g - stride)] < d) stride *= 2;
    const auto lo = v.begin() + std::max<Eigen::Index>(0, g - stride);
    const auto hi = v.begin() + (g - stride / 2);
    const auto first = std::partition_point(lo, hi, [&](Scalar p) { return q - p >= d; });
    return static_cast<Eigen::Index>(v.begin() + g - first);
  }

  // #{j > g : v[j] - q < d}, the mirror image.
  static Eigen::Index count_closer_right(const std::vector<Scalar>& v, Eigen::Index g, Scalar q,
                                         Scalar d) {
    const auto n = static_cast<Eigen::Index>(v.size());
    Eigen::Index stride = 1;
    while (g + stride < n && v[static_cast<std::size_t>(g + stride)] - q < d) stride *= 2;
    const auto lo = v.begin() + (g + stride / 2 + 1);
    const auto hi = v.begin() + std::min<Eigen::Index>(n, g + stride + 1);
    const auto end = std::partition_point(lo, hi, [&](Scalar p) { return p - q < d; });
    return static_cast<Eigen::Index>(end - (v.begin() + g + 1));
  }

  // Several dimensions: one k-d tree per class.
  static void kth_in_class_tree(const Matrix& points, const detail::LabelClasses& classes,
                                const std::vector<int>& k_of_class, std::vector<Scalar>& radius) {
    std::vector<std::vector<Eigen::Index>> members(classes.class_size.size());
    for (std::size_t i = 0; i < classes.cls.size(); ++i)
      members[static_cast<std::size_t>(classes.cls[i])].push_back(static_cast<Eigen::Index>(i));
    std::vector<Scalar> scratch;
    for (std::size_t c = 0; c < members.size(); ++c) {
      const auto& rows = members[c];
      Matrix sub(static_cast<Eigen::Index>(rows.size()), points.cols());
      for (std::size_t r = 0; r < rows.size(); ++r)
        sub.row(static_cast<Eigen::Index>(r)) = points.row(rows[r]);
      const detail::KdTree<Scalar> tree(sub);
      for (Eigen::Index at = 0; at < tree.size(); ++at)
        radius[static_cast<std::size_t>(rows[static_cast<std::size_t>(tree.row_at(at))])] =
            tree.kth_neighbour_distance(at, k_of_class[c], scratch);
    }
  }

  int k_;
  int threads_;
};

}  // namespace udil
