// MIEstimator: the public reference values (exact and statistical), invariances, agreement of the
// k-d tree paths with a brute-force evaluation of the same formulas, and input errors.
#include <udil/stats/mi_estimator.hpp>

#include <gtest/gtest.h>

#include <udil/core/random.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace {

using udil::MIEstimator;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  return Eigen::Map<const Eigen::VectorXd>(v.begin(), static_cast<Eigen::Index>(v.size()));
}
Eigen::VectorXi ivec(std::initializer_list<int> v) {
  return Eigen::Map<const Eigen::VectorXi>(v.begin(), static_cast<Eigen::Index>(v.size()));
}

const Eigen::VectorXd ruler10 = vec({0, 1, 6, 10, 23, 26, 34, 41, 53, 55});
const Eigen::VectorXd ruler12 = vec({0, 2, 6, 24, 29, 40, 43, 55, 68, 75, 76, 85});

TEST(MIEstimatorReference, GolombRulerTenExact) {
  const Eigen::VectorXi halves = ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1});
  EXPECT_NEAR(MIEstimator<double>(3).estimate(ruler10, halves), 0.5246825396825394, 1e-12);
  EXPECT_NEAR(MIEstimator<double>(1).estimate(ruler10, halves), 0.49563492063492076, 1e-12);
  EXPECT_NEAR(MIEstimator<double>(3).estimate(ruler10, ivec({0, 1, 0, 1, 0, 1, 0, 1, 0, 1})), 0.0,
              1e-15);
  EXPECT_NEAR(MIEstimator<double>(3).estimate(ruler10, ivec({0, 0, 0, 1, 1, 1, 1, 2, 2, 2})),
              0.9056349206349207, 1e-12);
}

TEST(MIEstimatorReference, GolombRulerTwelveExact) {
  EXPECT_NEAR(MIEstimator<double>(2).estimate(ruler12, ivec({0, 0, 1, 0, 1, 1, 2, 1, 2, 2, 3, 2})),
              0.4986652236652245, 1e-12);
  EXPECT_NEAR(MIEstimator<double>(3).estimate(ruler12, ivec({0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2})),
              0.9795995670995674, 1e-12);
  EXPECT_NEAR(MIEstimator<double>(3).estimate(ruler12, ivec({0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1})),
              0.5504329004329005, 1e-12);
}

TEST(MIEstimatorReference, FloatAgreesOnExactCases) {
  const Eigen::VectorXf x = ruler10.cast<float>();
  EXPECT_NEAR(MIEstimator<float>(3).estimate(x, ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1})),
              0.5246825396825394, 1e-6);
  EXPECT_NEAR(MIEstimator<float>(3).estimate(x, ivec({0, 0, 0, 1, 1, 1, 1, 2, 2, 2})),
              0.9056349206349207, 1e-6);
}

// The unclipped alternating case is -0.121...; the clip must hold at 0 also with more columns
// (a 2-column copy has the same max-norm distances up to the unit-variance scaling).
TEST(MIEstimatorReference, NegativeEstimateIsClipped) {
  Eigen::MatrixXd two(10, 2);
  two.col(0) = ruler10;
  two.col(1) = ruler10;
  EXPECT_EQ(MIEstimator<double>(3).estimate(two, ivec({0, 1, 0, 1, 0, 1, 0, 1, 0, 1})), 0.0);
}

// The scikit-learn test case: Y ~ Bernoulli, c | y=0 ~ U(-1, 1), c | y=1 ~ U(0, 2).
struct Mixed {
  Eigen::VectorXd c;
  Eigen::VectorXi y;
};
Mixed mixed_sample(double p, Eigen::Index n, std::uint64_t seed) {
  udil::Rng rng(seed);
  Mixed s{Eigen::VectorXd(n), Eigen::VectorXi(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    s.y[i] = rng.uniform() > p ? 1 : 0;
    s.c[i] = s.y[i] == 0 ? rng.uniform(-1.0, 1.0) : rng.uniform(0.0, 2.0);
  }
  return s;
}

TEST(MIEstimatorReference, MixedDistributionWithinTenPercent) {
  for (const double p : {0.3, 0.5, 0.7}) {
    const double truth =
        -0.5 * ((1 - p) * std::log(0.5 * (1 - p)) + p * std::log(0.5 * p) + std::log(0.5)) -
        std::log(2.0);
    EXPECT_NEAR(truth, p == 0.5 ? 0.3465735902799726 : 0.3054321510274468, 1e-15);
    for (const int k : {3, 5, 7}) {
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const Mixed s = mixed_sample(p, 1000, seed);
        const double mi = MIEstimator<double>(k).estimate(s.c, s.y);
        EXPECT_NEAR(mi, truth, 0.1 * truth) << "p=" << p << " k=" << k << " seed=" << seed;
      }
    }
  }
}

