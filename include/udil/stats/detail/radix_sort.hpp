#pragma once
/// @file
/// LSD radix sort of floating-point values with a small payload, O(N): the 1-D MI estimator's
/// one sort per column, which otherwise dominates its run time.

#include <array>
#include <bit>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace udil::detail {

/// The unsigned integer whose order is the order of the (non-NaN) floating-point value.
template <class Scalar>
auto ordered_bits(Scalar v) noexcept {
  using U = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  const U bits = std::bit_cast<U>(v);
  constexpr U sign = U{1} << (8 * sizeof(U) - 1);
  return (bits & sign) ? static_cast<U>(~bits) : static_cast<U>(bits | sign);
}

/// Sorts `items` (each with a `Scalar v` member) by v ascending, stably. `scratch` is reused.
template <class Item>
void radix_sort_by_value(std::vector<Item>& items, std::vector<Item>& scratch) {
  using Scalar = decltype(Item::v);
  using U = decltype(ordered_bits(Scalar{}));
  constexpr int digit_bits = 11;
  constexpr int passes = (8 * static_cast<int>(sizeof(U)) + digit_bits - 1) / digit_bits;
  constexpr std::size_t buckets = std::size_t{1} << digit_bits;
  std::vector<std::array<std::size_t, buckets>> count(passes);
  for (auto& c : count) c.fill(0);
  for (const Item& it : items) {
    const U key = ordered_bits(it.v);
    for (int p = 0; p < passes; ++p)
      ++count[static_cast<std::size_t>(p)][(key >> (p * digit_bits)) & (buckets - 1)];
  }
  scratch.resize(items.size());
  for (int p = 0; p < passes; ++p) {
    auto& c = count[static_cast<std::size_t>(p)];
    bool trivial = false;  // every key has the same digit: the pass would change nothing
    for (std::size_t b = 0; b < buckets; ++b) trivial |= c[b] == items.size();
    if (trivial) continue;
    std::size_t offset = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
      const std::size_t n = c[b];
      c[b] = offset;
      offset += n;
    }
    for (const Item& it : items)
      scratch[c[(ordered_bits(it.v) >> (p * digit_bits)) & (buckets - 1)]++] = it;
    items.swap(scratch);
  }
}

}  // namespace udil::detail
