#include <gtest/gtest.h>

#include <udil/baselines/gromov_wasserstein.hpp>
#include <udil/core/random.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace {

// The inputs of tests/baselines/gromov_wasserstein_reference.py (rows = points).
Eigen::MatrixXd expert_points() {
  Eigen::MatrixXd x(6, 3);
  x << 0.0, 0.0, 0.0, 0.3, 0.1, -0.2, 0.7, 0.4, -0.1, 1.2, 0.2, 0.3, 1.5, -0.3, 0.4, 1.6, -0.9, 0.2;
  return x;
}
Eigen::MatrixXd agent_points() {
  Eigen::MatrixXd y(5, 2);
  y << 0.0, 1.0, 0.4, 0.8, 0.9, 0.9, 1.1, 0.3, 0.8, -0.4;
  return y;
}

// POT 0.8.2 reference values printed by gromov_wasserstein_reference.py.
Eigen::MatrixXd pot_c2() {
  Eigen::MatrixXd c(5, 5);
  c << 0, 0.27735009811261463, 0.56159114610596861, 0.80860754006263991, 1,  //
      0.27735009811261463, 0, 0.31622776601683805, 0.5334935656738371, 0.78446454055273607,
      0.56159114610596861, 0.316227766016838, 0, 0.3922322702763682, 0.80860754006263991,
      0.80860754006263991, 0.5334935656738371, 0.3922322702763682, 0, 0.47231019793873086,  //
      1, 0.78446454055273607, 0.80860754006263991, 0.47231019793873086, 0;
  return c;
}
Eigen::MatrixXd pot_c1_first_row() {
  Eigen::MatrixXd r(1, 6);
  r << 0, 0.20262210756744514, 0.4399413450640598, 0.67853559758110749, 0.85623468156342708, 1;
  return r;
}
Eigen::MatrixXd pot_coupling_eps_5e_3() {
  Eigen::MatrixXd t(6, 5);
  t << 0.16666666666597602, 6.9068639461795561e-13, 1.4124654904129502e-28, 1.7815488601645574e-57,
      5.9466418869325653e-74,  //
      0.033333333770478431, 0.13333333289617996, 8.2740433750147841e-15, 3.4544336439905374e-43,
      8.1259415699766044e-66,  //
      4.1515904395248227e-13, 0.066666667321563941, 0.099999999344687562, 1.1495099243812246e-25,
      2.8083862533872008e-53,  //
      1.8643222247947722e-36, 2.0064529111514366e-16, 0.10000000065530416, 0.066666666011362286,
      1.5156497573138737e-23,  //
      1.3131462381194461e-63, 5.4845261593793046e-43, 8.8763153223086359e-26, 0.1333333337702029,
      0.033333332896463744,  //
      2.103257933274436e-92, 3.7086012565269795e-80, 8.3763719510884769e-66, 1.2620145766139743e-32,
      0.16666666666666669;
  return t;
}
Eigen::MatrixXd pot_coupling_eps_5e_2() {
  Eigen::MatrixXd t(6, 5);
  t << 0.13989082813506609, 0.025671376533513788, 0.0011034862472744282, 9.7007076176771865e-07,
      5.6800505466897115e-09,  //
      0.056640438697911098, 0.10202739633836337, 0.0079910914846090409, 7.7285932086677575e-06,
      1.1552574498194525e-08,  //
      0.0034521912533732363, 0.069575690641900667, 0.09336971302987862, 0.00026893482434932862,
      1.3691716479138372e-07,  //
      1.6485832921820944e-05, 0.002714593113264835, 0.096806478590525699, 0.06699252491972614,
      0.00013658421022815371,  //
      5.6115565486298411e-08, 1.0934843132014146e-05, 0.00072891134259329049, 0.13227284425252023,
      0.033653920112855652,  //
      3.0236965432987718e-10, 8.7927074631553696e-09, 3.1938863069307995e-07,
      0.00045699714841292762, 0.16620934103454593;
  return t;
}

