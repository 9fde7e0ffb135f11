#include <gtest/gtest.h>

#include <cmath>
#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/discriminator.hpp>

#include "../nn/gradient_check.hpp"

namespace {

using udil::Discriminator;
using udil::DiscriminatorConfig;
using udil::TransitionFeatures;
using udil::nn::Activation;
using udil::nn::Matrix;
using udil::nn::Vector;

Matrix<double> random_matrix(Eigen::Index rows, Eigen::Index cols, udil::Rng& rng,
                             double mean = 0.0) {
  Matrix<double> m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = mean + rng.normal();
  return m;
}

struct PenaltyCase {
  Activation activation;
  double penalty;
  bool weighted;
  TransitionFeatures features = TransitionFeatures::stacked;
  bool standardize = false;  // standardised by the statistics of a batch of its own
};

// Sets the standardisation from a batch with a spread and offsets unlike the data's.
template <class D>
void standardize_from_other_data(D& d, udil::Rng& rng) {
  Matrix<double> reference(d.input_dim(), 9);
  for (Eigen::Index j = 0; j < reference.cols(); ++j)
    for (Eigen::Index i = 0; i < reference.rows(); ++i)
      reference(i, j) = 0.3 * static_cast<double>(i) + (0.2 + static_cast<double>(i)) * rng.normal();
  d.standardize(reference);
}

class DiscriminatorGradient : public ::testing::TestWithParam<PenaltyCase> {};

// The full loss (cross-entropy + gradient penalty with fixed interpolates) against central
// differences in every parameter: this checks the second-order (double backprop) gradient.
TEST_P(DiscriminatorGradient, ParameterGradientMatchesFiniteDifferences) {
  udil::Rng rng(21);
  const PenaltyCase c = GetParam();
  Discriminator<Eigen::Dynamic, double> d({.embedding_dim = 2,
                           .transitions = true,
                           .hidden = {6, 5},
                           .activation = c.activation,
                           .gain = 1.3,
                           .gradient_penalty = c.penalty,
                           .features = c.features,
                           .standardize_inputs = c.standardize},
                          rng);
  if (c.standardize) standardize_from_other_data(d, rng);
  // Bias the network so tanh/sigmoid units are away from their symmetric point.
  for (Eigen::Index i = 0; i < d.network().parameter_count(); ++i)
    d.network().parameters()(i) += 0.2 * rng.normal();
  const Matrix<double> expert = random_matrix(4, 5, rng, 0.5),
                       policy = random_matrix(4, 5, rng, -0.5);
  Vector<double> a(5), we(5), wp(5);
  for (int i = 0; i < 5; ++i) {
    a(i) = rng.uniform();
    we(i) = c.weighted ? rng.uniform(0.5, 2.0) : 1.0;
    wp(i) = c.weighted ? rng.uniform(0.5, 2.0) : 1.0;
  }
  const udil::DiscriminatorStats stats = d.compute_gradients(expert, policy, a, we, wp);
  const Eigen::VectorXd analytic = d.network().gradients();
  auto loss = [&](const Eigen::VectorXd& p) {
    Discriminator<Eigen::Dynamic, double> copy = d;
    copy.network().parameters() = p;
    return copy.compute_gradients(expert, policy, a, we, wp).loss;
  };
  const Eigen::VectorXd numeric =
      udil::test::numerical_gradient(loss, d.network().parameters(), 1e-5);
  EXPECT_LT(udil::test::relative_error(analytic, numeric), 1e-6);
  if (c.penalty > 0.0) {
    EXPECT_GT(stats.penalty, 1e-3);  // the penalty term is really exercised
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, DiscriminatorGradient,
                         ::testing::Values(PenaltyCase{Activation::tanh, 0.0, false},
                                           PenaltyCase{Activation::tanh, 10.0, false},
                                           PenaltyCase{Activation::tanh, 10.0, true},
                                           PenaltyCase{Activation::sigmoid, 3.0, true},
                                           PenaltyCase{Activation::relu, 10.0, false},
                                           PenaltyCase{Activation::tanh, 10.0, false, TransitionFeatures::difference},
                                           PenaltyCase{Activation::tanh, 10.0, true, TransitionFeatures::stacked, true},
                                           PenaltyCase{Activation::tanh, 10.0, true, TransitionFeatures::difference, true},
                                           PenaltyCase{Activation::tanh, 10.0, false, TransitionFeatures::change},
                                           PenaltyCase{Activation::tanh, 10.0, true, TransitionFeatures::change, true}));

// The learner-input gradient of the cross-entropy, and its use to train the encoder; with and
// without the feature map in front of the network.
class PolicyInputGradient : public ::testing::TestWithParam<std::pair<TransitionFeatures, bool>> {};

TEST_P(PolicyInputGradient, MatchesFiniteDifferences) {
  udil::Rng rng(8);
  const auto [features, standardize] = GetParam();
  Discriminator<Eigen::Dynamic, double> d({.embedding_dim = 2,
                           .hidden = {7, 7},
                           .gradient_penalty = 0.0,
                           .features = features,
                           .standardize_inputs = standardize},
                          rng);
  if (standardize) standardize_from_other_data(d, rng);
  const Matrix<double> expert = random_matrix(4, 6, rng), policy = random_matrix(4, 6, rng);
  Vector<double> wp = Vector<double>::LinSpaced(6, 0.5, 1.5);
  d.compute_gradients(expert, policy, Vector<double>(), Vector<double>(), wp);
  const Matrix<double> analytic = d.policy_input_gradient();
  auto loss = [&](const Eigen::VectorXd& flat) {
    Discriminator<Eigen::Dynamic, double> copy = d;
    const Matrix<double> p = Eigen::Map<const Matrix<double>>(flat.data(), 4, 6);
    return copy.compute_gradients(expert, p, Vector<double>(), Vector<double>(), wp).cross_entropy;
  };
  const Eigen::VectorXd numeric = udil::test::numerical_gradient(
      loss, Eigen::Map<const Eigen::VectorXd>(policy.data(), policy.size()));
  EXPECT_LT(udil::test::relative_error(
                Eigen::Map<const Eigen::VectorXd>(analytic.data(), analytic.size()), numeric),
            1e-6);
  // The learner-only evaluation gives the same gradient and leaves D's gradients at zero.
  const Matrix<double> alone = d.policy_input_gradient(policy, wp);
  EXPECT_LT((alone - analytic).norm(), 1e-12 * analytic.norm());
  EXPECT_EQ(d.network().gradients().norm(), 0.0);
}

// The non-saturating fooling loss mean softplus(-D(x)) against central differences in x.
TEST_P(PolicyInputGradient, NonSaturatingMatchesFiniteDifferences) {
  udil::Rng rng(9);
  const auto [features, standardize] = GetParam();
  Discriminator<Eigen::Dynamic, double> d({.embedding_dim = 2,
                           .hidden = {7, 7},
                           .features = features,
                           .standardize_inputs = standardize},
                          rng);
  if (standardize) standardize_from_other_data(d, rng);
  const Matrix<double> policy = random_matrix(4, 6, rng);
  const Matrix<double> analytic = d.non_saturating_input_gradient(policy);
  auto loss = [&](const Eigen::VectorXd& flat) {
    const Matrix<double> p = Eigen::Map<const Matrix<double>>(flat.data(), 4, 6);
    Matrix<double> logits;
    d.logits(p, logits);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < logits.cols(); ++i) sum += std::log1p(std::exp(-logits(0, i)));
    return sum / static_cast<double>(logits.cols());
  };
  const Eigen::VectorXd numeric = udil::test::numerical_gradient(
      loss, Eigen::Map<const Eigen::VectorXd>(policy.data(), policy.size()));
  EXPECT_LT(udil::test::relative_error(
                Eigen::Map<const Eigen::VectorXd>(analytic.data(), analytic.size()), numeric),
            1e-6);
  EXPECT_EQ(d.network().gradients().norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(FeatureMaps, PolicyInputGradient,
                         ::testing::Values(std::pair{TransitionFeatures::stacked, false},
                                           std::pair{TransitionFeatures::difference, false},
                                           std::pair{TransitionFeatures::change, false},
                                           std::pair{TransitionFeatures::stacked, true},
                                           std::pair{TransitionFeatures::difference, true},
                                           std::pair{TransitionFeatures::change, true}));

// The feature map: [z; z' - z], standardised by the reference batch's mean and (population) sd,
// which the network then sees; a constant feature is only centred.
TEST(Discriminator, StandardizesTheDifferenceFeatures) {
  udil::Rng rng(3);
  Discriminator<Eigen::Dynamic, double> d(
      {.embedding_dim = 1, .hidden = {3}, .features = TransitionFeatures::difference, .standardize_inputs = true},
      rng);
  Matrix<double> reference(2, 4);
  reference << 1, 2, 3, 4,   // z
      2, 3, 4, 5;            // z' = z + 1: the difference has no spread
  d.standardize(reference);
  EXPECT_NEAR(d.input_shift()(0), 2.5, 1e-12);
  EXPECT_NEAR(d.input_inverse_scale()(0), 1.0 / std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(d.input_shift()(1), 1.0, 1e-12);
  EXPECT_EQ(d.input_inverse_scale()(1), 1.0);
  // The logits are the network's on the features.
  Matrix<double> x(2, 1), features(2, 1), via_map, direct;
  x << 4.0, 7.0;
  features << (4.0 - 2.5) / std::sqrt(1.25), 3.0 - 1.0;
  d.logits(x, via_map);
  d.network().predict(features, direct);
  EXPECT_NEAR(via_map(0, 0), direct(0, 0), 1e-12);
  Discriminator<Eigen::Dynamic, double> off({.embedding_dim = 1, .hidden = {3}}, rng);
  EXPECT_THROW(off.standardize(reference), udil::InvalidArgument);
  EXPECT_THROW(d.standardize(reference.leftCols(1)), udil::InvalidArgument);
}

// The change features z' - z: the network has embedding_dim inputs, the standardisation is the
// steps', and D cannot tell a transition from the same step taken elsewhere in z.
TEST(Discriminator, ChangeFeaturesIgnoreWhereTheStepIs) {
  udil::Rng rng(4);
  Discriminator<Eigen::Dynamic, double> d(
      {.embedding_dim = 2, .hidden = {5}, .features = TransitionFeatures::change, .standardize_inputs = true},
      rng);
  EXPECT_EQ(d.input_dim(), 4);
  EXPECT_EQ(d.feature_dim(), 2);
  Matrix<double> reference(4, 3);
  reference << 0, 10, 20,  // z_1
      5, 5, 5,             // z_2
      1, 12, 23,           // z'_1: steps 1, 2, 3
      5, 5, 5;             // z'_2: no step
  d.standardize(reference);
  ASSERT_EQ(d.input_shift().size(), 2);
  EXPECT_NEAR(d.input_shift()(0), 2.0, 1e-12);
  EXPECT_NEAR(d.input_inverse_scale()(0), 1.0 / std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_EQ(d.input_shift()(1), 0.0);
  const Matrix<double> x = random_matrix(4, 6, rng);
  Matrix<double> moved = x;
  moved.row(0).array() += 7.0;
  moved.row(2).array() += 7.0;
  moved.row(1).array() -= 3.0;
  moved.row(3).array() -= 3.0;
  Matrix<double> a, b;
  d.logits(x, a);
  d.logits(moved, b);
  EXPECT_LT((a - b).norm(), 1e-12 * a.norm());
  // Its input gradient is a step's: equal and opposite in z and z'.
  const Matrix<double>& grad = d.non_saturating_input_gradient(x);
  EXPECT_LT((grad.topRows(2) + grad.bottomRows(2)).norm(), 1e-15);
  EXPECT_GT(grad.norm(), 0.0);
}

// g's gradient against finite differences of its objective -L_D, with D's input `embed(g)`.
template <class Encoder, class Embed>
void expect_fooling_gradient(const Encoder& g, const Discriminator<2, double>& d,
                             const Matrix<double>& expert, Embed& embed) {
  auto objective = [&](const Eigen::VectorXd& theta) {
    Encoder copy = g;
    copy.parameters() = theta;
    Discriminator<2, double> d_copy = d;
    return -d_copy.compute_gradients(expert, embed(copy), Vector<double>()).cross_entropy;
  };
  const Eigen::VectorXd numeric = udil::test::numerical_gradient(objective, g.parameters());
  EXPECT_LT(udil::test::relative_error(g.gradients(), numeric), 1e-6);
}

TEST(Discriminator, FoolingGradientTrainsEncoderAgainstTheLoss) {
  udil::Rng rng(9);
  using Encoder = udil::AffineEncoder<2, double>;
  Encoder g({.input_dim = 3, .use_bias = true, .init_scale = 2.0}, rng);
  Discriminator<2, double> d({.hidden = {6}, .gradient_penalty = 0.0}, rng);
  const Matrix<double> expert = random_matrix(4, 5, rng);
  const Matrix<double> s = random_matrix(3, 5, rng), s_next = random_matrix(3, 5, rng);
  auto embed = [&](Encoder& enc) {
    Matrix<double> z, z_next, x;
    enc.forward(s, z);
    enc.forward(s_next, z_next);
    udil::stack_transitions(z, z_next, x);
    return x;
  };
  d.compute_gradients(expert, embed(g), Vector<double>());
  g.zero_gradients();
  udil::add_fooling_gradient(g, d, s, s_next);
  expect_fooling_gradient(g, d, expert, embed);
}

TEST(Discriminator, FoolingGradientThroughTheChangeHoldsTheLevel) {
  udil::Rng rng(19);
  using Encoder = udil::AffineEncoder<2, double>;
  Encoder g({.input_dim = 3, .use_bias = true, .init_scale = 2.0}, rng);
  Discriminator<2, double> d(
      {.hidden = {6}, .gradient_penalty = 0.0, .features = udil::TransitionFeatures::difference}, rng);
  const Matrix<double> expert = random_matrix(4, 5, rng);
  const Matrix<double> s = random_matrix(3, 5, rng), s_next = random_matrix(3, 5, rng);
  Matrix<double> level;
  g.forward(s, level);
  // D's input with the level z fixed at g's current one and the change z' - z from `enc`.
  auto embed = [&](Encoder& enc) {
    Matrix<double> z, z_next, x;
    enc.forward(s, z);
    enc.forward(s_next, z_next);
    const Matrix<double> moved = level + (z_next - z);
    udil::stack_transitions(level, moved, x);
    return x;
  };
  d.compute_gradients(expert, embed(g), Vector<double>());
  g.zero_gradients();
  udil::add_fooling_gradient(g, d, s, s_next, udil::FoolingPath::change);
  expect_fooling_gradient(g, d, expert, embed);
  // The whole path differs: the level's part is not zero here.
  Encoder whole = g;
  whole.zero_gradients();
  udil::add_fooling_gradient(whole, d, s, s_next);
  EXPECT_GT((whole.gradients() - g.gradients()).norm(), 1e-3 * g.gradients().norm());
  // Stacked features have no change path.
  Discriminator<2, double> stacked({.hidden = {6}, .gradient_penalty = 0.0}, rng);
  stacked.compute_gradients(expert, embed(g), Vector<double>());
  EXPECT_THROW(udil::add_fooling_gradient(g, stacked, s, s_next, udil::FoolingPath::change),
               udil::InvalidArgument);
}

TEST(Discriminator, SeparatesTwoGaussiansAndIsDeterministic) {
  auto train = [](std::uint64_t seed, udil::DiscriminatorStats* last) {
    udil::Rng rng(seed);
    Discriminator<> d({.embedding_dim = 2, .transitions = false, .hidden = {32, 32}}, rng);
    Matrix<float> expert(2, 64), policy(2, 64);
    for (int step = 0; step < 300; ++step) {
      for (int i = 0; i < 64; ++i) {
        expert(0, i) = static_cast<float>(rng.normal(1.0, 0.7));
        expert(1, i) = static_cast<float>(rng.normal(0.5, 0.7));
        policy(0, i) = static_cast<float>(rng.normal(-1.0, 0.7));
        policy(1, i) = static_cast<float>(rng.normal(-0.5, 0.7));
      }
      *last = d.update(expert, policy, rng);
    }
    return d;
  };
  udil::DiscriminatorStats a_stats, b_stats;
  Discriminator<> a = train(3, &a_stats);
  const Discriminator<> b = train(3, &b_stats);
  EXPECT_EQ(a.network().parameters(), b.network().parameters());
  EXPECT_EQ(a_stats.loss, b_stats.loss);
  // The Bayes accuracy of these classes is Phi(|mu| / sigma) = Phi(1.6) = 0.945.
  EXPECT_GT(a_stats.accuracy, 0.85);
  // Sum of two mean logistic losses; chance level is 2 log 2 = 1.39 (the penalty keeps the logit
  // slope near 1, so it cannot approach 0).
  EXPECT_LT(a_stats.cross_entropy, 0.9);
  Matrix<float> probe(2, 2), logits;
  probe << 1.0f, -1.0f, 0.5f, -0.5f;
  a.logits(probe, logits);
  EXPECT_GT(logits(0, 0), 0.5f);
  EXPECT_LT(logits(0, 1), -0.5f);
}

TEST(Discriminator, RewardForms) {
  udil::Rng rng(2);
  Discriminator<Eigen::Dynamic, double> d({.embedding_dim = 1, .transitions = false, .hidden = {4}}, rng);
  Matrix<double> x = random_matrix(1, 8, rng), logit, airl, gail;
  d.logits(x, logit);
  d.rewards(x, udil::RewardForm::airl, airl);
  d.rewards(x, udil::RewardForm::gail, gail);
  EXPECT_EQ(airl, logit);
  for (Eigen::Index i = 0; i < 8; ++i) {
    const double sigma = 1.0 / (1.0 + std::exp(-logit(0, i)));
    EXPECT_NEAR(gail(0, i), -std::log(1.0 - sigma + 1e-8), 1e-12);
  }
}

TEST(Discriminator, RejectsBadInputs) {
  udil::Rng rng(2);
  EXPECT_THROW((Discriminator<>({}, rng)), udil::InvalidArgument);  // embedding_dim unset
  EXPECT_THROW((Discriminator<3>({.embedding_dim = 2}, rng)), udil::InvalidArgument);
  Discriminator<3> d({.hidden = {8}}, rng);
  EXPECT_EQ(d.input_dim(), 6);
  const Matrix<float> e = Matrix<float>::Zero(6, 4);
  EXPECT_THROW(d.update(Matrix<float>::Zero(3, 4), e, rng), udil::InvalidArgument);
  EXPECT_THROW(d.update(e, Matrix<float>::Zero(6, 5), rng),
               udil::InvalidArgument);  // GP pairs samples
  EXPECT_THROW(d.update(e, e, rng, Vector<float>::Ones(3)), udil::InvalidArgument);
  Matrix<float> x;
  EXPECT_THROW(udil::stack_transitions(Matrix<float>::Zero(3, 2), Matrix<float>::Zero(3, 1), x),
               udil::InvalidArgument);
}

}  // namespace
