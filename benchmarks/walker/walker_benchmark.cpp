// Environment steps per second (one core, random actions) for each walker body, and the cost of
// a reset (world rebuild). Results and command: docs/benchmarks-walker.md.
#include <benchmark/benchmark.h>

#include "walker/environment.hpp"

namespace {

using namespace udil::walker;

template <class Env>
void BM_Step(benchmark::State& state) {
  Env env;
  udil::Rng rng(0);
  env.reset(0);
  // Pre-drawn actions keep the RNG out of the timed loop.
  std::vector<typename Env::Action> actions(1000);
  for (auto& a : actions) a = udil::random_action(a.size(), rng);
  std::size_t t = 0;
  std::uint64_t episode = 0;
  for (auto _ : state) {
    if (t == actions.size()) {
      state.PauseTiming();
      env.reset(++episode);
      t = 0;
      state.ResumeTiming();
    }
    auto s = env.step(actions[t++]);
    benchmark::DoNotOptimize(s.observation.data());
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * env.spec().control_step,
                                                     benchmark::Counter::kIsRate);
}

template <class Env>
void BM_Reset(benchmark::State& state) {
  Env env;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto o = env.reset(seed++);
    benchmark::DoNotOptimize(o.data());
  }
}

BENCHMARK(BM_Step<HopperEnvironment>)->Name("step/hopper");
BENCHMARK(BM_Step<Walker2dEnvironment>)->Name("step/walker");
BENCHMARK(BM_Step<CheetahEnvironment>)->Name("step/cheetah");
BENCHMARK(BM_Reset<HopperEnvironment>)->Name("reset/hopper");
BENCHMARK(BM_Reset<Walker2dEnvironment>)->Name("reset/walker");
BENCHMARK(BM_Reset<CheetahEnvironment>)->Name("reset/cheetah");

}  // namespace

BENCHMARK_MAIN();