TEST(GromovWasserstein, DistanceMatricesMatchPot) {
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(expert_points());
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(agent_points());
  EXPECT_LT((c1.row(0) - pot_c1_first_row()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((c2 - pot_c2()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(c1.maxCoeff(), 1.0);
  EXPECT_EQ(c1, c1.transpose());
  EXPECT_EQ(c1.diagonal(), Eigen::VectorXd::Zero(6));
  // Without normalisation: plain distances.
  const Eigen::MatrixXd raw = udil::intra_domain_distances(agent_points(), false);
  EXPECT_DOUBLE_EQ(raw(0, 1), std::hypot(0.4, 0.2));
  // All points equal: zeros, not NaN.
  EXPECT_EQ(udil::intra_domain_distances(Eigen::MatrixXd::Ones(3, 2)), Eigen::MatrixXd::Zero(3, 3));
}

TEST(GromovWasserstein, CouplingLossAndRewardsMatchPot) {
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(expert_points());
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(agent_points());
  struct Case {
    double epsilon;
    Eigen::MatrixXd coupling;
    double loss;
    std::vector<double> rewards;
  };
  const std::vector<Case> cases = {
      {5e-3,
       pot_coupling_eps_5e_3(),
       0.028183729510130106,
       {-0.0025696892883991062, -0.0052476627794589151, -0.0082304788504225374,
        -0.0069223215874447113, -0.0052135770044048346}},
      {5e-2,
       pot_coupling_eps_5e_2(),
       0.034300412445300119,
       {-0.0041475898739479315, -0.0072743734874729377, -0.0097735401016515403,
        -0.0075673268252325282, -0.0055375821569951878}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.epsilon);
    const udil::GromovWassersteinResult r =
        udil::entropic_gromov_wasserstein(c1, c2, {.epsilon = c.epsilon});
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.iterations, 100);
    EXPECT_LT((r.coupling - c.coupling).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_NEAR(r.loss, c.loss, 1e-9);
    EXPECT_NEAR(udil::gromov_wasserstein_loss(c1, c2, r.coupling), r.loss, 1e-15);
    const Eigen::VectorXd rewards = udil::gwil_rewards(c1, c2, r.coupling);
    ASSERT_EQ(rewards.size(), 5);
    for (Eigen::Index j = 0; j < 5; ++j)
      EXPECT_NEAR(rewards(j), c.rewards[static_cast<std::size_t>(j)], 1e-9);
    EXPECT_NEAR(rewards.sum(), -r.loss, 1e-15);
  }
}

TEST(GromovWasserstein, TensorProductMatchesPotAndTheDefinition) {
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(expert_points());
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(agent_points());
  Eigen::MatrixXd t(6, 5);
  for (Eigen::Index i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < 5; ++j) t(i, j) = static_cast<double>(5 * i + j + 1);
  t /= t.sum();
  const Eigen::MatrixXd tensor = udil::gromov_wasserstein_tensor(c1, c2, t);
  EXPECT_NEAR(tensor(0, 0), 0.24421173473319302, 1e-15);
  EXPECT_NEAR(tensor(3, 2), 0.12967446107985259, 1e-15);
  EXPECT_NEAR(tensor(5, 4), 0.28198213484066592, 1e-15);
  EXPECT_NEAR(udil::gromov_wasserstein_loss(c1, c2, t), 0.19485871660303342, 1e-15);
  // The four-index definition, summed directly.
  for (Eigen::Index i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < 5; ++j) {
      double s = 0.0;
      for (Eigen::Index k = 0; k < 6; ++k)
        for (Eigen::Index l = 0; l < 5; ++l) s += std::pow(c1(i, k) - c2(j, l), 2) * t(k, l);
      EXPECT_NEAR(tensor(i, j), s, 1e-14);
    }
}

// A generic trajectory of 12 points in R^4.
Eigen::MatrixXd random_points(std::uint64_t seed, Eigen::Index n, Eigen::Index d) {
  udil::Rng rng(seed);
  Eigen::MatrixXd x(n, d);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < d; ++k) x(i, k) = rng.uniform(-1.0, 1.0);
  return x;
}

TEST(GromovWasserstein, MarginalsAreUniform) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    const Eigen::MatrixXd c1 = udil::intra_domain_distances(random_points(seed, 30, 3));
    const Eigen::MatrixXd c2 = udil::intra_domain_distances(random_points(seed + 10, 17, 5));
    const auto r = udil::entropic_gromov_wasserstein(c1, c2);
    EXPECT_TRUE(r.coupling.allFinite());
    EXPECT_GE(r.coupling.minCoeff(), 0.0);
    EXPECT_LT((r.coupling.rowwise().sum().array() - 1.0 / 30).abs().maxCoeff(), 1e-9);
    // Rows are exact after Sinkhorn's last row scaling; columns to its tolerance, or to what its
    // 1000 iterations reached at this epsilon.
    EXPECT_LT((r.coupling.colwise().sum().array() - 1.0 / 17).matrix().norm(), 1e-6);
    const Eigen::VectorXd rewards = udil::gwil_rewards(c1, c2, r.coupling);
    EXPECT_TRUE(rewards.allFinite());
    EXPECT_LE(rewards.maxCoeff(), 0.0);
  }
}

TEST(GromovWasserstein, IsometricCopyGivesZeroLossAndAPermutation) {
  // A trajectory-like curve whose steps grow, so no two points have the same distance profile
  // (for random points in a cube the entropic iteration can settle between two near-twins).
  const Eigen::Index n = 12;
  Eigen::MatrixXd x(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = 0.15 * static_cast<double>(i) + 0.02 * static_cast<double>(i * i);
    x.row(i) << std::cos(2 * t), std::sin(2 * t), 0.5 * t;
  }
  // Rotate, translate, permute the points and embed them in R^4 with the coordinates permuted.
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  udil::Rng rng(3);
  for (std::size_t i = order.size() - 1; i > 0; --i)
    std::swap(order[i], order[rng.uniform_index(i + 1)]);
  Eigen::MatrixXd y = Eigen::MatrixXd::Constant(n, 4, 0.3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d moved = rotation * x.row(order[static_cast<std::size_t>(i)]).transpose() +
                                  Eigen::Vector3d(5, -2, 1);
    y(i, 2) = moved(0);
    y(i, 0) = moved(1);
    y(i, 3) = moved(2);
  }
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(x);
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(y);
  // At the default epsilon the entropic blur keeps about 5% of the two closest points' mass on
  // each other (POT: loss 1.476e-4, smallest row maximum 0.947 / n); at 1e-3 it is a permutation.
  const auto blurred = udil::entropic_gromov_wasserstein(c1, c2);
  EXPECT_TRUE(blurred.converged);
  // Sinkhorn stops at its 1000-iteration cap here (in POT too), so the two agree to 1e-4 relative.
  EXPECT_NEAR(blurred.loss, 0.00014760048187452959, 1.5e-8);
  const auto r = udil::entropic_gromov_wasserstein(c1, c2, {.epsilon = 1e-3});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.loss, 1e-7);  // POT: 4.4e-10, with Sinkhorn at its iteration cap
  // Agent point j is the copy of expert point order[j]: nearly all of column j's mass is there.
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::Index best = 0;
    r.coupling.col(j).maxCoeff(&best);
    EXPECT_EQ(best, order[static_cast<std::size_t>(j)]) << "column " << j;
    EXPECT_GT(r.coupling(best, j), 0.9999 / static_cast<double>(n));
    blurred.coupling.col(j).maxCoeff(&best);
    EXPECT_EQ(best, order[static_cast<std::size_t>(j)]) << "column " << j;
  }
  // A distorted copy is farther than the isometric one.
  Eigen::MatrixXd z = y;
  z.col(0) *= 3.0;
  const auto distorted =
      udil::entropic_gromov_wasserstein(c1, udil::intra_domain_distances(z), {.epsilon = 1e-3});
  EXPECT_GT(distorted.loss, 100 * r.loss);
}

