// The hot path (forward, backward, predict, Adam step) must not allocate after warm-up. Eigen's
// EIGEN_RUNTIME_NO_MALLOC hook reports every Eigen allocation through eigen_assert, which this
// translation unit turns into an exception (also in Release builds).
#define EIGEN_RUNTIME_NO_MALLOC
#include <stdexcept>
#define eigen_assert(x) \
  do {                  \
    if (!(x)) throw std::runtime_error(#x); \
  } while (false)

#include <gtest/gtest.h>

#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>

namespace {

using udil::nn::Matrix;

TEST(NoAllocation, TrainingStepAfterWarmUp) {
  udil::Rng rng(1);
  udil::nn::Mlp<float> net({.sizes = {23, 64, 64, 1}}, rng);
  udil::nn::Adam<float> adam({}, net.parameter_count());
  const Matrix<float> x = Matrix<float>::Random(23, 100);
  const Matrix<float> g = Matrix<float>::Random(1, 100);
  Matrix<float> y;
  auto step = [&] {
    net.zero_gradients();
    net.forward(x);
    net.backward(g);
    adam.step(net.parameters(), net.gradients());
    net.predict(x, y);
  };
  step();  // warm-up sizes every buffer
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_NO_THROW(step());
  EXPECT_NO_THROW(step());
  Eigen::internal::set_is_malloc_allowed(true);
}

}  // namespace
