#pragma once
/// @file
/// Demonstrations on disk, numpy-compatible (see docs/demonstrations-format.md):
/// - .npz with the keys of the Stable-Baselines expert-dataset convention: `obs` (N x d, float32 or
///   float64, required), `episode_starts` (N bool, required; true where a trajectory begins),
///   `actions` (N x a), `rewards` (N), `episode_returns` (one per trajectory), all optional;
/// - .npy holding states only: (T, d) is one trajectory, (E, T, d) is E trajectories of length T.
/// Loading detects the format from the content; saving from the extension (".npy", otherwise .npz)
/// and is atomic. Bad files throw `udil::FileError` naming the file and the problem.

#include <udil/core/demonstrations.hpp>
#include <udil/core/errors.hpp>
#include <udil/io/detail/bytes.hpp>
#include <udil/io/npy.hpp>
#include <udil/io/npz.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace udil {

namespace detail {

/// "NaN" or "infinite", for messages.
inline const char* non_finite_name(double v) { return std::isnan(v) ? "NaN" : "infinite"; }

/// The first problem that makes `demos` unusable, or an empty string. Rules: at least one
/// trajectory; each has at least one state; one state dimension (> 0) for all; finite states; when
/// any trajectory records actions, all do, with one action dimension (> 0) and T or T-1 rows;
/// when any records rewards, all do, one per action row (T or T-1 without actions); all finite.
inline std::string demonstrations_problem(const Demonstrations& demos) {
  const auto& ts = demos.trajectories;
  if (ts.empty()) return "no trajectories";
  const Eigen::Index dim = ts.front().states.cols();
  if (dim == 0) return "trajectory 0: states have no columns";
  bool has_actions = false, has_rewards = false;
  Eigen::Index action_dim = 0;
  for (const Trajectory& t : ts) {
    if (t.actions.size() > 0 || t.actions.cols() > 0) {
      if (!has_actions) action_dim = t.actions.cols();
      has_actions = true;
    }
    has_rewards = has_rewards || t.rewards.size() > 0;
  }
  if (has_actions && action_dim == 0) return "actions have no columns";
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Trajectory& t = ts[i];
    const std::string where = "trajectory " + std::to_string(i);
    const Eigen::Index steps = t.states.rows();
    if (steps == 0) return where + " has no states";
    if (t.states.cols() != dim)
      return where + " has state dimension " + std::to_string(t.states.cols()) +
             ", trajectory 0 has " + std::to_string(dim);
    if (!t.states.allFinite())
      for (Eigen::Index r = 0; r < steps; ++r)
        for (Eigen::Index c = 0; c < dim; ++c)
          if (!std::isfinite(t.states(r, c)))
            return where + ", step " + std::to_string(r) + ": state dimension " +
                   std::to_string(c) + " is " + non_finite_name(t.states(r, c));
    Eigen::Index per_step = steps;  // rows of actions (and entries of rewards)
    if (has_actions) {
      if (t.actions.cols() != action_dim)
        return where + " has action dimension " + std::to_string(t.actions.cols()) + ", expected " +
               std::to_string(action_dim);
      per_step = t.actions.rows();
      if (per_step != steps && per_step != steps - 1)
        return where + " has " + std::to_string(per_step) + " action rows for " +
               std::to_string(steps) + " states (expected T or T-1)";
      if (!t.actions.allFinite())
        for (Eigen::Index r = 0; r < per_step; ++r)
          for (Eigen::Index c = 0; c < action_dim; ++c)
            if (!std::isfinite(t.actions(r, c)))
              return where + ", step " + std::to_string(r) + ": action dimension " +
                     std::to_string(c) + " is " + non_finite_name(t.actions(r, c));
    }
    if (has_rewards) {
      const Eigen::Index n = t.rewards.size();
      if (has_actions ? n != per_step : (n != steps && n != steps - 1))
        return where + " has " + std::to_string(n) + " rewards for " + std::to_string(steps) +
               " states and " +
               (has_actions ? std::to_string(per_step) + " actions" : std::string("no actions")) +
               " (expected one per action, T or T-1)";
      for (Eigen::Index r = 0; r < n; ++r)
        if (!std::isfinite(t.rewards(r)))
          return where + ", step " + std::to_string(r) + ": reward is " +
                 non_finite_name(t.rewards(r));
    }
  }
  return {};
}