TEST(GromovWasserstein, SmallEpsilonDoesNotUnderflow) {
  // Costs / epsilon reach about 1e3 here: exp(-cost / epsilon) alone would underflow to 0.
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(random_points(11, 40, 2));
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(random_points(12, 25, 6));
  const auto r =
      udil::entropic_gromov_wasserstein(c1, c2, {.epsilon = 5e-4, .max_iterations = 200});
  EXPECT_TRUE(r.coupling.allFinite());
  EXPECT_TRUE(std::isfinite(r.loss));
  EXPECT_LT((r.coupling.rowwise().sum().array() - 1.0 / 40).abs().maxCoeff(), 1e-9);
  EXPECT_LT((r.coupling.colwise().sum().array() - 1.0 / 25).abs().maxCoeff(), 1e-6);
}

TEST(GromovWasserstein, IsDeterministic) {
  const Eigen::MatrixXd c1 = udil::intra_domain_distances(random_points(21, 20, 3));
  const Eigen::MatrixXd c2 = udil::intra_domain_distances(random_points(22, 15, 2));
  const auto a = udil::entropic_gromov_wasserstein(c1, c2);
  const auto b = udil::entropic_gromov_wasserstein(c1, c2);
  EXPECT_EQ(a.coupling, b.coupling);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(GromovWasserstein, RejectsBadInput) {
  using udil::InvalidArgument;
  const Eigen::MatrixXd c = udil::intra_domain_distances(random_points(1, 4, 2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(udil::intra_domain_distances(Eigen::MatrixXd(0, 3)), InvalidArgument);
  Eigen::MatrixXd bad_points = random_points(1, 4, 2);
  bad_points(2, 1) = nan;
  EXPECT_THROW(udil::intra_domain_distances(bad_points), InvalidArgument);
  EXPECT_THROW(udil::entropic_gromov_wasserstein(Eigen::MatrixXd(0, 0), c), InvalidArgument);
  EXPECT_THROW(udil::entropic_gromov_wasserstein(c, Eigen::MatrixXd::Zero(3, 2)), InvalidArgument);
  Eigen::MatrixXd bad = c;
  bad(1, 2) = nan;
  EXPECT_THROW(udil::entropic_gromov_wasserstein(bad, c), InvalidArgument);
  EXPECT_THROW(udil::entropic_gromov_wasserstein(c, c, {.epsilon = 0.0}), InvalidArgument);
  EXPECT_THROW(udil::entropic_gromov_wasserstein(c, c, {.epsilon = -1e-3}), InvalidArgument);
  EXPECT_THROW(udil::entropic_gromov_wasserstein(c, c, {.max_iterations = 0}), InvalidArgument);
  const Eigen::MatrixXd t = Eigen::MatrixXd::Constant(4, 4, 1.0 / 16);
  EXPECT_THROW(udil::gwil_rewards(c, c, Eigen::MatrixXd::Constant(4, 3, 0.1)), InvalidArgument);
  Eigen::MatrixXd bad_t = t;
  bad_t(0, 0) = nan;
  EXPECT_THROW(udil::gromov_wasserstein_loss(c, c, bad_t), InvalidArgument);
  try {
    udil::entropic_gromov_wasserstein(c, Eigen::MatrixXd::Zero(3, 2));
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("C2 must be square"), std::string::npos) << e.what();
  }
}

}  // namespace