// One sample of n = 1000 has a standard error near 10% of this small MI, so the check is on the
// mean of eight independent samples (its error is mostly the estimator's bias).
TEST(MIEstimatorReference, KsgBivariateNormalWithinTenPercent) {
  const double truth = 0.1438410362258904;
  const double rho = 0.5;
  EXPECT_NEAR(-0.5 * std::log(1 - rho * rho), truth, 1e-15);
  for (const int k : {3, 5, 7}) {
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      udil::Rng rng(seed);
      Eigen::VectorXd x(1000), y(1000);
      for (Eigen::Index i = 0; i < 1000; ++i) {
        const double z1 = rng.normal(), z2 = rng.normal();
        x[i] = z1;
        y[i] = 10.0 * (rho * z1 + std::sqrt(1 - rho * rho) * z2);
      }
      const double mi = MIEstimator<double>(k).estimate_continuous(x, y);
      EXPECT_NEAR(mi, truth, 0.2 * truth) << "k=" << k << " seed=" << seed;
      sum += mi;
    }
    EXPECT_NEAR(sum / 8.0, truth, 0.1 * truth) << "k=" << k;
  }
}

TEST(MIEstimatorInvariance, SamplePermutation) {
  const Mixed s = mixed_sample(0.4, 500, 7);
  udil::Rng rng(11);
  std::vector<Eigen::Index> perm(500);
  for (Eigen::Index i = 0; i < 500; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (Eigen::Index i = 499; i > 0; --i)
    std::swap(perm[static_cast<std::size_t>(i)],
              perm[rng.uniform_index(static_cast<std::uint64_t>(i + 1))]);
  Eigen::MatrixXd x2(500, 2);
  x2.col(0) = s.c;
  for (Eigen::Index i = 0; i < 500; ++i) x2(i, 1) = rng.normal();
  Eigen::VectorXd c_p(500);
  Eigen::MatrixXd x2_p(500, 2);
  Eigen::VectorXi y_p(500);
  for (Eigen::Index i = 0; i < 500; ++i) {
    c_p[i] = s.c[perm[static_cast<std::size_t>(i)]];
    x2_p.row(i) = x2.row(perm[static_cast<std::size_t>(i)]);
    y_p[i] = s.y[perm[static_cast<std::size_t>(i)]];
  }
  const MIEstimator<double> est(3);
  const double a = est.estimate(s.c, s.y);
  EXPECT_GT(a, 0.1);
  EXPECT_NEAR(est.estimate(c_p, y_p), a, 1e-12);
  EXPECT_NEAR(est.estimate(x2_p, y_p), est.estimate(x2, s.y), 1e-12);
}

TEST(MIEstimatorInvariance, ScalingOneDimension) {
  const Mixed s = mixed_sample(0.5, 400, 5);
  const MIEstimator<double> est(3);
  const double a = est.estimate(s.c, s.y);
  for (const double scale : {1e-3, 7.5, 1e4}) {
    const Eigen::VectorXd scaled = scale * s.c;
    EXPECT_NEAR(est.estimate(scaled, s.y), a, 1e-12) << scale;
  }
  // With several columns, each is scaled to unit variance, so per-column scales do not matter.
  Eigen::MatrixXd x2(400, 2), x2s(400, 2);
  udil::Rng rng(3);
  for (Eigen::Index i = 0; i < 400; ++i) x2(i, 1) = rng.normal();
  x2.col(0) = s.c;
  x2s.col(0) = 1e3 * s.c;
  x2s.col(1) = 0.01 * x2.col(1);
  EXPECT_NEAR(est.estimate(x2s, s.y), est.estimate(x2, s.y), 1e-9);
}

TEST(MIEstimatorInvariance, FarAwayUniqueLabelSampleChangesNothing) {
  const Mixed s = mixed_sample(0.3, 300, 9);
  const MIEstimator<double> est(3);
  Eigen::VectorXd c(301);
  Eigen::VectorXi y(301);
  c << s.c, 1e6;
  y << s.y, 5;
  EXPECT_EQ(est.estimate(c, y), est.estimate(s.c, s.y));
  EXPECT_EQ(est.estimate(ruler10, ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1})),
            est.estimate(vec({0, 1, 6, 10, 23, 26, 34, 41, 53, 55, 1000}),
                         ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2})));
}

