#pragma once
/// @file
/// Learning curves over seeds, as the paper reports them: read the per-run CSV files the imitation
/// programs write (`--csv`), average the runs of one method into a mean curve with its standard
/// error across runs, and summarise the final point as a markdown table row.
///
/// Runs that disagree on their evaluation steps are aggregated on the steps that all of them have
/// (so every point of a curve has the same number of runs); how many evaluations of each run were
/// left out is reported in `AggregateCurve::dropped`. No common step at all is an error.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <istream>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil::examples {

/// One evaluation of one run: a row of a run CSV, the column that is read.
struct RunPoint {
  std::uint64_t env_steps = 0;  ///< Learner env steps at the evaluation.
  double value = 0.0;           ///< The column's value (score_mean: mean task metric).
  double standard_error = 0.0;  ///< score_standard_error for score_mean; 0 for other columns.
};

/// The learning curve of one run (one seed), as read from its CSV file.
struct RunCurve {
  std::string source;            ///< Where it was read from (file name), for messages.
  std::vector<RunPoint> points;  ///< Evaluations, env_steps strictly increasing.
};

/// One point of a curve aggregated over runs.
struct CurvePoint {
  std::uint64_t env_steps = 0;     ///< Env steps shared by all runs.
  double mean = 0.0;               ///< Mean over runs of their value.
  double standard_error = 0.0;     ///< Sample sd over runs / sqrt(runs); 0 for one run.
  std::vector<double> run_scores;  ///< Each run's value at this step, in run order.
};

/// A method's learning curve over seeds.
struct AggregateCurve {
  std::size_t runs = 0;              ///< Number of runs (each point has all of them).
  std::vector<CurvePoint> points;    ///< At the steps common to all runs, increasing.
  std::vector<std::size_t> dropped;  ///< Per run: evaluations at steps not shared by all runs.

  /// The last common point (the final-performance summary); never empty after aggregate_runs.
  const CurvePoint& final_point() const { return points.back(); }
};

namespace detail {

inline std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// Appending, not "'" + std::string(s), which trips GCC 12's false -Wrestrict positive.
inline std::string quoted(std::string_view s) {
  std::string q(1, '\'');
  q.append(s);
  q += '\'';
  return q;
}

inline std::vector<std::string_view> split_fields(std::string_view row) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = row.find(',', start);
    fields.push_back(trim(row.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace detail

/// Parses a run CSV from `in` and reads its column `column` (by name); `source` names it in
/// messages. The header names the columns and must have env_steps and `column`; for score_mean
/// the score_standard_error column is read too, if there is one. Blank lines are skipped. In
/// another column than score_mean, a NaN (a statistic not measured yet) leaves the row out.
/// Throws FileError ("source: line L, column C (name): problem") for a header without those
/// names or with a name twice, a row with another number of fields than the header, a field read
/// that is not a number (env_steps: a non-negative integer), a NaN or infinite score_mean, a
/// non-finite or negative score_standard_error, env_steps that do not strictly increase, and a file
/// with no rows.
inline RunCurve parse_run_csv(std::istream& in, const std::string& source,
                              const std::string& column = "score_mean") {
  RunCurve run{source, {}};
  std::vector<std::string> names;
  std::size_t steps_at = 0, value_at = 0, error_at = 0;
  bool has_error = false;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view row = detail::trim(line);
    if (row.empty()) continue;
    const auto fail = [&](const std::string& problem) -> void {
      throw FileError(source, "line " + std::to_string(line_number) + ", " + problem);
    };
    const std::vector<std::string_view> fields = detail::split_fields(row);
    if (names.empty()) {
      for (const std::string_view f : fields) {
        if (std::find(names.begin(), names.end(), f) != names.end())
          fail("the header names column " + detail::quoted(f) + " twice");
        names.emplace_back(f);
      }
      const auto find = [&](const std::string& name, std::size_t& at) {
        at = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
        return at < names.size();
      };
      if (!find("env_steps", steps_at) || !find(column, value_at))
        fail("the header must name the columns env_steps and " + column + ", got " +
             detail::quoted(row));
      has_error = column == "score_mean" && find("score_standard_error", error_at);
      continue;
    }
    if (fields.size() != names.size())
      fail("expected " + std::to_string(names.size()) +
           " comma-separated fields as in the header, got " + std::to_string(fields.size()));
    const auto where = [&](std::size_t at) {
      return "column " + std::to_string(at + 1) + " (" + names[at] + "): ";
    };
    const auto number = [&](std::size_t at) {
      double v = 0.0;
      const std::string_view f = fields[at];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || ec != std::errc{} || end != f.data() + f.size())
        fail(where(at) + detail::quoted(f) + " is not a number");
      return v;
    };
    RunPoint p;
    {
      const std::string_view f = fields[steps_at];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), p.env_steps);
      if (f.empty() || ec != std::errc{} || end != f.data() + f.size())
        fail(where(steps_at) + detail::quoted(f) + " is not a non-negative integer");
    }
    if (!run.points.empty() && p.env_steps <= run.points.back().env_steps)
      fail(where(steps_at) + std::to_string(p.env_steps) + " does not increase (previous row: " +
           std::to_string(run.points.back().env_steps) + ")");
    p.value = number(value_at);
    if (column != "score_mean" && std::isnan(p.value)) continue;
    if (!std::isfinite(p.value)) fail(where(value_at) + detail::quoted(fields[value_at]) + " is not finite");
    if (has_error) {
      p.standard_error = number(error_at);
      if (!std::isfinite(p.standard_error))
        fail(where(error_at) + detail::quoted(fields[error_at]) + " is not finite");
      if (p.standard_error < 0.0) fail(where(error_at) + detail::quoted(fields[error_at]) + " is negative");
    }
    run.points.push_back(p);
  }
  if (names.empty()) throw FileError(source, "empty: no header");
  if (run.points.empty()) throw FileError(source, "no evaluation rows after the header");
  return run;
}

