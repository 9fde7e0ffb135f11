// Environment steps per second of the sweep arena with uniform random actions (10 physics
// sub-steps per env step), one thread; resets at the time limit are included.
#include <benchmark/benchmark.h>

#include "sweep/environment.hpp"
#include "sweep/rollout.hpp"

namespace {

using namespace udil::sweep;

template <class Body>
void BM_SweepRandomSteps(benchmark::State& state) {
  SweepEnvironment<Body> env;
  RandomPolicy<Body> policy(1);
  std::uint64_t episode = 0;
  env.reset(episode);
  ArenaState arena_state = env.state();
  for (auto _ : state) {
    auto step = env.step(policy.act(arena_state));
    benchmark::DoNotOptimize(step.observation.data());
    if (step.truncated) env.reset(++episode);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("env steps");
}

// The same, with the scripted expert choosing the actions (it reads the state every step).
template <class Body>
void BM_SweepExpertSteps(benchmark::State& state) {
  SweepEnvironment<Body> env;
  ScriptedExpert<Body> expert;
  std::uint64_t episode = 0;
  env.reset(episode);
  expert.reset();
  for (auto _ : state) {
    auto step = env.step(expert.act(env.state()));
    benchmark::DoNotOptimize(step.observation.data());
    if (step.truncated) {
      env.reset(++episode);
      expert.reset();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK_TEMPLATE(BM_SweepRandomSteps, Gripper);
BENCHMARK_TEMPLATE(BM_SweepRandomSteps, Shortstick);
BENCHMARK_TEMPLATE(BM_SweepRandomSteps, Mediumstick);
BENCHMARK_TEMPLATE(BM_SweepRandomSteps, Longstick);
BENCHMARK_TEMPLATE(BM_SweepExpertSteps, Gripper);
BENCHMARK_TEMPLATE(BM_SweepExpertSteps, Longstick);

}  // namespace

BENCHMARK_MAIN();