// The same formulas evaluated by brute force in O(N^2), max-norm, after unit-variance scaling.
double brute_ross(Eigen::MatrixXd x, const Eigen::VectorXi& y, int k) {
  const Eigen::Index n = x.rows();
  if (x.cols() > 1)
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      const double mean = x.col(c).mean();
      x.col(c) /= std::sqrt((x.col(c).array() - mean).square().mean());
    }
  const auto dist = [&](Eigen::Index a, Eigen::Index b) {
    return (x.row(a) - x.row(b)).cwiseAbs().maxCoeff();
  };
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<double> same;
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i && y[j] == y[i]) same.push_back(dist(i, j));
    std::sort(same.begin(), same.end());
    const int ki = std::min<int>(k, static_cast<int>(same.size()));
    const double d = same[static_cast<std::size_t>(ki - 1)];
    Eigen::Index m = 1;
    for (Eigen::Index j = 0; j < n; ++j) m += (j != i && dist(i, j) < d) ? 1 : 0;
    sum += udil::detail::digamma_int(ki) -
           udil::detail::digamma_int(static_cast<Eigen::Index>(same.size()) + 1) -
           udil::detail::digamma_int(m);
  }
  return std::max(0.0, udil::detail::digamma_int(n) + sum / static_cast<double>(n));
}

TEST(MIEstimatorTree, MatchesBruteForceInTwoAndThreeDimensions) {
  udil::Rng rng(21);
  for (const Eigen::Index dim : {2, 3}) {
    const Eigen::Index n = 600;
    Eigen::MatrixXd x(n, dim);
    Eigen::VectorXi y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      y[i] = static_cast<int>(rng.uniform_index(3));
      for (Eigen::Index d = 0; d < dim; ++d) x(i, d) = rng.normal(0.4 * y[i] * (d + 1), 1.0);
    }
    // A few exact duplicates: ties must be handled as the strict-less rule says.
    x.row(5) = x.row(6);
    x.row(7) = x.row(8);
    for (const int k : {1, 3, 8}) {
      const double tree = MIEstimator<double>(k).estimate(x, y);
      EXPECT_GT(tree, 0.01);
      EXPECT_NEAR(tree, brute_ross(x, y, k), 1e-12) << "dim=" << dim << " k=" << k;
    }
  }
}

TEST(MIEstimatorTree, OneDimensionMatchesBruteForceWithTies) {
  udil::Rng rng(4);
  Eigen::VectorXd x(400);
  Eigen::VectorXi y(400);
  for (Eigen::Index i = 0; i < 400; ++i) {
    y[i] = static_cast<int>(rng.uniform_index(2));
    x[i] = std::round(4.0 * rng.normal(y[i], 1.0));  // heavy ties
  }
  for (const int k : {1, 3, 5})
    EXPECT_NEAR(MIEstimator<double>(k).estimate(x, y), brute_ross(x, y, k), 1e-12);
}

