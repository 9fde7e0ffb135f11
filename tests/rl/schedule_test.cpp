#include <udil/rl/detail/schedule.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

// The env-step counts at which events fire when episodes of `lengths` are run back to back.
std::vector<std::uint64_t> fired(std::uint64_t interval,
                                 const std::vector<std::uint64_t>& lengths) {
  std::vector<std::uint64_t> at;
  std::uint64_t steps = 0;
  std::uint64_t next = interval;
  for (const std::uint64_t length : lengths) {
    steps += length;
    if (udil::detail::event_due(steps, interval, next)) at.push_back(steps);
  }
  return at;
}

TEST(EventDue, FiresAtTheFirstEpisodeEndAtOrPastEachMultiple) {
  EXPECT_EQ(fired(10, {5, 5, 5, 5, 7}), (std::vector<std::uint64_t>{10, 20}));
  EXPECT_EQ(fired(10, {4, 4, 4, 4, 4, 4}), (std::vector<std::uint64_t>{12, 20}));
}

TEST(EventDue, ALongEpisodePastSeveralMultiplesFiresOnce) {
  std::uint64_t next = 10;
  EXPECT_TRUE(udil::detail::event_due(35, 10, next));
  EXPECT_EQ(next, 40U);
  EXPECT_FALSE(udil::detail::event_due(39, 10, next));
  EXPECT_TRUE(udil::detail::event_due(40, 10, next));
  EXPECT_EQ(next, 50U);
}

TEST(EventDue, IntervalZeroNeverFires) {
  std::uint64_t next = 0;
  EXPECT_FALSE(udil::detail::event_due(0, 0, next));
  EXPECT_FALSE(udil::detail::event_due(1000, 0, next));
  EXPECT_EQ(next, 0U);
}

}  // namespace
