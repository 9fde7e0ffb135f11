#include <udil/baselines/gwil.hpp>
#include <udil/rl/dac_learner.hpp>
#include <udil/rl/detail/schedule.hpp>
#include <udil/rl/run_schedule.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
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

// The message `config.validate()` throws, or "" if it accepts `config`.
template <class Config>
std::string rejection(const Config& config) {
  try {
    config.validate();
  } catch (const udil::InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(RunSchedule, EachLearnersConfigRejectsABadScheduleUnderItsOwnName) {
  udil::DacConfig dac;
  udil::GwilConfig gwil;
  EXPECT_EQ(rejection(dac), "");
  EXPECT_EQ(rejection(gwil), "");
  dac.checkpoint_interval = gwil.checkpoint_interval = 1000;
  EXPECT_EQ(rejection(dac), "DacConfig::checkpoint_path: needed when checkpoint_interval > 0");
  EXPECT_EQ(rejection(gwil), "GwilConfig::checkpoint_path: needed when checkpoint_interval > 0");
  dac.checkpoint_path = gwil.checkpoint_path = "run.ckpt";
  dac.evaluation_episodes = 0;
  gwil.max_episode_steps = 0;
  EXPECT_EQ(rejection(dac), "DacConfig::evaluation_episodes: must be >= 1");
  EXPECT_EQ(rejection(gwil), "GwilConfig::max_episode_steps: must be >= 1");
}

}  // namespace
