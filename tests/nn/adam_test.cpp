#include <gtest/gtest.h>

#include <udil/nn/adam.hpp>

namespace {

using udil::nn::Adam;
using udil::nn::AdamConfig;
using Vec = Eigen::VectorXd;

// Reference values: Adam's update written out by hand for p0 = 1 and gradients 0.5, -1, 2
// (m_t = b1 m + (1-b1) g, v_t = b2 v + (1-b2) g^2, evaluated in double precision).
Vec run(const AdamConfig& config, Vec p, const std::vector<Vec>& gradients) {
  Adam<double> adam(config, p.size());
  for (const Vec& g : gradients) adam.step(p, g);
  return p;
}

TEST(Adam, PytorchConventionMatchesHandComputedSteps) {
  Vec p(1);
  p << 1.0;
  Adam<double> adam({.learning_rate = 0.1}, 1);
  // Step 1: m_hat = g, v_hat = g^2, so p -= lr * g / (|g| + eps) = 1 - 0.1 * 0.5 / (0.5 + 1e-8).
  adam.step(p, Vec::Constant(1, 0.5));
  EXPECT_NEAR(p(0), 0.900000002, 1e-12);
  adam.step(p, Vec::Constant(1, -1.0));
  EXPECT_NEAR(p(0), 0.9366103542405654, 1e-12);
  adam.step(p, Vec::Constant(1, 2.0));
  EXPECT_NEAR(p(0), 0.8946447927181046, 1e-12);
  EXPECT_EQ(adam.step_count(), 3);
  // m_3 = 0.9 * (0.9 * 0.05 - 0.1) + 0.2 = 0.1505.
  EXPECT_NEAR(adam.first_moment()(0), 0.1505, 1e-15);
}

TEST(Adam, EpsilonConventionsDiffer) {
  const std::vector<Vec> grads{Vec::Constant(1, 0.5), Vec::Constant(1, -1.0), Vec::Constant(1, 2.0)};
  const Vec p0 = Vec::Constant(1, 1.0);
  EXPECT_NEAR(run({.learning_rate = 0.1, .epsilon = 1e-3}, p0, grads)(0), 0.8948298359629395, 1e-12);
  EXPECT_NEAR(run({.learning_rate = 0.1, .epsilon = 1e-3, .tensorflow_epsilon = true}, p0, grads)(0),
              0.9001574028195864, 1e-12);
}

TEST(Adam, GlobalNormClipping) {
  // g = (3, 4), norm 5, clipped to 1: the first step is lr * g_i / |g_i| regardless of the scale,
  // so the clipping is visible in the moments: m_1 = 0.1 * g / (5 + 1e-6).
  Vec p = Vec::Zero(2), g(2);
  g << 3.0, 4.0;
  Adam<double> adam({.max_grad_norm = 1.0}, 2);
  adam.step(p, g);
  EXPECT_NEAR(adam.first_moment()(0), 0.1 * 3.0 / (5.0 + 1e-6), 1e-15);
  EXPECT_NEAR(adam.first_moment()(1), 0.1 * 4.0 / (5.0 + 1e-6), 1e-15);
  EXPECT_DOUBLE_EQ(adam.last_gradient_norm(), 5.0);
  // Below the threshold nothing changes.
  Adam<double> loose({.max_grad_norm = 10.0}, 2);
  loose.step(p, g);
  EXPECT_NEAR(loose.first_moment()(1), 0.4, 1e-15);
}

TEST(Adam, WeightDecayL2AndDecoupled) {
  // L2: the gradient becomes g + wd * p = 0 + 0.5 * 2 = 1; the first step moves by lr * sign = 0.1.
  Vec p = Vec::Constant(1, 2.0);
  Adam<double> l2({.learning_rate = 0.1, .weight_decay = 0.5}, 1);
  l2.step(p, Vec::Zero(1));
  EXPECT_NEAR(p(0), 1.9, 1e-7);
  // Decoupled: p *= 1 - lr * wd first (2 -> 1.9), then the Adam step of g = 0 moves nothing.
  p(0) = 2.0;
  Adam<double> decoupled({.learning_rate = 0.1, .weight_decay = 0.5, .decoupled_weight_decay = true}, 1);
  decoupled.step(p, Vec::Zero(1));
  EXPECT_DOUBLE_EQ(p(0), 1.9);
}

TEST(Adam, SharedSecondMomentKeepsTheRatioOfTheSteps) {
  // With a constant gradient m_hat = g and v_hat = g^2 at every step, so each step moves entry i
  // by lr g_i / rms(g) (per entry: lr sign(g_i)). 3000 entries span three chunks.
  const Eigen::Index n = 3000;
  const Vec g = Vec::LinSpaced(n, -2.0, 4.0), p0 = Vec::LinSpaced(n, 1.0, -1.0);
  const double rms = std::sqrt(g.squaredNorm() / static_cast<double>(n));
  const Vec shared =
      run({.learning_rate = 0.01, .epsilon = 1e-12, .shared_second_moment = true}, p0, {g, g, g});
  const Vec own = run({.learning_rate = 0.01, .epsilon = 1e-12}, p0, {g, g, g});
  for (Eigen::Index i = 0; i < n; i += 599) {
    EXPECT_NEAR(shared(i), p0(i) - 3 * 0.01 * g(i) / rms, 1e-12) << i;
    EXPECT_NEAR(own(i), p0(i) - 3 * 0.01 * (g(i) > 0 ? 1.0 : -1.0), 1e-9) << i;
  }
  // Two entries, changing gradients: step 1 moves by lr g / sqrt(mean g^2) = 0.1 (3, 1) / sqrt(5).
  Vec q = Vec::Zero(2);
  Adam<double> adam({.learning_rate = 0.1, .epsilon = 1e-12, .shared_second_moment = true}, 2);
  adam.step(q, (Vec(2) << 3.0, 1.0).finished());
  EXPECT_NEAR(q(0), -0.3 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(q(1), -0.1 / std::sqrt(5.0), 1e-12);
  adam.step(q, (Vec(2) << -1.0, 1.0).finished());
  // m2 = 0.9 (0.3, 0.1) + 0.1 (-1, 1) = (0.17, 0.19), v2 = 0.999 (0.009, 0.001) + 0.001 (1, 1).
  const double c1 = 1 - 0.81, c2 = 1 - 0.999 * 0.999;
  const double root = std::sqrt(((0.999 * 0.009 + 0.001) + (0.999 * 0.001 + 0.001)) / 2 / c2);
  EXPECT_NEAR(q(0), -0.3 / std::sqrt(5.0) - 0.1 * (0.27 - 0.1) / c1 / root, 1e-12);
  EXPECT_NEAR(q(1), -0.1 / std::sqrt(5.0) - 0.1 * (0.09 + 0.1) / c1 / root, 1e-12);
}

TEST(Adam, StateRoundTripContinuesIdentically) {
  Vec p = Vec::LinSpaced(4, -1.0, 1.0), q;
  Vec g = Vec::LinSpaced(4, 0.3, -0.2);
  Adam<double> a({}, 4), b({}, 4);
  a.step(p, g);
  a.step(p, g);
  b.set_state(a.first_moment(), a.second_moment(), a.step_count());
  q = p;
  a.step(p, g);
  b.step(q, g);
  EXPECT_EQ(p, q);
  EXPECT_THROW(b.set_state(Vec::Zero(3), Vec::Zero(4), 1), udil::InvalidArgument);
}

TEST(Adam, RejectsBadConfigAndSizes) {
  EXPECT_THROW(Adam<float>({.beta1 = 1.0}, 3), udil::InvalidArgument);
  EXPECT_THROW(Adam<float>({.epsilon = 0.0}, 3), udil::InvalidArgument);
  Adam<float> adam({}, 3);
  Eigen::VectorXf p = Eigen::VectorXf::Zero(2);
  EXPECT_THROW(adam.step(p, Eigen::VectorXf::Zero(2)), udil::InvalidArgument);
  EXPECT_THROW(adam.set_learning_rate(-1.0), udil::InvalidArgument);
  adam.set_learning_rate(0.5);
  EXPECT_EQ(adam.learning_rate(), 0.5);
}

}  // namespace
