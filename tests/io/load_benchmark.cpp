// Speed of load_demonstrations / save_demonstrations on a 100k x 20 float64 dataset (100
// trajectories of 1000 states), stored and deflated. Not a test: built on request only
// (target io_load_benchmark); results and command in docs/benchmarks-io.md. The files stay in
// /tmp (udil_io_benchmark_{stored,deflate}.npz) for load_benchmark_numpy.py to time np.load on.

#include <udil/core/random.hpp>
#include <udil/io/demonstrations.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

// Random-walk states: smooth like real trajectories, so deflate finds little to remove from the
// mantissas (as with real float64 data).
udil::Demonstrations dataset() {
  udil::Rng rng(7);
  udil::Demonstrations d;
  for (int e = 0; e < 100; ++e) {
    udil::Trajectory t;
    t.states.resize(1000, 20);
    t.states.row(0).setZero();
    for (Eigen::Index i = 1; i < 1000; ++i)
      for (Eigen::Index j = 0; j < 20; ++j)
        t.states(i, j) = t.states(i - 1, j) + 0.01 * rng.normal();
    d.trajectories.push_back(std::move(t));
  }
  return d;
}

std::string file_for(bool compress) {
  return std::string("/tmp/udil_io_benchmark_") + (compress ? "deflate.npz" : "stored.npz");
}

void load(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  const std::string path = file_for(compress);
  udil::save_demonstrations(path, dataset(), compress);
  for (auto _ : state) benchmark::DoNotOptimize(udil::load_demonstrations(path));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 100000 * 20 * 8);
}

void save(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  const std::string path = file_for(compress);
  const udil::Demonstrations d = dataset();
  for (auto _ : state) udil::save_demonstrations(path, d, compress);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 100000 * 20 * 8);
}

}  // namespace

BENCHMARK(load)->ArgName("deflate")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(save)->ArgName("deflate")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
