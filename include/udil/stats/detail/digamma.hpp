#pragma once
/// @file
/// The digamma function at positive integers, the only arguments the k-NN estimators need.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace udil::detail {

inline constexpr double euler_gamma = 0.57721566490153286060651209008240243;

// psi(n) = H_{n-1} - gamma for n < 20, summed at compile time (the k-NN counts are mostly small).
inline constexpr std::array<double, 20> digamma_table = [] {
  std::array<double, 20> t{};
  double harmonic = 0.0;
  for (std::size_t n = 1; n < t.size(); ++n) {
    t[n] = harmonic - euler_gamma;
    harmonic += 1.0 / static_cast<double>(n);
  }
  return t;
}();

/// psi(n) for an integer n >= 1: -gamma + H_{n-1} (tabulated) for small n, and the asymptotic
/// series (error below 1e-15) from n = 20 on.
inline double digamma_int(std::int64_t n) noexcept {
  if (n < 20) return digamma_table[static_cast<std::size_t>(n)];
  const double x = static_cast<double>(n);
  const double inv2 = 1.0 / (x * x);
  // ln x - 1/(2x) - sum_k B_2k / (2k x^2k), Bernoulli terms up to x^-8.
  const double series =
      inv2 * (1.0 / 12.0 - inv2 * (1.0 / 120.0 - inv2 * (1.0 / 252.0 - inv2 * (1.0 / 240.0))));
  return std::log(x) - 0.5 / x - series;
}

}  // namespace udil::detail
