// The Mlp's three products at RL shapes, udil's (nn/products.hpp: the tiled kernel where compiled
// for AVX-512) against Eigen's own expression on the same operands. Counter GFLOPs = 2 m n k per
// product. The native build (nn_products_benchmark_native) runs the kernel; the portable one
// measures Eigen on both sides.
#include <benchmark/benchmark.h>

#include <udil/nn/products.hpp>

#include <malloc.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace {

using Matrix = Eigen::MatrixXf;

enum class Kind { multiply, add_transposed, multiply_transposed };

// out (m x n) from operands of depth k; udil's function or Eigen's expression.
template <Kind kind, bool udil>
void product(benchmark::State& state) {
  const auto m = state.range(0), k = state.range(1), n = state.range(2);
  Matrix w = kind == Kind::multiply_transposed ? Matrix::Random(k, m) : Matrix::Random(m, k);
  Matrix x = kind == Kind::add_transposed ? Matrix::Random(n, k) : Matrix::Random(k, n);
  Matrix out = Matrix::Zero(m, n);
  Eigen::VectorXf scratch;
  for (auto _ : state) {
    if constexpr (kind == Kind::multiply) {
      if constexpr (udil)
        udil::nn::multiply(out, w, x);
      else
        out.noalias() = w * x;
    } else if constexpr (kind == Kind::add_transposed) {
      if constexpr (udil)
        udil::nn::add_product_transposed(out, w, x);
      else
        out.noalias() += w * x.transpose();
    } else {
      if constexpr (udil)
        udil::nn::multiply_transposed(out, w, x, scratch);
      else
        out.noalias() = w.transpose() * x;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["GFLOPs"] = benchmark::Counter(2.0 * static_cast<double>(m * n * k),
                                                benchmark::Counter::kIsIterationInvariantRate);
}

// (m, k, n): a 64-wide layer on a batch of 100 and its 23-entry input layer, a 256-wide layer on
// 256.
void shapes(benchmark::internal::Benchmark* b) {
  b->Args({64, 64, 100})
      ->Args({64, 23, 100})
      ->Args({23, 64, 100})
      ->Args({256, 256, 256})
      ->Args({256, 23, 256});
}

BENCHMARK(product<Kind::multiply, true>)->Name("multiply/udil")->Apply(shapes);
BENCHMARK(product<Kind::multiply, false>)->Name("multiply/eigen")->Apply(shapes);
BENCHMARK(product<Kind::add_transposed, true>)->Name("add_product_transposed/udil")->Apply(shapes);
BENCHMARK(product<Kind::add_transposed, false>)
    ->Name("add_product_transposed/eigen")
    ->Apply(shapes);
BENCHMARK(product<Kind::multiply_transposed, true>)
    ->Name("multiply_transposed/udil")
    ->Apply(shapes);
BENCHMARK(product<Kind::multiply_transposed, false>)
    ->Name("multiply_transposed/eigen")
    ->Apply(shapes);

#if defined(__AVX512F__)
// The ceiling the products are held against: 12 independent chains of 16-wide FMAs, registers
// only (FMA latency times throughput is under 12 here, so this is the core's FMA peak).
void fma_peak(benchmark::State& state) {
  __m512 acc[12];
  for (int i = 0; i < 12; ++i) acc[i] = _mm512_set1_ps(0.001F * static_cast<float>(i));
  const __m512 a = _mm512_set1_ps(0.9999F), b = _mm512_set1_ps(1e-5F);
  constexpr int rounds = 1000;
  for (auto _ : state) {
    for (int r = 0; r < rounds; ++r)
      for (auto& chain : acc) chain = _mm512_fmadd_ps(chain, a, b);
    benchmark::DoNotOptimize(acc);
  }
  state.counters["GFLOPs"] =
      benchmark::Counter(2.0 * 16 * 12 * rounds, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(fma_peak);
#endif

}  // namespace

// Eigen allocates its packing buffers (about 400 KB at 256) on every product; alone in a loop,
// glibc hands them back to the kernel after each one and the next product page-faults them in again
// (41 GFLOP/s at 256 x 256 x 256). A training process keeps them (its page faults do not grow with
// the number of updates), so the comparison keeps them too.
int main(int argc, char** argv) {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
