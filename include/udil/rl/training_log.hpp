#pragma once
/// @file
/// Training output: a one-line progress report (steps, steps/s, ETA, last evaluation) and the run
/// log, the CSV of evaluations and training statistics that `udil-curves` plots. The formatting is
/// pure (testable); only `ProgressLine` reads the clock.

#include <udil/core/errors.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace udil {

/// "steps 1200/5000 (24%) | 850 steps/s | ETA 0:00:04 | eval 0.82 +- 0.03", from the given
/// figures (`rate` in env steps per second; no ETA when it is 0).
inline std::string format_progress(std::uint64_t steps, std::uint64_t total_steps, double rate,
                                   std::optional<std::pair<double, double>> last_evaluation) {
  std::ostringstream s;
  s << "steps " << steps << "/" << total_steps;
  if (total_steps > 0) s << " (" << (100 * steps / total_steps) << "%)";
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
  /// Report progress towards `total_steps` to `out` (e.g. std::cerr) of a run that has
  /// `first_steps` env steps already (a run continued from its checkpoint): the rate counts only
  /// the steps taken since construction.
  ProgressLine(std::uint64_t total_steps, std::ostream& out, std::uint64_t first_steps = 0)
      : total_(total_steps),
        first_(first_steps),
        out_(&out),
        start_(std::chrono::steady_clock::now()) {}

  /// Seconds since construction.
  double elapsed_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  /// Print one line for `steps` done so far, with the last evaluation when there is one.
  void report(std::uint64_t steps, std::optional<std::pair<double, double>> last_evaluation = {}) {
    const double elapsed = elapsed_seconds();
    const double rate =
        elapsed > 0.0 && steps > first_ ? static_cast<double>(steps - first_) / elapsed : 0.0;
    *out_ << format_progress(steps, total_, rate, last_evaluation) << "\n" << std::flush;
  }

 private:
  std::uint64_t total_, first_;
  std::ostream* out_;
  std::chrono::steady_clock::time_point start_;
};

/// The lines of the CSV log at `path` that a run had written by its checkpoint at `steps` env
/// steps: the header and each row whose first field, the env steps, is at most `steps` (none if
/// the file does not exist). Throws `FileError` for a row that does not start with env steps.
inline std::vector<std::string> log_lines_up_to(const std::string& path, std::uint64_t steps) {
  std::vector<std::string> kept;
  std::ifstream in(path);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (kept.empty()) {
      kept.push_back(line);  // the header
      continue;
    }
    std::uint64_t row_steps = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), row_steps);
    if (ec != std::errc{} || end == line.data() + line.size() || *end != ',')
      throw FileError(
          path, "line " + std::to_string(number) + ": no env steps to resume at (not a run log?)");
    if (row_steps <= steps) kept.push_back(line);
  }
  return kept;
}

/// The run log: one CSV row per evaluation with the columns `env_steps`, `score_mean`,
/// `score_standard_error`, then named statistics (D's accuracy, g's weights, ...), fixed by the
/// first row. `udil-curves --column NAME` plots any of them; a statistic without a value in a row
/// is NaN, written `nan`, which a curve of it skips. Each row is flushed, so a stopped run keeps
/// its log so far.
class RunLog {
 public:
  /// Named values beside the score, in the same order in every row.
  using Columns = std::vector<std::pair<std::string, double>>;

  /// Create `path` (an empty path logs nothing). With `resumed_steps` (a run continued from its
  /// checkpoint), an existing log keeps its header and its rows of at most that many env steps:
  /// all the run had written when the checkpoint was saved.
  explicit RunLog(std::string path, std::optional<std::uint64_t> resumed_steps = std::nullopt)
      : path_(std::move(path)) {
    if (path_.empty()) return;
    const std::vector<std::string> kept =
        resumed_steps ? log_lines_up_to(path_, *resumed_steps) : std::vector<std::string>{};
    out_.open(path_, std::ios::trunc);
    if (!out_) throw FileError(path_, "cannot open the run log for writing");
    for (const std::string& line : kept) out_ << line << '\n';
    out_ << std::flush;
    if (!kept.empty()) header_ = kept.front();
    if (kept.size() > 1) last_steps_ = std::stoull(kept.back().substr(0, kept.back().find(',')));
  }

  /// Append the evaluation after `steps` env steps (mean and standard error of its scores) and
  /// `extra`. Throws InvalidArgument if `extra`'s names differ from the first row's.
  void write(std::uint64_t steps, double mean, double standard_error, const Columns& extra = {}) {
    if (path_.empty()) return;
    std::string header = "env_steps,score_mean,score_standard_error";
    for (const auto& [name, value] : extra) header += "," + name;
    if (header_.empty()) {
      out_ << header << '\n';
      header_ = header;
    } else if (header != header_) {
      throw InvalidArgument(path_ + ": a row's columns differ from the header's (" + header_ + ")");
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%llu,%.6f,%.6f", static_cast<unsigned long long>(steps),
                  mean, standard_error);
    out_ << buffer;
    for (const auto& [name, value] : extra) {
      std::snprintf(buffer, sizeof buffer, ",%.6g", value);
      out_ << buffer;
    }
    out_ << '\n' << std::flush;
    if (!out_) throw FileError(path_, "write failed");
    last_steps_ = steps;
  }

  /// The env steps of the last row (nothing before the first row or without a file).
  std::optional<std::uint64_t> last_steps() const { return last_steps_; }
  /// The file (empty: none).
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::string header_;  // as written (empty: not yet)
  std::optional<std::uint64_t> last_steps_;
};

}  // namespace udil