/// Reads column `column` of the run CSV file `path` (see parse_run_csv). Throws FileError if it
/// cannot be opened.
inline RunCurve read_run_csv(const std::string& path, const std::string& column = "score_mean") {
  std::ifstream in(path);
  if (!in) throw FileError(path, "cannot open for reading");
  return parse_run_csv(in, path, column);
}

/// `run` without its evaluations after `last_steps` env steps (a budget shorter than the run's).
/// Throws InvalidArgument if none is left.
inline RunCurve up_to(RunCurve run, std::uint64_t last_steps) {
  std::erase_if(run.points, [&](const RunPoint& p) { return p.env_steps > last_steps; });
  if (run.points.empty())
    throw InvalidArgument(run.source + ": no evaluation at or before " +
                          std::to_string(last_steps) + " env steps");
  return run;
}

/// Aggregates the runs of one method (seeds) at the env steps present in every run: mean of their
/// values and its standard error across runs (sample standard deviation / sqrt(runs), 0 for a
/// single run). Throws InvalidArgument for no runs, a run without points, or runs that share no
/// step.
inline AggregateCurve aggregate_runs(std::span<const RunCurve> runs) {
  if (runs.empty()) throw InvalidArgument("aggregate_runs: no runs");
  for (const RunCurve& r : runs)
    if (r.points.empty())
      throw InvalidArgument("aggregate_runs: run " + r.source + " has no points");
  // Both sides are sorted, so the common steps are an ordered intersection.
  std::vector<std::uint64_t> common;
  for (const RunPoint& p : runs.front().points) common.push_back(p.env_steps);
  for (const RunCurve& r : runs.subspan(1)) {
    std::vector<std::uint64_t> steps, kept;
    for (const RunPoint& p : r.points) steps.push_back(p.env_steps);
    std::set_intersection(common.begin(), common.end(), steps.begin(), steps.end(),
                          std::back_inserter(kept));
    common = std::move(kept);
  }
  if (common.empty()) {
    std::string ranges;
    for (const RunCurve& r : runs)
      ranges += "\n  " + r.source + ": " + std::to_string(r.points.size()) +
                " evaluations, steps " + std::to_string(r.points.front().env_steps) + " .. " +
                std::to_string(r.points.back().env_steps);
    throw InvalidArgument("aggregate_runs: the runs have no evaluation step in common:" + ranges);
  }

  AggregateCurve curve{runs.size(), {}, {}};
  curve.points.resize(common.size());
  for (std::size_t i = 0; i < common.size(); ++i) curve.points[i].env_steps = common[i];
  for (const RunCurve& r : runs) {
    std::size_t i = 0;
    for (const RunPoint& p : r.points)
      if (i < common.size() && p.env_steps == common[i])
        curve.points[i++].run_scores.push_back(p.value);
    curve.dropped.push_back(r.points.size() - common.size());
  }
  const double n = static_cast<double>(runs.size());
  for (CurvePoint& c : curve.points) {
    double sum = 0.0;
    for (const double s : c.run_scores) sum += s;
    c.mean = sum / n;
    if (runs.size() > 1) {
      double squares = 0.0;
      for (const double s : c.run_scores) squares += (s - c.mean) * (s - c.mean);
      c.standard_error = std::sqrt(squares / (n - 1.0) / n);
    }
  }
  return curve;
}

/// A named aggregate, one line of a figure and one row of its table.
struct NamedCurve {
  std::string name;      ///< Series name (method), as in the legend.
  AggregateCurve curve;  ///< Its runs, aggregated.
};

/// The final-performance table in markdown: series | runs | final env steps | final mean +- s.e. |
/// per-seed finals (run order, " / "-separated). Numbers have `digits` decimals; a '|' in a name
/// is escaped. Throws InvalidArgument for digits outside [0, 12] or a curve without points.
inline std::string markdown_final_table(std::span<const NamedCurve> curves, int digits = 3) {
  if (digits < 0 || digits > 12)
    throw InvalidArgument("markdown_final_table: digits must be in [0, 12], got " +
                          std::to_string(digits));
  const auto number = [&](double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return std::string(buffer);
  };
  std::string table =
      "| series | runs | final env steps | final mean +- s.e. | per-seed finals |\n"
      "|---|---|---|---|---|\n";
  for (const NamedCurve& c : curves) {
    if (c.curve.points.empty())
      throw InvalidArgument("markdown_final_table: series '" + c.name + "' has no points");
    std::string name;
    for (const char ch : c.name) name += ch == '|' ? std::string("\\|") : std::string(1, ch);
    const CurvePoint& last = c.curve.final_point();
    std::string seeds;
    for (const double s : last.run_scores) seeds += (seeds.empty() ? "" : " / ") + number(s);
    table += "| " + name + " | " + std::to_string(c.curve.runs) + " | " +
             std::to_string(last.env_steps) + " | " + number(last.mean) + " +- " +
             number(last.standard_error) + " | " + seeds + " |\n";
  }
  return table;
}

}  // namespace udil::examples