/// A 1-D view of `a`: its element count when it is (n,) or (n, 1), else -1.
inline std::int64_t flat_length(const NpyView& a) {
  if (a.shape.size() == 1) return static_cast<std::int64_t>(a.shape[0]);
  if (a.shape.size() == 2 && a.shape[1] == 1) return static_cast<std::int64_t>(a.shape[0]);
  return -1;
}

/// The shape as numpy prints it, e.g. "(3, 4)".
template <class Array>
std::string shape_text(const Array& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.shape.size(); ++i)
    s += (i ? ", " : "") + std::to_string(a.shape[i]);
  return s + (a.shape.size() == 1 ? ",)" : ")");
}

/// True when the file name ends in ".npy" (any case).
inline bool has_npy_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext == ".npy";
}

/// Rows [begin, begin + count) of `a` laid out as NpyArray::to_matrix does, converted to double
/// without converting the rest of the array (a trajectory at a time: no full-size temporary).
/// Fortran-order arrays of more than two dimensions go through to_matrix instead.
inline Eigen::MatrixXd npy_rows(const NpyView& a, Eigen::Index begin, Eigen::Index count) {
  if (a.fortran_order && a.shape.size() > 2) {  // rare: rearrange a copy
    NpyArray copy{a.type, a.shape, a.fortran_order, {a.data.begin(), a.data.end()}};
    if (a.swapped) swap_bytes(copy.data.data(), copy.data.size(), npy_item_size(a.type));
    return copy.to_matrix().middleRows(begin, count);
  }
  if (static_cast<std::uint64_t>(a.data.size()) != a.size() * npy_item_size(a.type))
    throw InvalidArgument("udil::NpyArray: data does not match the shape and type");
  const auto n = static_cast<Eigen::Index>(a.shape.empty() ? 1 : a.shape[0]);
  const auto cols = n == 0 ? Eigen::Index{0} : static_cast<Eigen::Index>(a.size()) / n;
  Eigen::MatrixXd out(count, cols);
  visit_npy_type(a.type, [&](auto tag) {
    using T = decltype(tag);
    const unsigned char* base = a.data.data();
    const bool swapped = a.swapped;
    const auto element = [base, swapped](Eigen::Index k) {
      unsigned char raw[sizeof(T)];
      std::memcpy(raw, base + static_cast<std::size_t>(k) * sizeof(T), sizeof(T));
      if (swapped) std::reverse(raw, raw + sizeof(T));
      T v;
      std::memcpy(&v, raw, sizeof(T));
      return static_cast<double>(v);
    };
    if (a.fortran_order && a.shape.size() == 2) {  // column j of row i at j * n + i
      for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < count; ++i) out(i, j) = element(j * n + begin + i);
    } else {  // C order: row i at (begin + i) * cols
      for (Eigen::Index i = 0; i < count; ++i)
        for (Eigen::Index j = 0; j < cols; ++j) out(i, j) = element((begin + i) * cols + j);
    }
  });
  return out;
}

/// The state array of a demonstrations file must be float32 or float64.
template <class Array>
void require_float(const Array& a, const std::string& name, const std::string& path) {
  if (a.type != NpyType::float32 && a.type != NpyType::float64)
    throw FileError(path, name + " has dtype '" + std::string(npy_type_code(a.type)) +
                              "'; expected float32 (f4) or float64 (f8)");
}

}  // namespace detail

/// Checks that `demos` can be used and throws InvalidArgument naming `demos.source`, the
/// trajectory, step and dimension otherwise: at least one trajectory, none empty, one state
/// dimension, finite values; actions (if any trajectory has them: all, one dimension, T or T-1
/// rows) and rewards (if any: all, one per action row) likewise.
inline void validate_demonstrations(const Demonstrations& demos) {
  const std::string problem = detail::demonstrations_problem(demos);
  if (!problem.empty())
    throw InvalidArgument((demos.source.empty() ? std::string("demonstrations") : demos.source) +
                          ": " + problem);
}

