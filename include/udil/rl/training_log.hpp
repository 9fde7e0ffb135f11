#pragma once
/// @file
/// Training output: a one-line progress report (steps, steps/s, ETA, last evaluation) and a CSV
/// log. The formatting is pure (testable); only `ProgressLine` reads the clock.

#include <udil/core/errors.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace udil {

/// "steps 1200/5000 (24%) | 850 steps/s | ETA 0:04 | eval 0.82 +- 0.03", from the given figures.
inline std::string format_progress(std::uint64_t steps, std::uint64_t total_steps,
                                   double elapsed_seconds,
                                   std::optional<std::pair<double, double>> last_evaluation) {
  std::ostringstream s;
  s << "steps " << steps << "/" << total_steps;
  if (total_steps > 0) s << " (" << (100 * steps / total_steps) << "%)";
  const double rate = elapsed_seconds > 0.0 ? static_cast<double>(steps) / elapsed_seconds : 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " | %.0f steps/s", rate);
  s << buffer;
  if (rate > 0.0 && total_steps >= steps) {
    const auto eta =
        static_cast<long long>(std::llround(static_cast<double>(total_steps - steps) / rate));
    std::snprintf(buffer, sizeof buffer, " | ETA %lld:%02lld:%02lld", eta / 3600, (eta / 60) % 60,
                  eta % 60);
    s << buffer;
  }
  if (last_evaluation) {
    std::snprintf(buffer, sizeof buffer, " | eval %.4g +- %.2g", last_evaluation->first,
                  last_evaluation->second);
    s << buffer;
  }
  return s.str();
}

/// Prints `format_progress` lines to a stream, measuring the rate from its own construction.
class ProgressLine {
 public:
  /// Report progress towards `total_steps` to `out` (e.g. std::cerr).
  ProgressLine(std::uint64_t total_steps, std::ostream& out)
      : total_(total_steps), out_(&out), start_(std::chrono::steady_clock::now()) {}

  /// Seconds since construction.
  double elapsed_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  /// Print one line for `steps` done so far, with the last evaluation when there is one.
  void report(std::uint64_t steps, std::optional<std::pair<double, double>> last_evaluation = {}) {
    *out_ << format_progress(steps, total_, elapsed_seconds(), last_evaluation) << "\n"
          << std::flush;
  }

 private:
  std::uint64_t total_;
  std::ostream* out_;
  std::chrono::steady_clock::time_point start_;
};

/// A CSV file with a fixed header; each row has one number per column.
class CsvLog {
 public:
  /// Create (truncate) `path` and write the header.
  CsvLog(const std::string& path, std::vector<std::string> columns)
      : path_(path), columns_(std::move(columns)) {
    out_.open(path, std::ios::trunc);
    if (!out_) throw FileError(path, "cannot open the CSV log for writing");
    for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
    out_ << "\n" << std::flush;
  }

  /// Append one row (NaN is written as an empty field, e.g. no evaluation this row).
  void row(const std::vector<double>& values) {
    if (values.size() != columns_.size())
      throw InvalidArgument("CsvLog::row: " + path_ + " has " + std::to_string(columns_.size()) +
                            " columns, got " + std::to_string(values.size()) + " values");
    char buffer[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i) out_ << ",";
      if (!std::isnan(values[i])) {
        std::snprintf(buffer, sizeof buffer, "%.9g", values[i]);
        out_ << buffer;
      }
    }
    out_ << "\n" << std::flush;
    if (!out_) throw FileError(path_, "write failed");
  }

  /// The column names.
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

}  // namespace udil
