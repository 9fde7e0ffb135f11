#include <gtest/gtest.h>

#include <cmath>
#include <udil/core/random.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>

#include "gradient_check.hpp"

namespace {

using udil::nn::Activation;
using udil::nn::Init;
using udil::nn::Matrix;
using udil::nn::Mlp;
using udil::nn::MlpConfig;
using udil::nn::Vector;

Matrix<double> random_matrix(Eigen::Index rows, Eigen::Index cols, udil::Rng& rng) {
  Matrix<double> m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = rng.normal();
  return m;
}

// L = sum(R .* f(x)): its gradient w.r.t. the output is R, so backward(R) must match the
// finite-difference gradient of L w.r.t. parameters and input.
struct GradientCase {
  Activation hidden, output;
};

class MlpGradient : public ::testing::TestWithParam<GradientCase> {};

TEST_P(MlpGradient, ParameterAndInputGradientsMatchFiniteDifferences) {
  udil::Rng rng(7);
  const MlpConfig config{.sizes = {4, 6, 5, 3}, .hidden = GetParam().hidden, .output = GetParam().output};
  Mlp<double> net(config, rng);
  const Matrix<double> x = random_matrix(4, 5, rng);
  const Matrix<double> r = random_matrix(3, 5, rng);
  auto loss_of_parameters = [&](const Eigen::VectorXd& p) {
    Mlp<double> copy = net;
    copy.parameters() = p;
    Matrix<double> y;
    copy.predict(x, y);
    return (r.array() * y.array()).sum();
  };
  auto loss_of_input = [&](const Eigen::VectorXd& flat) {
    const Matrix<double> xi = Eigen::Map<const Matrix<double>>(flat.data(), 4, 5);
    Matrix<double> y;
    net.predict(xi, y);
    return (r.array() * y.array()).sum();
  };
  net.zero_gradients();
  net.forward(x);
  const Matrix<double> dx = net.backward(r);
  const Eigen::VectorXd numeric_p = udil::test::numerical_gradient(loss_of_parameters, net.parameters());
  EXPECT_LT(udil::test::relative_error(net.gradients(), numeric_p), 1e-6);
  const Eigen::VectorXd flat_x = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
  const Eigen::VectorXd numeric_x = udil::test::numerical_gradient(loss_of_input, flat_x);
  EXPECT_LT(udil::test::relative_error(Eigen::Map<const Eigen::VectorXd>(dx.data(), dx.size()), numeric_x),
            1e-6);

  // backward() accumulates; accumulate_gradients() adds the same parameter gradient.
  const Eigen::VectorXd once = net.gradients();
  net.forward(x);
  net.accumulate_gradients(r);
  EXPECT_LT(udil::test::relative_error(net.gradients(), 2.0 * once), 1e-14);

  // input_gradient() gives rows of the same dL/dx and leaves the parameter gradients alone.
  net.forward(x);
  const Matrix<double> rows = net.input_gradient(r, 1, 2);
  ASSERT_EQ(rows.rows(), 2);
  EXPECT_LT((rows - dx.middleRows(1, 2)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(udil::test::relative_error(net.gradients(), 2.0 * once), 1e-14);
  EXPECT_EQ(net.input_gradient(r, 0, 4), dx);
  EXPECT_THROW(net.input_gradient(r, 3, 2), udil::InvalidArgument);
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpGradient,
                         ::testing::Values(GradientCase{Activation::tanh, Activation::identity},
                                           GradientCase{Activation::relu, Activation::identity},
                                           GradientCase{Activation::sigmoid, Activation::tanh},
                                           GradientCase{Activation::identity, Activation::sigmoid},
                                           GradientCase{Activation::tanh, Activation::relu}));

TEST(Mlp, PredictEqualsForwardAndAcceptsBlocks) {
  udil::Rng rng(3);
  Mlp<float> net({.sizes = {5, 16, 16, 2}, .hidden = Activation::tanh}, rng);
  Matrix<float> x = random_matrix(7, 9, rng).cast<float>();
  const Matrix<float> top = x.topRows(5);
  const Matrix<float> y_forward = net.forward(top);
  Matrix<float> y_predict;
  net.predict(x.topRows(5), y_predict);  // a block with outer stride 7
  EXPECT_EQ(y_forward, y_predict);
  EXPECT_EQ(net.parameter_count(), 5 * 16 + 16 + 16 * 16 + 16 + 16 * 2 + 2);
  EXPECT_EQ(net.input_dim(), 5);
  EXPECT_EQ(net.output_dim(), 2);
}

TEST(Mlp, ParameterLayoutIsWeightsThenBiasPerLayer) {
  udil::Rng rng(1);
  Mlp<double> net({.sizes = {2, 3, 1}}, rng);
  net.parameters().setLinSpaced(net.parameter_count(), 1.0, static_cast<double>(net.parameter_count()));
  // Layer 0: W (3x2) column-major = [1 4; 2 5; 3 6], b = [7 8 9]; layer 1: W = [10 11 12], b = 13.
  EXPECT_EQ(net.layer_weights(0)(1, 1), 5.0);
  EXPECT_EQ(net.layer_bias(0)(2), 9.0);
  EXPECT_EQ(net.layer_weights(1)(0, 2), 12.0);
  EXPECT_EQ(net.layer_bias(1)(0), 13.0);
  Matrix<double> x(2, 1);
  x << 1.0, -1.0;
  // relu([1-4+7, 2-5+8, 3-6+9]) = [4, 5, 6]; 10*4 + 11*5 + 12*6 + 13 = 180.
  EXPECT_DOUBLE_EQ(net.forward(x)(0, 0), 180.0);
}

TEST(Mlp, BadInputThrowsWithMessage) {
  udil::Rng rng(1);
  EXPECT_THROW(Mlp<float>({.sizes = {3}}, rng), udil::InvalidArgument);
  EXPECT_THROW(Mlp<float>({.sizes = {3, 0, 1}}, rng), udil::InvalidArgument);
  Mlp<float> net({.sizes = {3, 4, 1}}, rng);
  EXPECT_THROW(net.backward(Matrix<float>::Zero(1, 2)), udil::InvalidArgument);  // before forward
  try {
    net.forward(Matrix<float>::Zero(2, 5));
    FAIL() << "expected an exception";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("2 rows"), std::string::npos) << e.what();
  }
  net.forward(Matrix<float>::Zero(3, 5));
  EXPECT_THROW(net.backward(Matrix<float>::Zero(1, 4)), udil::InvalidArgument);
}

TEST(Init, OrthogonalIsOrthogonalWithGain) {
  udil::Rng rng(11);
  for (const auto& [out, in] : {std::pair{8, 5}, std::pair{5, 8}, std::pair{6, 6}}) {
    Mlp<double> net({.sizes = {in, out}, .init = Init::orthogonal, .gain = 1.5}, rng);
    const auto w = net.layer_weights(0);
    const Matrix<double> gram = out >= in ? Matrix<double>(w.transpose() * w) : Matrix<double>(w * w.transpose());
    EXPECT_LT((gram - 2.25 * Matrix<double>::Identity(gram.rows(), gram.cols())).norm(), 1e-12);
    EXPECT_EQ(net.layer_bias(0).norm(), 0.0);
  }
}

TEST(Init, PytorchDefaultAndXavierBounds) {
  udil::Rng rng(5);
  Mlp<double> net({.sizes = {100, 50}}, rng);
  const double bound = 1.0 / std::sqrt(100.0);
  EXPECT_LE(net.parameters().cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(net.parameters().cwiseAbs().maxCoeff(), 0.95 * bound);
  // Uniform(-a, a) has variance a^2 / 3.
  EXPECT_NEAR(net.layer_weights(0).array().square().mean(), bound * bound / 3.0, 0.1 * bound * bound / 3.0);
  Mlp<double> xavier({.sizes = {100, 50}, .init = Init::xavier_uniform, .gain = 2.0}, rng);
  const double a = 2.0 * std::sqrt(6.0 / 150.0);
  EXPECT_LE(xavier.layer_weights(0).cwiseAbs().maxCoeff(), a);
  EXPECT_GT(xavier.layer_weights(0).cwiseAbs().maxCoeff(), 0.95 * a);
  EXPECT_EQ(xavier.layer_bias(0).norm(), 0.0);
}

// Full-batch regression of y = sin(2x) on [-1.5, 1.5] with MSE and Adam.
template <class Scalar>
Eigen::VectorXd train_regression(std::uint64_t seed, int steps, double* final_mse) {
  udil::Rng rng(seed);
  Mlp<Scalar> net({.sizes = {1, 32, 32, 1}, .hidden = Activation::tanh}, rng);
  udil::nn::Adam<Scalar> adam({.learning_rate = 3e-3}, net.parameter_count());
  const int n = 64;
  Matrix<Scalar> x(1, n), y(1, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = static_cast<Scalar>(-1.5 + 3.0 * i / (n - 1));
    y(0, i) = static_cast<Scalar>(std::sin(2.0 * x(0, i)));
  }
  double mse = 0.0;
  for (int s = 0; s < steps; ++s) {
    net.zero_gradients();
    const Matrix<Scalar> error = net.forward(x) - y;
    mse = static_cast<double>(error.squaredNorm()) / n;
    net.accumulate_gradients(Scalar(2) / n * error);
    adam.step(net.parameters(), net.gradients());
  }
  *final_mse = mse;
  return net.parameters().template cast<double>();
}

TEST(Mlp, FitsSmoothRegression) {
  double mse = 0.0;
  train_regression<float>(1, 1500, &mse);
  EXPECT_LT(mse, 2e-3);  // the target's variance is about 0.45
}

TEST(Mlp, TrainingIsBitIdenticalForTheSameSeed) {
  double mse_a = 0.0, mse_b = 0.0, mse_c = 0.0;
  const Eigen::VectorXd a = train_regression<float>(9, 50, &mse_a);
  const Eigen::VectorXd b = train_regression<float>(9, 50, &mse_b);
  const Eigen::VectorXd c = train_regression<float>(10, 50, &mse_c);
  EXPECT_EQ(a, b);
  EXPECT_EQ(mse_a, mse_b);
  EXPECT_NE(a, c);
}

TEST(Mlp, LearnsXor) {
  udil::Rng rng(2);
  Mlp<double> net({.sizes = {2, 8, 1}, .hidden = Activation::tanh, .output = Activation::sigmoid}, rng);
  udil::nn::Adam<double> adam({.learning_rate = 0.05}, net.parameter_count());
  Matrix<double> x(2, 4), label(1, 4);
  x << 0, 0, 1, 1, 0, 1, 0, 1;
  label << 0, 1, 1, 0;
  for (int s = 0; s < 500; ++s) {
    net.zero_gradients();
    const Matrix<double>& p = net.forward(x);
    // Binary cross-entropy through the sigmoid output: dL/dp = (p - t) / (p (1 - p)) / n.
    const Matrix<double> grad = ((p - label).array() / (p.array() * (1.0 - p.array())) / 4.0).matrix();
    net.accumulate_gradients(grad);
    adam.step(net.parameters(), net.gradients());
  }
  Matrix<double> p;
  net.predict(x, p);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p(0, i), label(0, i), 0.1) << "sample " << i;
  }
}

}  // namespace