namespace detail {

/// demonstrations_from_npz on views of the arrays (no copy of the file's elements).
inline Demonstrations demonstrations_from_views(const std::map<std::string, NpyView>& arrays,
                                                const std::string& path) {
  const auto get = [&](const char* key) -> const NpyView* {
    const auto it = arrays.find(key);
    return it == arrays.end() ? nullptr : &it->second;
  };
  const NpyView* obs_array = get("obs");
  if (!obs_array) {
    std::string keys;
    for (const auto& [k, v] : arrays) keys += (keys.empty() ? "" : ", ") + k;
    throw FileError(
        path, "no 'obs' array (keys present: " + (keys.empty() ? std::string("none") : keys) + ")");
  }
  detail::require_float(*obs_array, "obs", path);
  if (obs_array->shape.empty()) throw FileError(path, "obs is a 0-d array; expected shape (N, d)");
  const std::uint64_t n = obs_array->shape[0];
  if (n == 0) throw FileError(path, "obs has no rows");
  if (obs_array->size() == 0)
    throw FileError(path,
                    "obs has shape " + detail::shape_text(*obs_array) + ": no state dimensions");

  const NpyView* starts_array = get("episode_starts");
  if (!starts_array)
    throw FileError(path, "no 'episode_starts' array (required: true where a trajectory begins)");
  if (starts_array->type != NpyType::boolean)
    throw FileError(path, "episode_starts has dtype '" +
                              std::string(npy_type_code(starts_array->type)) +
                              "'; expected bool (b1)");
  if (detail::flat_length(*starts_array) != static_cast<std::int64_t>(n))
    throw FileError(path, "episode_starts has shape " + detail::shape_text(*starts_array) +
                              ", obs has " + std::to_string(n) + " rows");
  if (starts_array->data.size() != n)
    throw InvalidArgument(
        "udil::demonstrations_from_npz: episode_starts holds the wrong number of bytes");
  std::vector<Eigen::Index> starts{0};
  for (std::uint64_t i = 1; i < n; ++i)
    if (starts_array->data[i] != 0) starts.push_back(static_cast<Eigen::Index>(i));

  const NpyView* actions_array = get("actions");
  if (actions_array) {
    if (actions_array->shape.empty() || actions_array->shape[0] != n)
      throw FileError(path, "actions has shape " + detail::shape_text(*actions_array) +
                                ", obs has " + std::to_string(n) + " rows");
    if (actions_array->size() == 0) throw FileError(path, "actions has no columns");
  }
  const NpyView* rewards_array = get("rewards");
  if (rewards_array && detail::flat_length(*rewards_array) != static_cast<std::int64_t>(n))
    throw FileError(path, "rewards has shape " + detail::shape_text(*rewards_array) + ", obs has " +
                              std::to_string(n) + " rows");
  if (const NpyView* returns = get("episode_returns");
      returns && detail::flat_length(*returns) != static_cast<std::int64_t>(starts.size()))
    throw FileError(path, "episode_returns has shape " + detail::shape_text(*returns) +
                              " but episode_starts marks " + std::to_string(starts.size()) +
                              " trajectories");

  const Eigen::VectorXd rewards =
      rewards_array ? Eigen::VectorXd(
                          detail::npy_rows(*rewards_array, 0, static_cast<Eigen::Index>(n)).col(0))
                    : Eigen::VectorXd();
  Demonstrations demos;
  demos.source = path;
  demos.trajectories.resize(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Eigen::Index begin = starts[i];
    const Eigen::Index steps =
        (i + 1 < starts.size() ? starts[i + 1] : static_cast<Eigen::Index>(n)) - begin;
    Trajectory& t = demos.trajectories[i];
    t.states = detail::npy_rows(*obs_array, begin, steps);
    if (!t.states.allFinite())
      for (Eigen::Index r = 0; r < steps; ++r)
        for (Eigen::Index c = 0; c < t.states.cols(); ++c)
          if (!std::isfinite(t.states(r, c)))
            throw FileError(path, "obs row " + std::to_string(begin + r) + " (trajectory " +
                                      std::to_string(i) + ", step " + std::to_string(r) +
                                      "), column " + std::to_string(c) + " is " +
                                      detail::non_finite_name(t.states(r, c)));
    if (actions_array) t.actions = detail::npy_rows(*actions_array, begin, steps);
    if (rewards_array) t.rewards = rewards.segment(begin, steps);
    const bool no_last_action =
        (actions_array || rewards_array) &&
        (!actions_array || t.actions.row(steps - 1).array().isNaN().all()) &&
        (!rewards_array || std::isnan(t.rewards(steps - 1)));
    if (no_last_action) {
      if (actions_array) t.actions = t.actions.topRows(steps - 1).eval();
      if (rewards_array) t.rewards = t.rewards.head(steps - 1).eval();
    }
  }
  if (const std::string problem = detail::demonstrations_problem(demos); !problem.empty())
    throw FileError(path, problem);
  return demos;
}

}  // namespace detail

