// udil-curves: the paper's kind of figure and table from the per-run CSV files of the imitation
// programs. Each --series is one method with one CSV per seed; the plot shows the mean over seeds
// with a band of +- one standard error, and the table the final point of every series.
#include <CLI/CLI.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <udil/core/errors.hpp>

#include "common/plot.hpp"
#include "curves/learning_curves.hpp"

// Fontconfig (used by cairo for text) keeps its caches until exit by design; LeakSanitizer would
// report them. Only read by sanitizer builds.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig\n"; }

namespace {

using udil::examples::Color;

struct Options {
  std::vector<std::string> series;  // "NAME=a.csv,b.csv"
  std::string title;
  std::string x_label = "env steps";
  std::string y_label = "score";
  std::string column = "score_mean";
  std::string png;
  std::string markdown;
  int digits = 3;
  std::optional<std::uint64_t> up_to;  // leave out evaluations after this many env steps
};

// Matplotlib's default ("tab10") colours: ten that stay distinguishable, also as light bands.
constexpr std::array<Color, 10> palette{{{0.122, 0.467, 0.706, 1},
                                         {1.000, 0.498, 0.055, 1},
                                         {0.173, 0.627, 0.173, 1},
                                         {0.839, 0.153, 0.157, 1},
                                         {0.580, 0.404, 0.741, 1},
                                         {0.549, 0.337, 0.294, 1},
                                         {0.890, 0.467, 0.761, 1},
                                         {0.498, 0.498, 0.498, 1},
                                         {0.737, 0.741, 0.133, 1},
                                         {0.090, 0.745, 0.812, 1}}};

struct SeriesFiles {
  std::string name;
  std::vector<std::string> files;
};

// "NAME=a.csv,b.csv" -> {NAME, {a.csv, b.csv}}.
SeriesFiles parse_series(const std::string& spec) {
  const std::size_t equals = spec.find('=');
  if (equals == std::string::npos || equals == 0)
    throw udil::InvalidArgument("--series '" + spec + "': expected NAME=run1.csv,run2.csv,...");
  SeriesFiles s{spec.substr(0, equals), {}};
  const std::string list = spec.substr(equals + 1);
  for (std::size_t start = 0;;) {
    const std::size_t comma = list.find(',', start);
    const std::string file = list.substr(start, comma - start);
    if (file.empty())
      throw udil::InvalidArgument("--series '" + spec + "': an empty file name in the list");
    s.files.push_back(file);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return s;
}

int run(const Options& o) {
  if (o.series.size() > palette.size())
    throw udil::InvalidArgument("at most " + std::to_string(palette.size()) +
                                " series (distinct colours), got " +
                                std::to_string(o.series.size()));
  std::vector<udil::examples::NamedCurve> curves;
  for (const std::string& spec : o.series) {
    const SeriesFiles s = parse_series(spec);
    std::vector<udil::examples::RunCurve> runs;
    for (const std::string& file : s.files) {
      udil::examples::RunCurve r = udil::examples::read_run_csv(file, o.column);
      runs.push_back(o.up_to ? udil::examples::up_to(std::move(r), *o.up_to) : std::move(r));
    }
    udil::examples::AggregateCurve curve = udil::examples::aggregate_runs(runs);
    std::string dropped;
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (curve.dropped[r] > 0)
        dropped += " " + runs[r].source + " (" + std::to_string(curve.dropped[r]) + ")";
    if (!dropped.empty())
      std::fprintf(stderr,
                   "udil-curves: series %s: the runs disagree on their evaluation steps; using the "
                   "%zu steps all %zu runs have, leaving out evaluations of:%s\n",
                   s.name.c_str(), curve.points.size(), curve.runs, dropped.c_str());
    curves.push_back({s.name, std::move(curve)});
  }

  const std::string table = udil::examples::markdown_final_table(curves, o.digits);
  std::fputs(table.c_str(), stdout);
  if (!o.markdown.empty()) {
    std::ofstream out(o.markdown);
    out << table;
    if (!out.flush()) throw udil::FileError(o.markdown, "could not write the markdown table");
  }

  if (!o.png.empty()) {
    udil::examples::LinePlot plot;
    plot.title = o.title;
    plot.x_label = o.x_label;
    plot.y_label = o.y_label;
    for (std::size_t k = 0; k < curves.size(); ++k) {
      udil::examples::PlotSeries line;
      line.label = curves[k].name + " (" + std::to_string(curves[k].curve.runs) + ")";
      line.color = palette[k];
      for (const udil::examples::CurvePoint& p : curves[k].curve.points) {
        line.x.push_back(static_cast<double>(p.env_steps));
        line.y.push_back(p.mean);
        line.lower.push_back(p.mean - p.standard_error);
        line.upper.push_back(p.mean + p.standard_error);
      }
      plot.series.push_back(std::move(line));
    }
    udil::examples::write_line_plot_png(o.png, plot);
    std::printf("wrote %s\n", o.png.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Learning curves over seeds: mean +- standard error over runs of one column of their CSV "
      "files (env_steps, then named columns), as a PNG figure and a markdown table of the final "
      "points"};
  app.add_option("--series", o.series,
                 "one method: NAME=run1.csv,run2.csv,... (one CSV per seed); repeat per method")
      ->required();
  app.add_option("--column", o.column,
                 "the column to plot (score_mean, or a training statistic such as "
                 "discriminator_accuracy)")
      ->capture_default_str();
  app.add_option("--title", o.title, "figure title");
  app.add_option("--x-label", o.x_label, "x axis label")->capture_default_str();
  app.add_option("--y-label", o.y_label, "y axis label")->capture_default_str();
  app.add_option("--png", o.png, "output: the figure as PNG");
  app.add_option("--markdown", o.markdown, "output: the final-point table as markdown");
  app.add_option("--digits", o.digits, "decimals of the table's numbers")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  app.add_option("--up-to", o.up_to,
                 "leave out every run's evaluations after this many env steps (a shorter budget: "
                 "the table's point is then each run's last at or before it)");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udil-curves: %s\n", e.what());
    return 1;
  }
}
