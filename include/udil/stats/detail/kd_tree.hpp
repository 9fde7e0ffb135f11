#pragma once
/// @file
/// A static k-d tree under the max-norm (Chebyshev distance), written for the k-NN mutual
/// information estimators: the distance to the k-th neighbour of a point, and the number of points
/// strictly inside a radius. Points are copied in tree order so a leaf is one contiguous block.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace udil::detail {

/// A k-d tree over n points of dimension dim, queried with the max-norm.
template <class Scalar>
class KdTree {
 public:
  /// Builds the tree over the rows of `points` (n x dim). O(n log n).
  explicit KdTree(
      const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& points,
      Eigen::Index leaf_size = 12)
      : n_(points.rows()), dim_(points.cols()), leaf_size_(std::max<Eigen::Index>(leaf_size, 1)) {
    order_.resize(static_cast<std::size_t>(n_));
    std::iota(order_.begin(), order_.end(), Eigen::Index{0});
    nodes_.reserve(static_cast<std::size_t>(2 * (n_ / leaf_size_ + 1)));
    if (n_ > 0) build(points, 0, n_);
    keys_ = {};
    data_.resize(static_cast<std::size_t>(n_ * dim_));
    for (Eigen::Index i = 0; i < n_; ++i)
      for (Eigen::Index d = 0; d < dim_; ++d)
        data_[static_cast<std::size_t>(i * dim_ + d)] =
            points(order_[static_cast<std::size_t>(i)], d);
  }

  /// The max-norm distance from the point at tree position `at` to its k-th nearest neighbour
  /// among the other points (1 <= k < n). `best` is scratch space. Visiting points in tree order
  /// (at = 0, 1, ...) keeps consecutive queries in the same part of the tree: cache friendly.
  Scalar kth_neighbour_distance(Eigen::Index at, int k, std::vector<Scalar>& best) const {
    best.assign(static_cast<std::size_t>(k), std::numeric_limits<Scalar>::infinity());
    knn(0, point(at), at, best);
    return best.back();
  }

  /// The number of points p with max-norm distance |p - q| < r (a point equal to q included).
  Eigen::Index count_within(const Scalar* q, Scalar r) const { return n_ > 0 ? count(0, q, r) : 0; }

  /// The coordinates of the point at tree position `at`.
  const Scalar* point(Eigen::Index at) const { return data_.data() + at * dim_; }
  /// The build-matrix row of the point at tree position `at`.
  Eigen::Index row_at(Eigen::Index at) const { return order_[static_cast<std::size_t>(at)]; }
  /// The number of points.
  Eigen::Index size() const noexcept { return n_; }

 private:
  struct Node {
    Eigen::Index begin, end;  // range of tree-ordered points
    int left = -1, right = -1;
  };

  const Scalar* lo(int node) const {
    return box_.data() + static_cast<std::size_t>(node) * 2 * dim_;
  }
  const Scalar* hi(int node) const { return lo(node) + dim_; }