/// Demonstrations from the arrays of a Stable-Baselines expert dataset (see the file comment).
/// `path` becomes `source` and names the file in errors. A trajectory whose last row has no action
/// (all-NaN actions and NaN reward, as save_demonstrations writes for T-1 actions) loses that row
/// of actions and rewards. Unknown keys are ignored.
inline Demonstrations demonstrations_from_npz(const NpzArchive& arrays, const std::string& path) {
  std::map<std::string, detail::NpyView> views;
  for (const auto& [key, array] : arrays) views.emplace(key, detail::view_of(array));
  return detail::demonstrations_from_views(views, path);
}

/// The arrays save_demonstrations writes to an .npz (Stable-Baselines keys; see the file comment).
/// Trajectories with T-1 actions get an all-NaN action row and a NaN reward at their last state;
/// `episode_returns` is the sum of each trajectory's rewards. Throws InvalidArgument when `demos`
/// fails validate_demonstrations.
inline NpzArchive demonstrations_to_npz(const Demonstrations& demos) {
  validate_demonstrations(demos);
  const Eigen::Index n = demos.total_states(), dim = demos.state_dim();
  const auto& ts = demos.trajectories;
  const bool has_actions = ts.front().actions.cols() > 0;
  const bool has_rewards =
      std::any_of(ts.begin(), ts.end(), [](const Trajectory& t) { return t.rewards.size() > 0; });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd obs(n, dim);
  Eigen::Matrix<bool, Eigen::Dynamic, 1> starts = Eigen::Matrix<bool, Eigen::Dynamic, 1>::Zero(n);
  Eigen::MatrixXd actions =
      Eigen::MatrixXd::Constant(has_actions ? n : 0, ts.front().actions.cols(), nan);
  Eigen::VectorXd rewards = Eigen::VectorXd::Constant(has_rewards ? n : 0, nan);
  Eigen::VectorXd returns = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ts.size()));
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Trajectory& t = ts[i];
    obs.middleRows(row, t.states.rows()) = t.states;
    starts(row) = true;
    if (has_actions) actions.middleRows(row, t.actions.rows()) = t.actions;
    if (has_rewards) {
      rewards.segment(row, t.rewards.size()) = t.rewards;
      returns(static_cast<Eigen::Index>(i)) = t.rewards.sum();
    }
    row += t.states.rows();
  }
  NpzArchive arrays;
  arrays["obs"] = NpyArray::from_eigen(obs);
  arrays["episode_starts"] = NpyArray::from_eigen(starts);
  if (has_actions) arrays["actions"] = NpyArray::from_eigen(actions);
  if (has_rewards) {
    arrays["rewards"] = NpyArray::from_eigen(rewards);
    arrays["episode_returns"] = NpyArray::from_eigen(returns);
  }
  return arrays;
}

