#include <gtest/gtest.h>

#include <cmath>
#include <udil/core/random.hpp>
#include <vector>

namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  udil::Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    EXPECT_NE(x, c());
  }
}

TEST(Rng, UniformMomentsAndRange) {
  udil::Rng rng(1);
  const int n = 200000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12.0, 0.002);
}

TEST(Rng, NormalMoments) {
  udil::Rng rng(2);
  const int n = 200000;
  double sum = 0, sum_sq = 0, sum_4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.01);
  EXPECT_NEAR(sum_4 / n, 3.0, 0.06);  // kurtosis of a normal
}

TEST(Rng, UniformIndexIsUnbiased) {
  udil::Rng rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[rng.uniform_index(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7, 400);  // about 4 standard deviations
}

TEST(Rng, StateRoundTripResumesTheStream) {
  udil::Rng rng(9);
  rng.normal();  // leaves a spare normal in the state
  const auto saved = rng.state();
  const double expected_normal = rng.normal();
  const auto expected_bits = rng();
  udil::Rng restored(0);
  restored.set_state(saved);
  EXPECT_EQ(restored.normal(), expected_normal);
  EXPECT_EQ(restored(), expected_bits);
}

}  // namespace
