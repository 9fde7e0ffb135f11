// Times udil::MIEstimator on data given by bench_mi_sklearn.py, or on its own synthetic data.
//
//   udil-bench-mi columns <file> <k> <repeats>  MI of each column on its own (estimate_columns)
//   udil-bench-mi joint   <file> <k> <repeats>  MI of all columns as one variable (estimate)
//   udil-bench-mi scaling <k>                   the 2-D transition form for growing N
//
// <file>: int64 N, int64 C, N*C float64 column-major, N int32 labels (written by the script).
// Output: "seconds <best CPU> <best wall>" (of the repeats) and "mi <values...>".
#include <udil/core/random.hpp>
#include <udil/stats/mi_estimator.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

struct Data {
  Eigen::MatrixXd x;
  Eigen::VectorXi labels;
};

Data read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::int64_t n = 0, c = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  in.read(reinterpret_cast<char*>(&c), sizeof c);
  if (!in || n < 1 || c < 1) throw std::runtime_error(path + ": bad header");
  Data d{Eigen::MatrixXd(n, c), Eigen::VectorXi(n)};
  in.read(reinterpret_cast<char*>(d.x.data()), static_cast<std::streamsize>(sizeof(double) * n * c));
  in.read(reinterpret_cast<char*>(d.labels.data()), static_cast<std::streamsize>(sizeof(int) * n));
  if (!in) throw std::runtime_error(path + ": truncated");
  return d;
}

// CPU time of this process: on a machine shared with other jobs it counts only our own work, the
// same measure the script takes of scikit-learn (time.process_time), both on one thread.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double cpu = std::numeric_limits<double>::infinity();   // best CPU seconds
  double wall = std::numeric_limits<double>::infinity();  // best wall-clock seconds
};

template <class F>
Timing best_seconds(int repeats, F&& f) {
  Timing best;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    f();
    best.cpu = std::min(best.cpu, cpu_seconds() - c0);
    best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
  }
  return best;
}

// Expert-like pairs (s, s + small step) labelled 1 against independent pairs labelled 0.
Data transition_pairs(Eigen::Index m, std::uint64_t seed) {
  udil::Rng rng(seed);
  Data d{Eigen::MatrixXd(2 * m, 2), Eigen::VectorXi(2 * m)};
  for (Eigen::Index i = 0; i < m; ++i) {
    const double s = rng.normal();
    d.x.row(i) << s, s + 0.3 + 0.2 * rng.normal();
    d.labels[i] = 1;
    d.x.row(m + i) << rng.normal(), rng.normal();
    d.labels[m + i] = 0;
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string mode = argc > 1 ? argv[1] : "";
  if ((mode == "columns" || mode == "joint") && argc == 5) {
    const Data d = read(argv[2]);
    const udil::MIEstimator<double> est(std::stoi(argv[3]));
    Eigen::VectorXd mi;
    const Timing t = best_seconds(std::stoi(argv[4]), [&] {
      if (mode == "columns") mi = est.estimate_columns(d.x, d.labels);
      else mi = Eigen::VectorXd::Constant(1, est.estimate(d.x, d.labels));
    });
    std::printf("seconds %.6f %.6f\nmi", t.cpu, t.wall);
    for (Eigen::Index j = 0; j < mi.size(); ++j) std::printf(" %.17g", mi[j]);
    std::printf("\n");
    return 0;
  }
  if (mode == "scaling" && argc == 3) {
    const udil::MIEstimator<double> est(std::stoi(argv[2]));
    std::printf("| samples N | CPU s | wall s | CPU us per sample | CPU ns / (N log2 N) | MI |\n"
                "|---:|---:|---:|---:|---:|---:|\n");
    for (const Eigen::Index n : {1000, 10000, 100000, 1000000}) {
      const Data d = transition_pairs(n / 2, 1);
      double mi = 0.0;
      const Timing t = best_seconds(n <= 100000 ? 3 : 1, [&] { mi = est.estimate(d.x, d.labels); });
      const double nd = static_cast<double>(n);
      std::printf("| %lld | %.4f | %.4f | %.3f | %.1f | %.4f |\n", static_cast<long long>(n), t.cpu, t.wall,
                  1e6 * t.cpu / nd, 1e9 * t.cpu / (nd * std::log2(nd)), mi);
    }
    return 0;
  }
  std::cerr << "usage: udil-bench-mi columns|joint <file> <k> <repeats> | scaling <k>\n";
  return 2;
} catch (const std::exception& e) {
  std::cerr << "udil-bench-mi: " << e.what() << "\n";
  return 1;
}
