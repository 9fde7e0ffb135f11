#pragma once
/// @file
/// Internals of MIEstimator: label grouping, input checks, column scaling, reusable buffers.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil {

namespace detail {

// The samples that take part in a Ross estimate: classes with two or more samples.
struct LabelClasses {
  std::vector<Eigen::Index> rows;        // kept sample rows, in input order
  std::vector<int> cls;                  // compact class id of each kept sample
  std::vector<Eigen::Index> class_size;  // samples per compact class
};

inline LabelClasses group_labels(const Eigen::Ref<const Eigen::VectorXi>& labels) {
  std::unordered_map<int, Eigen::Index> count;
  for (Eigen::Index i = 0; i < labels.size(); ++i) ++count[labels[i]];
  // Compact ids in order of first appearance: independent of hashing, so deterministic.
  std::unordered_map<int, int> id;
  LabelClasses out;
  for (Eigen::Index i = 0; i < labels.size(); ++i) {
    if (count[labels[i]] < 2) continue;
    auto [it, inserted] = id.try_emplace(labels[i], static_cast<int>(out.class_size.size()));
    if (inserted) out.class_size.push_back(count[labels[i]]);
    out.rows.push_back(i);
    out.cls.push_back(it->second);
  }
  if (out.rows.empty())
    throw InvalidArgument("udil::MIEstimator: no class has two or more samples (" +
                          std::to_string(labels.size()) +
                          " labels); the mutual information cannot be estimated");
  return out;
}

// Buffers of the 1-D estimator, kept across the columns of estimate_columns so the large arrays
// are not allocated (and page-faulted) again for every column.
template <class Scalar>
struct SortedWorkspace {
  struct Item {
    Scalar v;
    int cls;
  };
  std::vector<Item> items, scratch;           // (value, class), sorted by value
  std::vector<Scalar> values;                 // the sorted values
  std::vector<std::vector<Scalar>> by_class;  // each class's sorted values
  std::vector<Eigen::Index> class_pos;        // position of sorted sample g in its class
};

template <class Derived>
void check_finite(const Eigen::MatrixBase<Derived>& x, const char* where, const char* name) {
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (!std::isfinite(static_cast<double>(x(r, c))))
        throw InvalidArgument(std::string(where) + ": " + name + "(" + std::to_string(r) + ", " +
                              std::to_string(c) + ") is not finite");
}

// Divide each column by its population standard deviation (no centring), as scikit-learn's
// scale(with_mean=False); a constant column is left as it is.
template <class Scalar>
void scale_columns(Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& x) {
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double mean = x.col(c).template cast<double>().mean();
    const double var = (x.col(c).template cast<double>().array() - mean).square().mean();
    if (var > 0.0) x.col(c) /= static_cast<Scalar>(std::sqrt(var));
  }
}

}  // namespace detail

}  // namespace udil
