#include <gtest/gtest.h>

#include <udil/imitation/affine_encoder.hpp>
#include <udil/nn/adam.hpp>

#include <limits>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "../nn/gradient_check.hpp"

namespace {

using udil::AffineEncoder;
using udil::nn::Matrix;

Matrix<double> random_matrix(Eigen::Index rows, Eigen::Index cols, udil::Rng& rng) {
  Matrix<double> m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = rng.normal();
  return m;
}

template <class Encoder>
void check_gradient(Encoder encoder, udil::Rng& rng) {
  const Matrix<double> s = random_matrix(encoder.input_dim(), 6, rng);
  const Matrix<double> r = random_matrix(encoder.output_dim(), 6, rng);
  auto loss = [&](const Eigen::VectorXd& theta) {
    Encoder copy = encoder;
    copy.parameters() = theta;
    Matrix<double> z;
    copy.forward(s, z);
    return (z.array() * r.array()).sum();
  };
  encoder.zero_gradients();
  encoder.backward(s, r);
  const Eigen::VectorXd numeric = udil::test::numerical_gradient(loss, encoder.parameters());
  EXPECT_LT(udil::test::relative_error(encoder.gradients(), numeric), 1e-6);
}

TEST(AffineEncoder, GradientsMatchFiniteDifferences) {
  udil::Rng rng(4);
  check_gradient(
      AffineEncoder<3, double>({.input_dim = 5, .use_bias = true, .init_scale = 3.0}, rng), rng);
  check_gradient(
      AffineEncoder<3, double>({.input_dim = 5, .use_bias = false, .init_scale = 3.0}, rng), rng);
  check_gradient(AffineEncoder<Eigen::Dynamic, double>(
                     {.input_dim = 4, .output_dim = 2, .use_bias = true}, rng),
                 rng);
  check_gradient(AffineEncoder<3, double>({.input_dim = 5,
                                           .use_bias = true,
                                           .range = udil::WeightRange::nonnegative,
                                           .init_scale = 3.0},
                                          rng),
                 rng);
  check_gradient(AffineEncoder<3, double>({.input_dim = 5,
                                           .use_bias = true,
                                           .range = udil::WeightRange::simplex,
                                           .init_scale = 3.0},
                                          rng),
                 rng);
}

TEST(AffineEncoder, WeightPenaltyGradientMatchesFiniteDifferences) {
  udil::Rng rng(9);
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> support(2, 4);
  support << true, false, true, true, false, true, true, false;
  for (const auto range :
       {udil::WeightRange::symmetric, udil::WeightRange::nonnegative, udil::WeightRange::simplex})
    for (const bool masked : {false, true}) {
      AffineEncoder<Eigen::Dynamic, double> encoder(
          {.input_dim = 4,
           .output_dim = 2,
           .use_bias = true,
           .range = range,
           .init_scale = 2.0,
           .support = masked ? support : Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>()},
          rng);
      const auto penalty = [&](const Eigen::VectorXd& theta) {
        AffineEncoder<Eigen::Dynamic, double> copy = encoder;
        copy.parameters() = theta;
        return 0.7 * copy.weights().squaredNorm() + 0.3 * copy.weights().cwiseAbs().sum();
      };
      encoder.zero_gradients();
      encoder.add_weight_penalty_gradient(0.7, 0.3);
      const Eigen::VectorXd numeric = udil::test::numerical_gradient(penalty, encoder.parameters());
      EXPECT_LT(udil::test::relative_error(encoder.gradients(), numeric), 1e-6);
      EXPECT_EQ(encoder.gradients().segment(8, 2).norm(), 0.0);  // the bias is not priced
    }
}

TEST(AffineEncoder, ForwardIsAffineWithBoundedEntries) {
  udil::Rng rng(5);
  AffineEncoder<2, double> g({.input_dim = 3, .use_bias = true, .max_magnitude = 5.0}, rng);
  // Raw parameters far out on both sides: the effective entries saturate near +-5, never beyond.
  for (Eigen::Index i = 0; i < g.parameter_count(); ++i) g.parameters()(i) = (i % 2 ? 40.0 : -40.0);
  EXPECT_LE(g.weights().cwiseAbs().maxCoeff(), 5.0);
  EXPECT_GT(g.weights().cwiseAbs().minCoeff(), 4.99);
  EXPECT_LE(g.bias().cwiseAbs().maxCoeff(), 5.0);
  // Zero raw parameters give W = 0, b = 0; 2 sigmoid(t) - 1 at t = log(3) is 1/2.
  g.parameters().setZero();
  g.parameters()(0) = std::log(3.0);
  const Matrix<double> s = random_matrix(3, 4, rng);
  Matrix<double> z;
  g.forward(s, z);
  EXPECT_NEAR(z(0, 2), 2.5 * s(0, 2), 1e-12);
  EXPECT_NEAR(z(1, 3), 0.0, 1e-15);
  EXPECT_EQ(g.parameter_count(), 2 * 3 + 2);
}

TEST(AffineEncoder, NonnegativeRangeKeepsEveryEntryInZeroToBound) {
  udil::Rng rng(6);
  AffineEncoder<2, double> g(
      {.input_dim = 3, .use_bias = true, .range = udil::WeightRange::nonnegative}, rng);
  for (Eigen::Index i = 0; i < g.parameter_count(); ++i) g.parameters()(i) = (i % 2 ? 40.0 : -40.0);
  EXPECT_GE(g.weights().minCoeff(), 0.0);
  EXPECT_LT(g.weights().minCoeff(), 1e-6);
  EXPECT_LE(g.weights().maxCoeff(), 5.0);
  EXPECT_GT(g.weights().maxCoeff(), 4.99);
  EXPECT_GE(g.bias().minCoeff(), 0.0);
  // M sigmoid(0) = M / 2; M sigmoid(log 3) = 3 M / 4.
  g.parameters().setZero();
  g.parameters()(0) = std::log(3.0);
  const Matrix<double> s = random_matrix(3, 4, rng);
  Matrix<double> z;
  g.forward(s, z);
  EXPECT_NEAR(z(0, 2), 3.75 * s(0, 2) + 2.5 * (s(1, 2) + s(2, 2)) + 2.5, 1e-12);
}

// initial_weight moves where W starts, in either range; b stays at the range's centre.
TEST(AffineEncoder, InitialWeightSetsWhereTheWeightsStart) {
  udil::Rng rng(12);
  AffineEncoder<3, double> g({.input_dim = 16, .use_bias = true, .range = udil::WeightRange::nonnegative,
                              .init_scale = 0.0, .initial_weight = 0.25},
                             rng);
  EXPECT_NEAR(g.weights().minCoeff(), 0.25, 1e-12);
  EXPECT_NEAR(g.weights().maxCoeff(), 0.25, 1e-12);
  EXPECT_NEAR(g.bias().maxCoeff(), 2.5, 1e-12);
  // With spread, the raw weights lie within +-1/4 of the preimage: W in 5 sigmoid(logit(0.05) +- 0.25).
  AffineEncoder<3, double> spread(
      {.input_dim = 16, .range = udil::WeightRange::nonnegative, .initial_weight = 0.25}, rng);
  const auto w = [](double t) { return 5.0 / (1.0 + std::exp(-t)); };
  const double centre = std::log(0.05 / 0.95);
  EXPECT_GE(spread.weights().minCoeff(), w(centre - 0.25));
  EXPECT_LE(spread.weights().maxCoeff(), w(centre + 0.25));
  EXPECT_LT(spread.weights().minCoeff(), 0.22);
  EXPECT_GT(spread.weights().maxCoeff(), 0.28);
  AffineEncoder<2, double> symmetric({.input_dim = 4, .init_scale = 0.0, .initial_weight = -1.5}, rng);
  EXPECT_NEAR(symmetric.weights().maxCoeff(), -1.5, 1e-12);
  // Outside the open range: a clear error.
  using Config = udil::AffineEncoderConfig;
  EXPECT_THROW(AffineEncoder<2>(Config{.input_dim = 4, .range = udil::WeightRange::nonnegative,
                                       .initial_weight = 0.0},
                                rng),
               udil::InvalidArgument);
  EXPECT_THROW(AffineEncoder<2>(Config{.input_dim = 4, .initial_weight = 5.0}, rng), udil::InvalidArgument);
  EXPECT_THROW(AffineEncoder<2>(Config{.input_dim = 4, .initial_weight = -5.5}, rng), udil::InvalidArgument);
}

// A weight pushed toward 0 for 30000 steps drifts into the flat end of the sigmoid; when the push
// reverses, it takes the unbounded raw parameter far longer to climb back above 1 than one kept
// within +-5, which stops at 5 sigmoid(-5).
TEST(AffineEncoder, LogitBoundLetsAWeightPushedToAnEndComeBackSooner) {
  struct Path {
    double lowest = 5.0;
    int steps_back_above_one = -1;  // after the push reverses; -1: never
  };
  const auto push_down_then_up = [](std::optional<double> logit_bound) {
    udil::Rng rng(3);
    AffineEncoder<1, double> g({.input_dim = 1, .range = udil::WeightRange::nonnegative, .init_scale = 0.0,
                                .initial_weight = 0.25, .logit_bound = logit_bound},
                               rng);
    udil::nn::Adam<double> adam({.learning_rate = 1e-3}, g.parameter_count());
    const udil::nn::Matrix<double> s = udil::nn::Matrix<double>::Ones(1, 1);
    Path path;
    constexpr int down = 30000;
    for (int step = 0; step < down + 30000 && path.steps_back_above_one < 0; ++step) {
      g.zero_gradients();
      g.backward(s, udil::nn::Matrix<double>::Constant(1, 1, step < down ? 1.0 : -1.0));
      adam.step(g.parameters(), g.gradients());
      g.clamp_to_logit_bound();
      path.lowest = std::min(path.lowest, g.weights()(0, 0));
      if (step >= down && g.weights()(0, 0) > 1.0) path.steps_back_above_one = step - down;
    }
    return path;
  };
  const Path free = push_down_then_up(std::nullopt), bounded = push_down_then_up(5.0);
  EXPECT_LT(free.lowest, 1e-3);
  EXPECT_NEAR(bounded.lowest, 5.0 / (1.0 + std::exp(5.0)), 1e-9);
  ASSERT_GT(bounded.steps_back_above_one, 0);
  EXPECT_TRUE(free.steps_back_above_one < 0 || free.steps_back_above_one > 2 * bounded.steps_back_above_one)
      << "free " << free.steps_back_above_one << " steps, bounded " << bounded.steps_back_above_one;
  udil::Rng rng(4);
  EXPECT_THROW(AffineEncoder<1>({.input_dim = 2, .logit_bound = 0.0}, rng), udil::InvalidArgument);
}

TEST(AffineEncoder, StandardizedInputsActInUnitsOfTheirSpread) {
  udil::Rng rng(7);
  AffineEncoder<2, double> g({.input_dim = 3, .use_bias = true, .init_scale = 3.0}, rng);
  // Entry 0 spread 10 around 5, entry 1 spread 0.1 around -1, entry 2 constant 4.
  Matrix<double> warmup(3, 2);
  warmup << -5, 15, -1.1, -0.9, 4, 4;
  g.standardize_inputs(warmup);
  ASSERT_TRUE(g.standardizes_inputs());
  EXPECT_NEAR(g.input_shift()(0), 5.0, 1e-12);
  EXPECT_NEAR(g.input_inverse_scale()(1), 10.0, 1e-9);
  EXPECT_EQ(g.input_inverse_scale()(2), 1.0);  // no spread: only centred
  Matrix<double> s(3, 1), z;
  s << 25, -0.8, 6;  // (2, 2, 2) in standardised units
  g.forward(s, z);
  const Eigen::Vector2d expected = g.weights() * Eigen::Vector3d(2, 2, 2) + g.bias();
  EXPECT_NEAR((z - expected).norm(), 0.0, 1e-9);
  check_gradient(g, rng);
  EXPECT_THROW(g.standardize_inputs(Matrix<double>::Zero(3, 1)), udil::InvalidArgument);
  EXPECT_THROW(g.standardize_inputs(Matrix<double>::Zero(2, 4)), udil::InvalidArgument);
  auto fixed = AffineEncoder<2, double>::selection(3, {0, 1});
  EXPECT_THROW(fixed.standardize_inputs(warmup), udil::InvalidArgument);
}

TEST(AffineEncoder, StepScaledInputsActInUnitsOfTheirStepSpread) {
  udil::Rng rng(8);
  AffineEncoder<2, double> g({.input_dim = 2, .init_scale = 3.0}, rng);
  // Entry 0 drifts by 1 or 3 per step (step sd 1), entry 1 jumps by +-10 (step sd 10).
  Matrix<double> s(2, 4), s_next(2, 4);
  s << 0, 1, 4, 5, 0, 10, 0, 10;
  s_next << 1, 4, 5, 8, 10, 0, 10, 0;
  g.standardize_inputs_by_steps(s, s_next);
  EXPECT_NEAR(g.input_shift()(0), 2.5, 1e-12);
  EXPECT_NEAR(g.input_shift()(1), 5.0, 1e-12);
  EXPECT_NEAR(g.input_inverse_scale()(0), 1.0, 1e-12);
  EXPECT_NEAR(g.input_inverse_scale()(1), 0.1, 1e-12);
  AffineEncoder<2, double> by_value = g;
  by_value.standardize_inputs(s);
  EXPECT_GT(std::abs(by_value.input_inverse_scale()(0) - 1.0), 0.1);
  EXPECT_THROW(g.standardize_inputs_by_steps(s, s_next.leftCols(3)), udil::InvalidArgument);
  Matrix<double> bad = s_next;
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(g.standardize_inputs_by_steps(s, bad), udil::InvalidArgument);
}

TEST(AffineEncoder, SelectionFormCopiesDimensions) {
  auto g = AffineEncoder<2, float>::selection(4, {3, 1});
  EXPECT_FALSE(g.trainable());
  EXPECT_EQ(g.parameter_count(), 0);
  Matrix<float> s(4, 2), z;
  s << 0, 1, 2, 3, 4, 5, 6, 7;
  g.forward(s, z);
  EXPECT_EQ(z(0, 0), 6.0f);
  EXPECT_EQ(z(1, 1), 3.0f);
  g.backward(s, Matrix<float>::Ones(2, 2));  // no parameters: nothing to do, no failure
  EXPECT_THROW((AffineEncoder<2, float>::selection(4, {5, 1})), udil::InvalidArgument);
  EXPECT_THROW((AffineEncoder<2, float>::selection(4, {0})), udil::InvalidArgument);
}

// A trainable g started at a given map: W is that map (the oracle's selection here), and the
// gradient flows through it as through any other start.
TEST(AffineEncoder, SetWeightsStartsATrainableEncoderAtAGivenMap) {
  udil::Rng rng(3);
  AffineEncoder<2, double> g({.input_dim = 4}, rng);
  const auto oracle = AffineEncoder<2, double>::selection(4, {3, 1});
  Matrix<double> w = AffineEncoder<2, double>::selection(4, {3, 1}).weights();
  g.set_weights(w);
  EXPECT_LT((g.weights() - w).cwiseAbs().maxCoeff(), 1e-12);
  check_gradient(g, rng);
  // The selection form has nothing to set; a wrong shape or an entry outside (-5, 5) is rejected.
  auto fixed = oracle;
  EXPECT_THROW(fixed.set_weights(w), udil::InvalidArgument);
  EXPECT_THROW(g.set_weights(Matrix<double>::Zero(3, 4)), udil::InvalidArgument);
  w(0, 0) = 5.0;
  EXPECT_THROW(g.set_weights(w), udil::InvalidArgument);
  AffineEncoder<2, double> nonnegative({.input_dim = 4, .range = udil::WeightRange::nonnegative}, rng);
  EXPECT_THROW(nonnegative.set_weights(Matrix<double>::Zero(2, 4)), udil::InvalidArgument);
}

// A simplex row is a scale times shares: every entry starts at initial_weight, a steady pull on
// one entry makes the others shrink (where the nonnegative range leaves them), and a set map
// comes back as it was given.
TEST(AffineEncoder, SimplexRowsMakeTheirEntriesCompete) {
  udil::Rng rng(21);
  using udil::WeightRange;
  const auto config = [](WeightRange range) {
    return udil::AffineEncoderConfig{
        .input_dim = 4, .range = range, .init_scale = 0.0, .initial_weight = 0.25};
  };
  AffineEncoder<1, double> simplex(config(WeightRange::simplex), rng);
  AffineEncoder<1, double> nonnegative(config(WeightRange::nonnegative), rng);
  EXPECT_EQ(simplex.parameter_count(), 4 + 1);
  EXPECT_LT((simplex.weights().array() - 0.25).abs().maxCoeff(), 1e-12);
  // Entry 0 is 1 in every state, the others zero-mean: maximising z pulls on entry 0 alone.
  Matrix<double> s = random_matrix(4, 16, rng);
  s.row(0).setOnes();
  s.bottomRows(3).colwise() -= s.bottomRows(3).rowwise().mean();
  const auto train = [&](AffineEncoder<1, double>& g) {
    udil::nn::Adam<double> adam({.learning_rate = 0.01}, g.parameter_count());
    for (int step = 0; step < 300; ++step) {
      g.zero_gradients();
      g.backward(s, -Matrix<double>::Ones(1, 16));
      adam.step(g.parameters(), g.gradients());
    }
  };
  train(simplex);
  train(nonnegative);
  EXPECT_GT(simplex.weights()(0, 0), 1.0);
  EXPECT_LT(simplex.weights().rightCols(3).maxCoeff(), 0.1);
  EXPECT_GT(nonnegative.weights()(0, 0), 1.0);
  EXPECT_GT(nonnegative.weights().rightCols(3).minCoeff(), 0.24);
  EXPECT_GE(simplex.weights().minCoeff(), 0.0);
  EXPECT_LT(simplex.weights().sum(), 5.0);

  Matrix<double> w(2, 3);
  w << 0.5, 1.0, 2.0, 0.1, 0.1, 4.7;
  AffineEncoder<2, double> g({.input_dim = 3, .use_bias = true, .range = WeightRange::simplex},
                             rng);
  g.set_weights(w);
  EXPECT_LT((g.weights() - w).cwiseAbs().maxCoeff(), 1e-12);
  check_gradient(g, rng);
  w(1, 2) = 4.9;  // the row sums to 5.1, past the bound on its scale
  EXPECT_THROW(g.set_weights(w), udil::InvalidArgument);
  w(1, 2) = 0.0;
  EXPECT_THROW(g.set_weights(w), udil::InvalidArgument);
  // 0.25 on each of 20 entries would start the scale at the bound 5.
  EXPECT_THROW((AffineEncoder<1>(
                   {.input_dim = 20, .range = WeightRange::simplex, .initial_weight = 0.25}, rng)),
               udil::InvalidArgument);
}

// Entries outside the support are 0 and stay 0 however hard the loss pulls on them; those inside
// train as usual, with exact gradients, in either range.
TEST(AffineEncoder, SupportHoldsEveryOtherEntryAtZero) {
  udil::Rng rng(8);
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> support =
      Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(2, 4, false);
  support(0, 3) = support(1, 1) = support(1, 2) = true;
  for (const auto range :
       {udil::WeightRange::symmetric, udil::WeightRange::nonnegative, udil::WeightRange::simplex}) {
    AffineEncoder<2, double> g({.input_dim = 4, .use_bias = true, .range = range,
                                .init_scale = 3.0, .support = support},
                               rng);
    check_gradient(g, rng);
    udil::nn::Adam<double> adam({.learning_rate = 0.1}, g.parameter_count());
    const Matrix<double> s = random_matrix(4, 8, rng);
    const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> outside = !support;
    const Matrix<double> before = g.weights();
    for (int step = 0; step < 20; ++step) {
      g.zero_gradients();
      g.backward(s, Matrix<double>::Ones(2, 8));  // a steady pull on every entry, outside too
      adam.step(g.parameters(), g.gradients());
    }
    const Matrix<double> after = g.weights();
    EXPECT_EQ(outside.select(after.array(), 0.0).cwiseAbs().maxCoeff(), 0.0);
    for (Eigen::Index j = 0; j < 4; ++j)
      for (Eigen::Index i = 0; i < 2; ++i)
        if (support(i, j)) {
          EXPECT_GT(std::abs(after(i, j) - before(i, j)), 0.05) << i << ", " << j;
        }
    Matrix<double> z;
    g.forward(s, z);
    EXPECT_LT((z.row(0).array() - after(0, 3) * s.row(3).array() - g.bias()(0)).abs().maxCoeff(),
              1e-12);
  }
  // The support's shape must be g's, every row must allow an entry, and a map set on g must keep
  // the others at 0.
  using Config = udil::AffineEncoderConfig;
  EXPECT_THROW(AffineEncoder<2>(Config{.input_dim = 3, .support = support}, rng), udil::InvalidArgument);
  auto empty_row = support;
  empty_row.row(1).setConstant(false);
  EXPECT_THROW(AffineEncoder<2>(Config{.input_dim = 4, .support = empty_row}, rng),
               udil::InvalidArgument);
  AffineEncoder<2, double> g({.input_dim = 4, .support = support}, rng);
  Matrix<double> w = Matrix<double>::Zero(2, 4);
  w(0, 3) = 1.0;
  g.set_weights(w);
  EXPECT_DOUBLE_EQ(g.weights()(0, 3), 1.0);
  w(0, 0) = 0.5;
  EXPECT_THROW(g.set_weights(w), udil::InvalidArgument);
}

// Restricting the support keeps the kept entries' values (a simplex row's scale shrinks to their
// sum), drops the others to 0 for good, and refuses an entry outside the current support or a
// row left empty.
TEST(AffineEncoder, RestrictSupportKeepsTheChosenEntries) {
  udil::Rng rng(5);
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> kept =
      Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(2, 3, false);
  kept(0, 2) = kept(1, 0) = kept(1, 1) = true;
  for (const auto range : {udil::WeightRange::symmetric, udil::WeightRange::nonnegative}) {
    AffineEncoder<2, double> g({.input_dim = 3, .range = range, .init_scale = 3.0}, rng);
    const Matrix<double> before = g.weights();
    g.restrict_support(kept);
    EXPECT_EQ(g.weights(), kept.select(before.array(), 0.0).matrix());
    check_gradient(g, rng);
    g.zero_gradients();
    g.backward(random_matrix(3, 4, rng), Matrix<double>::Ones(2, 4));
    EXPECT_EQ(g.gradients()(0), 0.0);  // entry (0, 0), outside
    auto wider = kept;
    wider(0, 0) = true;
    EXPECT_THROW(g.restrict_support(wider), udil::InvalidArgument);
    auto empty_row = kept;
    empty_row.row(0).setConstant(false);
    EXPECT_THROW(g.restrict_support(empty_row), udil::InvalidArgument);
    EXPECT_EQ(g.weights(), kept.select(before.array(), 0.0).matrix());  // unchanged by refusals
  }
  AffineEncoder<2, double> simplex({.input_dim = 3, .range = udil::WeightRange::simplex}, rng);
  const Matrix<double> before = simplex.weights();
  simplex.restrict_support(kept);
  EXPECT_LT((simplex.weights() - kept.select(before.array(), 0.0).matrix()).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_EQ(simplex.weights()(1, 2), 0.0);
  check_gradient(simplex, rng);
}

TEST(AffineEncoder, RejectsBadConfigAndInputs) {
  udil::Rng rng(1);
  EXPECT_THROW((AffineEncoder<3>({.input_dim = 0}, rng)), udil::InvalidArgument);
  EXPECT_THROW((AffineEncoder<3>({.input_dim = 4, .output_dim = 2}, rng)), udil::InvalidArgument);
  EXPECT_THROW((AffineEncoder<Eigen::Dynamic>({.input_dim = 4}, rng)), udil::InvalidArgument);
  AffineEncoder<3> g({.input_dim = 4}, rng);
  Matrix<float> z;
  EXPECT_THROW(g.forward(Matrix<float>::Zero(5, 2), z), udil::InvalidArgument);
  EXPECT_THROW(g.backward(Matrix<float>::Zero(4, 2), Matrix<float>::Zero(3, 3)),
               udil::InvalidArgument);
}

}  // namespace