double brute_ksg(Eigen::MatrixXd x, Eigen::MatrixXd y, int k) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd joint(n, x.cols() + y.cols());
  joint << x, y;
  for (Eigen::Index c = 0; c < joint.cols(); ++c) {
    const double mean = joint.col(c).mean();
    joint.col(c) /= std::sqrt((joint.col(c).array() - mean).square().mean());
  }
  const Eigen::Index dx = x.cols();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<double> d;
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) d.push_back((joint.row(i) - joint.row(j)).cwiseAbs().maxCoeff());
    std::sort(d.begin(), d.end());
    const double eps = d[static_cast<std::size_t>(k - 1)];
    Eigen::Index nx = 0, ny = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      nx += (joint.row(i).head(dx) - joint.row(j).head(dx)).cwiseAbs().maxCoeff() < eps;
      ny += (joint.row(i).tail(joint.cols() - dx) - joint.row(j).tail(joint.cols() - dx))
                .cwiseAbs()
                .maxCoeff() < eps;
    }
    sum += udil::detail::digamma_int(nx + 1) + udil::detail::digamma_int(ny + 1);
  }
  return std::max(0.0, udil::detail::digamma_int(n) + udil::detail::digamma_int(k) -
                           sum / static_cast<double>(n));
}

TEST(MIEstimatorKsg, MatchesBruteForce) {
  udil::Rng rng(8);
  const Eigen::Index n = 500;
  Eigen::MatrixXd x(n, 2), y1(n, 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i, 0) = rng.normal();
    x(i, 1) = rng.normal();
    y1(i, 0) = x(i, 0) + 0.5 * x(i, 1) + rng.normal();
  }
  for (const int k : {1, 3, 6}) {
    EXPECT_NEAR(MIEstimator<double>(k).estimate_continuous(x.col(0), y1),
                brute_ksg(x.col(0), y1, k), 1e-12);
    const double multi = MIEstimator<double>(k).estimate_continuous(x, y1);
    EXPECT_GT(multi, 0.2);
    EXPECT_NEAR(multi, brute_ksg(x, y1, k), 1e-12);
  }
}

TEST(MIEstimatorColumns, EachColumnOnItsOwnAnyThreadCount) {
  udil::Rng rng(13);
  const Eigen::Index n = 800, cols = 7;
  Eigen::MatrixXd x(n, cols);
  Eigen::VectorXi y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    y[i] = static_cast<int>(rng.uniform_index(2));
    for (Eigen::Index c = 0; c < cols; ++c)
      x(i, c) = rng.normal(0.2 * static_cast<double>(c) * y[i], 1.0);
  }
  const Eigen::VectorXd one = MIEstimator<double>(3, 1).estimate_columns(x, y);
  ASSERT_EQ(one.size(), cols);
  for (Eigen::Index c = 0; c < cols; ++c)
    EXPECT_EQ(one[c], MIEstimator<double>(3).estimate(x.col(c), y));
  EXPECT_LT(one[0], 0.02);  // independent of the label
  EXPECT_GT(one[6], 0.1);
  for (const int threads : {2, 3, 16})
    EXPECT_EQ(MIEstimator<double>(3, threads).estimate_columns(x, y), one);
  const Eigen::VectorXf f = MIEstimator<float>(3, 2).estimate_columns(x.cast<float>(), y);
  EXPECT_LT((f.cast<double>() - one).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(MIEstimatorErrors, BadInputThrowsWithAMessage) {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([] { (void)MIEstimator<double>(0); }).find("k must be >= 1"),
            std::string::npos);
  EXPECT_NE(message([] {
              MIEstimator<double>(3).estimate(ruler10, ivec({0, 1}));
            }).find("10 rows"),
            std::string::npos);
  Eigen::VectorXd nan = ruler10;
  nan[4] = std::nan("");
  EXPECT_NE(message([&] {
              MIEstimator<double>(3).estimate(nan, ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}));
            }).find("x(4, 0) is not finite"),
            std::string::npos);
  Eigen::VectorXd inf = ruler10;
  inf[2] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message([&] {
              MIEstimator<double>(3).estimate_columns(inf, ivec({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}));
            }).find("not finite"),
            std::string::npos);
  EXPECT_NE(message([] {
              MIEstimator<double>(3).estimate(ruler10, ivec({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
            }).find("no class has two or more samples"),
            std::string::npos);
  EXPECT_NE(
      message([] { MIEstimator<double>(3).estimate_continuous(ruler10, ruler12); }).find("rows"),
      std::string::npos);
  EXPECT_NE(message([] {
              MIEstimator<double>(12).estimate_continuous(ruler10, ruler10);
            }).find("too few"),
            std::string::npos);
}

}  // namespace
