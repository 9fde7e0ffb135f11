// The Mlp's three products against Eigen's in double precision, over shapes that cover every
// tile width and row remainder of the tiled kernel, on plain, mapped and strided operands. Built
// twice (tests/nn/CMakeLists.txt): with the build's flags, and, where the machine has AVX-512, with
// -mavx512f -mfma so that the tiled kernel itself runs (UDIL_EXPECT_TILED_PRODUCTS).
#include <gtest/gtest.h>

#include <udil/imitation/discriminator.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/products.hpp>

#include <vector>

namespace {

using udil::nn::Matrix;
using udil::nn::Vector;

// |got - want| <= (terms + 1) u sum_k |x_ik| |y_kj| (u = 2^-24): the rounding bound of a float sum
// of `terms` products, so the comparison cannot fail by rounding, whatever the summation order.
void expect_close(const Matrix<float>& got, const Matrix<double>& want,
                  const Matrix<double>& magnitude, Eigen::Index terms, const std::string& what) {
  const double u = 0x1p-24;
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Eigen::Index j = 0; j < want.cols(); ++j)
    for (Eigen::Index i = 0; i < want.rows(); ++i)
      ASSERT_NEAR(got(i, j), want(i, j),
                  static_cast<double>(terms + 1) * u * magnitude(i, j) + 1e-30)
          << what << " at (" << i << ", " << j << ")";
}

struct Shape {
  Eigen::Index rows, cols, depth;
};

std::vector<Shape> shapes() {
  std::vector<Shape> out;
  for (Eigen::Index rows : {1, 6, 15, 16, 17, 23, 31, 32, 33, 47, 48, 49, 63, 64, 65, 80, 100, 113})
    for (Eigen::Index cols : {1, 7, 8, 9, 13, 16, 17, 100})
      for (Eigen::Index depth : {1, 5, 23, 64}) out.push_back({rows, cols, depth});
  return out;
}

TEST(Products, KernelIsCompiledWhereExpected) {
#if defined(UDIL_EXPECT_TILED_PRODUCTS)
  EXPECT_TRUE(udil::nn::detail::tiled_products);
#else
  GTEST_SKIP() << "built with the build's own flags; tiled products: "
               << udil::nn::detail::tiled_products;
#endif
}

TEST(Products, MultiplyMatchesEigenOnEveryTileShape) {
  for (const Shape& s : shapes()) {
    const Matrix<float> w = Matrix<float>::Random(s.rows, s.depth),
                        x = Matrix<float>::Random(s.depth, s.cols);
    Matrix<float> out(s.rows, s.cols);
    udil::nn::multiply(out, w, x);
    const Matrix<double> want = w.cast<double>() * x.cast<double>();
    const Matrix<double> magnitude = w.cast<double>().cwiseAbs() * x.cast<double>().cwiseAbs();
    expect_close(out, want, magnitude, s.depth,
                 "w x " + std::to_string(s.rows) + "x" + std::to_string(s.depth) + "x" +
                     std::to_string(s.cols));
  }
}

TEST(Products, AddProductTransposedAccumulatesOnEveryTileShape) {
  for (const Shape& s : shapes()) {
    // out (rows x cols) += d (rows x depth) x^T, x (cols x depth): a weight gradient over `depth`
    // samples.
    const Matrix<float> d = Matrix<float>::Random(s.rows, s.depth),
                        x = Matrix<float>::Random(s.cols, s.depth);
    Matrix<float> out = Matrix<float>::Random(s.rows, s.cols);
    const Matrix<double> before = out.cast<double>();
    udil::nn::add_product_transposed(out, d, x);
    const Matrix<double> want = before + d.cast<double>() * x.cast<double>().transpose();
    const Matrix<double> magnitude =
        before.cwiseAbs() + d.cast<double>().cwiseAbs() * x.cast<double>().cwiseAbs().transpose();
    expect_close(out, want, magnitude, s.depth + 1,
                 "out += d x^T " + std::to_string(s.rows) + "x" + std::to_string(s.cols));
  }
}

TEST(Products, MultiplyTransposedMatchesEigenAndReusesItsScratch) {
  Vector<float> scratch;
  for (const Shape& s : shapes()) {
    // out (rows x cols) = w^T d, w (depth x rows), d (depth x cols).
    const Matrix<float> w = Matrix<float>::Random(s.depth, s.rows),
                        d = Matrix<float>::Random(s.depth, s.cols);
    Matrix<float> out(s.rows, s.cols);
    udil::nn::multiply_transposed(out, w, d, scratch);
    const Matrix<double> want = w.cast<double>().transpose() * d.cast<double>();
    const Matrix<double> magnitude =
        w.cast<double>().cwiseAbs().transpose() * d.cast<double>().cwiseAbs();
    expect_close(out, want, magnitude, s.depth,
                 "w^T d " + std::to_string(s.rows) + "x" + std::to_string(s.cols));
  }
#if defined(UDIL_EXPECT_TILED_PRODUCTS)
  EXPECT_EQ(scratch.size(), 113 * 64);  // grown to the largest w, never shrunk
#endif
}