/// Demonstrations from a states-only .npy array: (T,) or (T, d) is one trajectory, (E, T, d) is E
/// trajectories of T states. float32 or float64 only.
inline Demonstrations demonstrations_from_npy(const NpyArray& array, const std::string& path) {
  detail::require_float(array, "the array", path);
  const auto& s = array.shape;
  if (s.empty() || s.size() > 3)
    throw FileError(path, "the array has shape " + detail::shape_text(array) +
                              "; expected (T, d) or (E, T, d)");
  if (array.size() == 0)
    throw FileError(path, "the array has shape " + detail::shape_text(array) + ": no states");
  Demonstrations demos;
  demos.source = path;
  if (s.size() <= 2) {
    demos.trajectories.push_back({array.to_matrix<double>(), {}, {}});
  } else {
    const auto steps = static_cast<Eigen::Index>(s[1]), dim = static_cast<Eigen::Index>(s[2]);
    const Eigen::VectorXd flat = array.to_vector<double>();  // C order: trajectory, step, dimension
    demos.trajectories.resize(static_cast<std::size_t>(s[0]));
    for (std::size_t e = 0; e < demos.trajectories.size(); ++e)
      demos.trajectories[e].states =
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              flat.data() + static_cast<Eigen::Index>(e) * steps * dim, steps, dim);
  }
  if (const std::string problem = detail::demonstrations_problem(demos); !problem.empty())
    throw FileError(path, problem);
  return demos;
}

/// Demonstrations from the bytes of an .npz or .npy file (told apart by their magic); `path`
/// becomes `source` and names the file in errors.
inline Demonstrations parse_demonstrations(detail::ByteView bytes, const std::string& path) {
  if (bytes.empty()) throw FileError(path, "the file is empty");
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == 'K') {
    std::deque<detail::Bytes> inflated;
    return detail::demonstrations_from_views(detail::parse_npz_views(bytes, path, inflated), path);
  }
  if (bytes[0] == 0x93) return demonstrations_from_npy(parse_npy(bytes, path), path);
  throw FileError(path, "bad magic: neither an .npz (zip) nor an .npy file");
}

/// Loads demonstrations from the .npz or .npy file at `path` (see the file comment); the result's
/// `source` is `path`. Throws FileError naming the file and the problem.
inline Demonstrations load_demonstrations(const std::string& path) {
  return parse_demonstrations(detail::read_file(path).view(), path);
}

/// Saves `demos` atomically (an existing file is replaced whole or left untouched): states only
/// to an .npy when `path` ends in ".npy" (all trajectories of one length; no actions or rewards),
/// otherwise an .npz with Stable-Baselines keys, deflate-compressed when `compress`. Throws
/// InvalidArgument for demonstrations that fail validation or do not fit the format.
inline void save_demonstrations(const std::string& path, const Demonstrations& demos,
                                bool compress = true) {
  if (!detail::has_npy_extension(path)) {
    write_npz(path, demonstrations_to_npz(demos), compress);
    return;
  }
  validate_demonstrations(demos);
  const auto& ts = demos.trajectories;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (ts[i].actions.size() > 0 || ts[i].rewards.size() > 0)
      throw InvalidArgument(path + ": an .npy file holds states only; trajectory " +
                            std::to_string(i) +
                            " has actions or rewards (save to .npz to keep them)");
    if (ts[i].states.rows() != ts.front().states.rows())
      throw InvalidArgument(path + ": an .npy file holds trajectories of one length; trajectory " +
                            std::to_string(i) + " has " + std::to_string(ts[i].states.rows()) +
                            " states, trajectory 0 has " +
                            std::to_string(ts.front().states.rows()) + " (save to .npz instead)");
  }
  if (ts.size() == 1) {
    write_npy(path, NpyArray::from_eigen(ts.front().states));
    return;
  }
  const Eigen::Index steps = ts.front().states.rows(), dim = demos.state_dim();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> stacked(
      static_cast<Eigen::Index>(ts.size()) * steps, dim);
  for (std::size_t e = 0; e < ts.size(); ++e)
    stacked.middleRows(static_cast<Eigen::Index>(e) * steps, steps) = ts[e].states;
  NpyArray array = NpyArray::from_eigen(stacked);
  array.shape = {ts.size(), static_cast<std::uint64_t>(steps), static_cast<std::uint64_t>(dim)};
  write_npy(path, array);
}

}  // namespace udil
