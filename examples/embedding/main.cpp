// udil-embedding: finds the task-relevant dimensions of the expert state in a demonstrations
// file (paper, section 4.3): prints the MI of every dimension, the elbow and the selected
// dimensions, and writes the sorted cumulative MI curve as CSV and as a PNG plot.
//
//   udil-embedding [demos.npz] [--frame-skip 15] [-k 3] [--seed 0] [--form pair|difference]
//                  [--embedding elbow|all|D] [--threads 1] [--csv curve.csv] [--png curve.png]
//
// Without a file it uses built-in synthetic demonstrations (13-D states; dimensions 2, 7 and 11
// follow each trajectory's path, the rest are noise), which --save-demos writes out.
#include <udil/embedding/task_relevant_embedding.hpp>
#include <udil/io/demonstrations.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include "common/embedding_option.hpp"
#include "common/plot.hpp"
#include "embedding/synthetic_demonstrations.hpp"

int main(int argc, char** argv) {
  CLI::App app{"udil-embedding: the task-relevant dimensions of expert demonstrations"};
  std::string demos_path, save_path, csv_path = "embedding_curve.csv",
                                     png_path = "embedding_curve.png";
  std::string form = "pair";
  udil::EmbeddingOptions options;
  app.add_option("demos", demos_path,
                 "Demonstrations (.npz with obs/episode_starts, or .npy); default: synthetic");
  app.add_option("--save-demos", save_path,
                 "Also save the demonstrations used to this .npz/.npy file");
  app.add_option("--frame-skip", options.frame_skip,
                 "Steps between s and s' of an expert transition")
      ->capture_default_str();
  app.add_option("-k", options.k, "Neighbours of the MI estimator")->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the pseudo-random transitions")
      ->capture_default_str();
  app.add_option("--form", form, "Transition form per dimension: pair or difference")
      ->check(CLI::IsMember({"pair", "difference"}))
      ->capture_default_str();
  udil::examples::add_embedding_option(app, options);
  app.add_option("--threads", options.threads, "Worker threads over dimensions")
      ->capture_default_str();
  app.add_option("--csv", csv_path, "Output: the cumulative MI curve as CSV")
      ->capture_default_str();
  app.add_option("--png", png_path, "Output: the cumulative MI curve as a PNG plot")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    options.transition_form =
        form == "pair" ? udil::TransitionForm::pair : udil::TransitionForm::difference;
    const udil::Demonstrations demos =
        demos_path.empty() ? udil::examples::synthetic_demonstrations(10, 100, options.seed)
                           : udil::load_demonstrations(demos_path);
    if (!save_path.empty()) udil::save_demonstrations(save_path, demos);
    std::printf("%s: %zu trajectories, %lld states of %lld dimensions\n", demos.source.c_str(),
                demos.trajectories.size(), static_cast<long long>(demos.total_states()),
                static_cast<long long>(demos.state_dim()));

    const udil::TaskRelevantEmbedding e = udil::find_task_relevant_embedding(demos, options);
    std::printf(
        "%lld expert and as many pseudo-random transitions (frame skip %d, k = %d, %s form)\n\n",
        static_cast<long long>(e.transitions), options.frame_skip, options.k, form.c_str());
    std::printf("rank  dimension  MI (nats)  cumulative  selected\n");
    for (std::size_t r = 0; r < e.order.size(); ++r) {
      const Eigen::Index d = e.order[r];
      const bool kept = std::find(e.selected.begin(), e.selected.end(), d) != e.selected.end();
      std::printf("%4zu  %9lld  %9.5f  %10.5f  %s\n", r + 1, static_cast<long long>(d), e.mi[d],
                  e.cumulative[static_cast<Eigen::Index>(r) + 1], kept ? "yes" : "");
    }
    if (e.elbow)
      std::printf("\nelbow: %lld dimensions\n", static_cast<long long>(*e.elbow));
    else
      std::printf("\nelbow: none (the curve has no knee)\n");
    std::printf("selected dimensions (%zu):", e.selected.size());
    for (const Eigen::Index d : e.selected) std::printf(" %lld", static_cast<long long>(d));
    std::printf("\n");

    std::ofstream csv(csv_path);
    csv << "num_dims,dimension_added,mi,cumulative_mi\n";
    csv << "0,,," << e.cumulative[0] << "\n";
    csv.precision(17);
    for (std::size_t r = 0; r < e.order.size(); ++r)
      csv << r + 1 << "," << e.order[r] << "," << e.mi[e.order[r]] << ","
          << e.cumulative[static_cast<Eigen::Index>(r) + 1] << "\n";
    if (!csv) throw udil::FileError(csv_path, "could not write the CSV file");

    udil::examples::LinePlot plot;
    plot.title = "Cumulative MI of the dimensions, sorted by MI";
    plot.x_label = "number of dimensions (highest MI first)";
    plot.y_label = "cumulative MI (nats)";
    udil::examples::PlotSeries curve;
    curve.label = "cumulative MI";
    for (Eigen::Index j = 0; j < e.cumulative.size(); ++j) {
      curve.x.push_back(static_cast<double>(j));
      curve.y.push_back(e.cumulative[j]);
    }
    plot.series.push_back(curve);
    if (e.elbow) plot.markers.push_back({static_cast<double>(*e.elbow), "elbow"});
    udil::examples::write_line_plot_png(png_path, plot);
    std::printf("wrote %s and %s\n", csv_path.c_str(), png_path.c_str());
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "udil-embedding: %s\n", ex.what());
    return 1;
  }
  return 0;
}
