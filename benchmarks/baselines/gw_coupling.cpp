// Time of one entropic Gromov-Wasserstein coupling (udil::entropic_gromov_wasserstein, defaults:
// epsilon 5e-3, up to 1000 outer iterations, tolerance 1e-9) between two trajectory-like point
// sets of n and m points, the same inputs as gw_coupling_pot.py. Timed by process CPU time (one
// thread). Last line: `seconds_per_coupling X iterations Y loss Z`.
#include <udil/baselines/gromov_wasserstein.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>

namespace {

// Point t, coordinate k: a smooth curve with a different frequency per coordinate (as in the
// Python peer), so both solvers see identical distance matrices.
Eigen::MatrixXd curve(Eigen::Index n, Eigen::Index d, double phase) {
  Eigen::MatrixXd x(n, d);
  for (Eigen::Index t = 0; t < n; ++t)
    for (Eigen::Index k = 0; k < d; ++k)
      x(t, k) = std::sin(0.05 * static_cast<double>((k + 1) * t) + phase * static_cast<double>(k)) +
                0.01 * static_cast<double>(t);
  return x;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Entropic Gromov-Wasserstein coupling time"};
  Eigen::Index n = 100, m = 100;
  int repeats = 3;
  app.add_option("-n", n, "expert points")->check(CLI::PositiveNumber);
  app.add_option("-m", m, "learner points")->check(CLI::PositiveNumber);
  app.add_option("--repeats", repeats, "couplings timed (after one untimed)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(curve(n, 17, 0.3));
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(curve(m, 12, 0.7));
  udil::GromovWassersteinResult r = udil::entropic_gromov_wasserstein(c1, c2);
  const double start = cpu_seconds();
  for (int i = 0; i < repeats; ++i) r = udil::entropic_gromov_wasserstein(c1, c2);
  const double seconds = (cpu_seconds() - start) / repeats;
  std::printf("seconds_per_coupling %.6g iterations %d loss %.10g\n", seconds, r.iterations,
              r.loss);
}