  int build(const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& points,
            Eigen::Index begin, Eigen::Index end) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({begin, end});
    box_.resize(box_.size() + static_cast<std::size_t>(2 * dim_));
    Scalar* lo_ = box_.data() + static_cast<std::size_t>(id) * 2 * dim_;
    Scalar* hi_ = lo_ + dim_;
    for (Eigen::Index d = 0; d < dim_; ++d) {
      lo_[d] = std::numeric_limits<Scalar>::infinity();
      hi_[d] = -std::numeric_limits<Scalar>::infinity();
    }
    for (Eigen::Index i = begin; i < end; ++i) {
      const Eigen::Index row = order_[static_cast<std::size_t>(i)];
      for (Eigen::Index d = 0; d < dim_; ++d) {
        lo_[d] = std::min(lo_[d], points(row, d));
        hi_[d] = std::max(hi_[d], points(row, d));
      }
    }
    if (end - begin <= leaf_size_) return id;
    // Split the widest side at the median: balanced depth, boxes close to cubes (max-norm balls).
    Eigen::Index split_dim = 0;
    for (Eigen::Index d = 1; d < dim_; ++d)
      if (hi_[d] - lo_[d] > hi_[split_dim] - lo_[split_dim]) split_dim = d;
    if (!(hi_[split_dim] > lo_[split_dim])) return id;  // all points equal: keep one leaf
    const Eigen::Index mid = begin + (end - begin) / 2;
    // Select on contiguous (key, row) pairs rather than through the column-major matrix; the
    // row breaks ties, so the order is total and the tree deterministic.
    keys_.resize(static_cast<std::size_t>(end - begin));
    for (Eigen::Index i = begin; i < end; ++i) {
      const Eigen::Index row = order_[static_cast<std::size_t>(i)];
      keys_[static_cast<std::size_t>(i - begin)] = {points(row, split_dim), row};
    }
    std::nth_element(keys_.begin(), keys_.begin() + (mid - begin), keys_.end());
    for (Eigen::Index i = begin; i < end; ++i)
      order_[static_cast<std::size_t>(i)] = keys_[static_cast<std::size_t>(i - begin)].second;
    const int left = build(points, begin, mid);
    const int right = build(points, mid, end);
    nodes_[static_cast<std::size_t>(id)].left = left;
    nodes_[static_cast<std::size_t>(id)].right = right;
    return id;
  }

  // Smallest max-norm distance from q to the node's bounding box.
  Scalar box_distance(int node, const Scalar* q) const {
    const Scalar* l = lo(node);
    const Scalar* h = hi(node);
    Scalar dist = 0;
    for (Eigen::Index d = 0; d < dim_; ++d) dist = std::max({dist, l[d] - q[d], q[d] - h[d]});
    return dist;
  }

  // Largest max-norm distance from q to any point of the node's bounding box.
  Scalar box_far_distance(int node, const Scalar* q) const {
    const Scalar* l = lo(node);
    const Scalar* h = hi(node);
    Scalar dist = 0;
    for (Eigen::Index d = 0; d < dim_; ++d) dist = std::max({dist, q[d] - l[d], h[d] - q[d]});
    return dist;
  }

  Scalar distance(const Scalar* p, const Scalar* q) const {
    Scalar dist = 0;
    for (Eigen::Index d = 0; d < dim_; ++d) dist = std::max(dist, std::abs(p[d] - q[d]));
    return dist;
  }

  void knn(int node_id, const Scalar* q, Eigen::Index skip, std::vector<Scalar>& best) const {
    const Node& node = nodes_[static_cast<std::size_t>(node_id)];
    if (node.left < 0) {
      for (Eigen::Index i = node.begin; i < node.end; ++i) {
        if (i == skip) continue;
        const Scalar dist = distance(point(i), q);
        if (dist < best.back()) {
          auto it = std::upper_bound(best.begin(), best.end(), dist);
          std::copy_backward(it, best.end() - 1, best.end());
          *it = dist;
        }
      }
      return;
    }
    const Scalar dl = box_distance(node.left, q);
    const Scalar dr = box_distance(node.right, q);
    const int first = dl <= dr ? node.left : node.right;
    const int second = dl <= dr ? node.right : node.left;
    if (std::min(dl, dr) < best.back()) knn(first, q, skip, best);
    if (std::max(dl, dr) < best.back()) knn(second, q, skip, best);
  }

  Eigen::Index count(int node_id, const Scalar* q, Scalar r) const {
    if (box_distance(node_id, q) >= r) return 0;
    const Node& node = nodes_[static_cast<std::size_t>(node_id)];
    if (box_far_distance(node_id, q) < r) return node.end - node.begin;
    if (node.left < 0) {
      Eigen::Index c = 0;
      for (Eigen::Index i = node.begin; i < node.end; ++i) c += distance(point(i), q) < r ? 1 : 0;
      return c;
    }
    return count(node.left, q, r) + count(node.right, q, r);
  }

  Eigen::Index n_, dim_, leaf_size_;
  std::vector<Eigen::Index> order_;  // tree order -> build row
  std::vector<Scalar> data_;         // points in tree order, row-major
  std::vector<Node> nodes_;
  std::vector<Scalar> box_;                            // per node: lo[dim], hi[dim]
  std::vector<std::pair<Scalar, Eigen::Index>> keys_;  // scratch of build()
};

}  // namespace udil::detail