TEST(Products, StridedOperandsAndOutputsAreRespected) {
  // Blocks of larger matrices: every operand and the output have an outer stride above their rows.
  const Matrix<float> big_w = Matrix<float>::Random(70, 40), big_x = Matrix<float>::Random(50, 30);
  Matrix<float> big_out = Matrix<float>::Zero(90, 30);
  const auto w = big_w.block(3, 2, 33, 20);  // 33 x 20
  const auto x = big_x.block(5, 1, 20, 17);  // 20 x 17
  auto out = big_out.block(7, 4, 33, 17);
  udil::nn::multiply(out, w, x);
  const Matrix<double> want = w.cast<double>() * x.cast<double>();
  expect_close(Matrix<float>(out), want, w.cast<double>().cwiseAbs() * x.cast<double>().cwiseAbs(),
               20, "strided w x");
  // Nothing outside the block was written.
  EXPECT_EQ(big_out.topRows(7).cwiseAbs().maxCoeff(), 0.0F);
  EXPECT_EQ(big_out.bottomRows(90 - 40).cwiseAbs().maxCoeff(), 0.0F);
  EXPECT_EQ(big_out.leftCols(4).cwiseAbs().maxCoeff(), 0.0F);
  EXPECT_EQ(big_out.rightCols(30 - 21).cwiseAbs().maxCoeff(), 0.0F);

  Vector<float> scratch;
  const auto wt = big_w.middleCols(5, 33);  // 70 x 33, as Mlp::input_gradient's column range
  const Matrix<float> d = Matrix<float>::Random(70, 12);
  Matrix<float> back(33, 12);
  udil::nn::multiply_transposed(back, wt, d, scratch);
  expect_close(back, wt.cast<double>().transpose() * d.cast<double>(),
               wt.cast<double>().cwiseAbs().transpose() * d.cast<double>().cwiseAbs(), 70,
               "strided w^T d");
}

TEST(Products, FloatMlpPassesMatchTheDoubleNetwork) {
  udil::Rng rng(3);
  udil::nn::Mlp<float> net({.sizes = {23, 64, 64, 1}}, rng);
  udil::Rng rng_double(3);
  udil::nn::Mlp<double> reference({.sizes = {23, 64, 64, 1}}, rng_double);
  reference.parameters() = net.parameters().cast<double>();
  const Matrix<float> x = Matrix<float>::Random(23, 100), g = Matrix<float>::Random(1, 100);

  const Matrix<float> y = net.forward(x);
  const Matrix<double> y_ref = reference.forward(x.cast<double>());
  EXPECT_LT((y.cast<double>() - y_ref).cwiseAbs().maxCoeff(), 1e-4);
  Matrix<float> predicted;
  net.predict(x, predicted);
  EXPECT_EQ(predicted, y);  // the same products in both passes

  net.zero_gradients();
  reference.zero_gradients();
  const Matrix<float> dx = net.backward(g);
  const Matrix<double> dx_ref = reference.backward(g.cast<double>());
  EXPECT_LT((dx.cast<double>() - dx_ref).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((net.gradients().cast<double>() - reference.gradients()).cwiseAbs().maxCoeff(), 1e-3);
  // Both paths of input_gradient: all 23 rows (tiled where compiled), the last 6 (Eigen's).
  const Matrix<float> all = net.input_gradient(g, 0, 23);
  EXPECT_EQ(all, dx);
  const Matrix<float> last = net.input_gradient(g, 17, 6);
  EXPECT_LT((last.cast<double>() - dx_ref.bottomRows(6)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Products, FloatDiscriminatorGradientsMatchTheDoubleOnes) {
  // The discriminator's own passes (cross-entropy and the gradient penalty's double backprop) go
  // through the same products; 64 wide with a 16-entry embedding so every product is tiled.
  const udil::DiscriminatorConfig config{
      .embedding_dim = 16, .transitions = true, .hidden = {64, 64}, .gradient_penalty = 10.0};
  udil::Rng rng(5), rng_double(5);
  udil::Discriminator<Eigen::Dynamic, float> d(config, rng);
  udil::Discriminator<Eigen::Dynamic, double> reference(config, rng_double);
  reference.network().parameters() = d.network().parameters().cast<double>();
  const Matrix<float> expert = Matrix<float>::Random(32, 40),
                      policy = Matrix<float>::Random(32, 40);
  const Vector<float> interpolation = (Vector<float>::Random(40).array() + 1.0F) / 2.0F;
  const Vector<float> no_weights;
  const auto stats = d.compute_gradients(expert, policy, interpolation, no_weights, no_weights);
  const auto stats_ref =
      reference.compute_gradients(expert.cast<double>(), policy.cast<double>(),
                                  interpolation.cast<double>(), Vector<double>(), Vector<double>());
  EXPECT_NEAR(stats.loss, stats_ref.loss, 1e-5);
  EXPECT_NEAR(stats.penalty, stats_ref.penalty, 1e-5);
  const Vector<double> g = d.network().gradients().cast<double>(),
                       g_ref = reference.network().gradients();
  EXPECT_LT((g - g_ref).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + g_ref.cwiseAbs().maxCoeff()));
  EXPECT_GT(stats_ref.penalty, 1e-3);  // the penalty's products really ran
}

}  // namespace
