// One MLP training step (forward, MSE gradient, backward, Adam) at the sizes of the issue, a DAC
// discriminator update, and a bare matrix product as the machine's GEMM reference. Compare with
// mlp_pytorch.py through run_comparison.sh (side by side in one run, one thread).
#include <benchmark/benchmark.h>

#include <udil/core/random.hpp>
#include <udil/imitation/discriminator.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>

namespace {

using udil::nn::Matrix;

// Multiply-add FLOPs of one step's matrix products: forward W h, backward dW = delta h^T and
// dL/dh = W^T delta for every layer but the first (the input gradient is not needed, as in torch).
double step_flops(const std::vector<Eigen::Index>& sizes, Eigen::Index batch) {
  double flops = 0.0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double w = static_cast<double>(sizes[l] * sizes[l + 1]);
    flops += 2.0 * w * batch * (l == 0 ? 2.0 : 3.0);
  }
  return flops;
}

void BM_MlpTrainStep(benchmark::State& state) {
  const Eigen::Index hidden = state.range(0), batch = state.range(1), input = 23;
  const std::vector<Eigen::Index> sizes{input, hidden, hidden, 1};
  udil::Rng rng(1);
  udil::nn::Mlp<float> net({.sizes = sizes}, rng);
  udil::nn::Adam<float> adam({}, net.parameter_count());
  const Matrix<float> x = Matrix<float>::Random(input, batch);
  const Matrix<float> target = Matrix<float>::Random(1, batch);
  Matrix<float> grad(1, batch);
  for (auto _ : state) {
    net.zero_gradients();
    const Matrix<float>& y = net.forward(x);
    grad.noalias() = (2.0f / static_cast<float>(batch)) * (y - target);
    net.accumulate_gradients(grad);
    adam.step(net.parameters(), net.gradients());
    benchmark::DoNotOptimize(net.parameters().data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(step_flops(sizes, batch) * 1e-9,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MlpTrainStep)->Args({64, 100})->Args({256, 256})->Unit(benchmark::kMicrosecond);

void BM_MlpPredict(benchmark::State& state) {
  const Eigen::Index hidden = state.range(0), batch = state.range(1), input = 23;
  udil::Rng rng(1);
  udil::nn::Mlp<float> net({.sizes = {input, hidden, hidden, 1}}, rng);
  const Matrix<float> x = Matrix<float>::Random(input, batch);
  Matrix<float> y;
  for (auto _ : state) {
    net.predict(x, y);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_MlpPredict)->Args({64, 100})->Args({256, 256})->Unit(benchmark::kMicrosecond);

// C = A B with n x n float matrices: Eigen's kernel, or OpenBLAS sgemm when built with
// -DUDIL_USE_OPENBLAS=ON (EIGEN_USE_BLAS routes this product to sgemm).
void BM_Gemm(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const Matrix<float> a = Matrix<float>::Random(n, n), b = Matrix<float>::Random(n, n);
  Matrix<float> c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * n * n * n * 1e-9,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Gemm)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// One DAC discriminator update: (z, z') with z of size 3, hidden 256-256 tanh, 100 expert + 100
// learner samples, cross-entropy plus the gradient penalty (double backprop), Adam step.
void BM_DiscriminatorUpdate(benchmark::State& state) {
  const Eigen::Index dim = 3, batch = state.range(0);
  udil::Rng rng(1);
  udil::Discriminator<> d({.embedding_dim = dim, .hidden = {256, 256}}, rng);
  const Matrix<float> expert = Matrix<float>::Random(2 * dim, batch);
  const Matrix<float> policy = Matrix<float>::Random(2 * dim, batch);
  for (auto _ : state) {
    const udil::DiscriminatorStats stats = d.update(expert, policy, rng);
    benchmark::DoNotOptimize(stats.loss);
  }
}
BENCHMARK(BM_DiscriminatorUpdate)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
