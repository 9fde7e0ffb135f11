#pragma once
/// @file
/// Checkpoint entries the learners share: the settings the run was trained under (also in
/// `run_agent` checkpoints), the learning curve so far and the training statistics (each running
/// mean's sum and count with the value last taken from it), so that a resumed learner reports what
/// the uninterrupted one would have.

#include <udil/core/errors.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/io/settings_record.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace udil::detail {

/// The checkpoint entry holding the settings (a `SettingsRecord`'s text).
inline constexpr const char* settings_entry = "settings";

/// Store the settings `config.record` lists.
template <class Config>
void put_settings(Checkpoint& c, const Config& config) {
  SettingsRecord r;
  config.record(r);
  c.put_text(settings_entry, r.text());
}

/// How `config` differs from the settings stored in `c` (nothing for a checkpoint written before
/// settings were stored). With `ChangedSettings::refuse` a difference throws `ChangedSettingsError`
/// naming the file and every changed setting.
template <class Config>
std::vector<std::string> check_settings(const Checkpoint& c, const Config& config,
                                        ChangedSettings on_change) {
  if (!c.contains(settings_entry)) return {};
  SettingsRecord now;
  config.record(now);
  const std::vector<std::string> changes =
      SettingsRecord::parse(c.text(settings_entry), c.source()).differences(now);
  if (!changes.empty() && on_change == ChangedSettings::refuse)
    throw ChangedSettingsError(c.source(), changes);
  return changes;
}

/// Store `curve` (points with env_steps, mean, standard_error) under `name`, one column each.
template <class Point>
void put_learning_curve(Checkpoint& c, const std::string& name, const std::vector<Point>& curve) {
  Eigen::MatrixXd m(3, static_cast<Eigen::Index>(curve.size()));
  for (std::size_t i = 0; i < curve.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) << static_cast<double>(curve[i].env_steps), curve[i].mean,
        curve[i].standard_error;
  c.put(name, m);
}

/// The curve stored by `put_learning_curve`.
template <class Point>
std::vector<Point> get_learning_curve(const Checkpoint& c, const std::string& name) {
  const Eigen::MatrixXd m = c.matrix<double>(name);
  std::vector<Point> curve;
  for (Eigen::Index i = 0; i < m.cols(); ++i)
    curve.push_back({static_cast<std::uint64_t>(m(0, i)), m(1, i), m(2, i)});
  return curve;
}

/// Store the statistics `fields` (pairs of a `RunningMean*` and the `double*` last taken from it)
/// under `name`, one column of sum, count, value each.
template <class Fields>
void put_statistics(Checkpoint& c, const std::string& name, const Fields& fields) {
  Eigen::MatrixXd m(3, static_cast<Eigen::Index>(fields.size()));
  Eigen::Index col = 0;
  for (const auto& [running, value] : fields)
    m.col(col++) << running->sum(), static_cast<double>(running->count()), *value;
  c.put(name, m);
}

/// Restore the statistics stored by `put_statistics` into `fields` (the same fields, in order).
/// A checkpoint from a build that kept fewer statistics (new ones are appended) restores those it
/// has and leaves the rest empty until the next evaluation; one with more is rejected.
template <class Fields>
void get_statistics(const Checkpoint& c, const std::string& name, const Fields& fields) {
  const Eigen::MatrixXd m = c.matrix<double>(name);
  const auto expected = static_cast<Eigen::Index>(fields.size());
  if (m.rows() != 3 || m.cols() > expected)
    throw FileError(c.source(), "checkpoint entry '" + name + "' is " + std::to_string(m.rows()) +
                                    "x" + std::to_string(m.cols()) + ", expected 3 rows and at most " +
                                    std::to_string(expected) + " statistics");
  Eigen::Index col = 0;
  for (const auto& [running, value] : fields) {
    if (col < m.cols()) {
      running->restore(m(0, col), static_cast<std::uint64_t>(m(1, col)));
      *value = m(2, col);
    } else {
      running->restore(0.0, 0);
      *value = std::nan("");
    }
    ++col;
  }
}

}  // namespace udil::detail
