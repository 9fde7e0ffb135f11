#include <udil/baselines/gwil.hpp>
#include <udil/rl/dac_learner.hpp>
#include <udil/rl/detail/episode_loop.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>
#include <udil/rl/td3.hpp>

#include <gtest/gtest.h>

#include <toy/imitation_setup.hpp>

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
  dac.evaluation_episodes = 0;
  gwil.max_episode_steps = 0;
  EXPECT_EQ(rejection(dac), "DacConfig::evaluation_episodes: must be >= 1");
  EXPECT_EQ(rejection(gwil), "GwilConfig::max_episode_steps: must be >= 1");
}

// Every hook of an observer, as "<event> <env steps>" in the order of the calls.
struct EventLog {
  std::vector<std::string> events;
  udil::RunObserver observer() {
    const auto record = [this](const char* what) {
      return [this, what](std::uint64_t t) { events.push_back(what + std::to_string(t)); };
    };
    return {.on_episode = [this](std::uint64_t t,
                                 double) { events.push_back("episode " + std::to_string(t)); },
            .on_evaluation = record("evaluation "),
            .on_checkpoint = record("checkpoint ")};
  }
};

TEST(RunObserver, ALearnerReportsTheEpisodeThenItsEvaluationThenTheCheckpointTime) {
  auto c = udil::toy::small_dac_config();
  c.td3.random_steps = 30;
  c.evaluation_interval = 40;
  c.evaluation_episodes = 1;
  c.checkpoint_interval = 60;
  udil::DacLearner<udil::toy::PointMass> learner(udil::toy::PointMass{},
                                                 udil::toy::expert_trajectories(2), c, 0);
  EventLog log;
  udil::RunObserver observer = log.observer();
  std::vector<std::uint64_t> curve_at_evaluation;
  const auto on_evaluation = observer.on_evaluation;
  observer.on_evaluation = [&](std::uint64_t t) {
    curve_at_evaluation.push_back(learner.learning_curve().back().env_steps);
    on_evaluation(t);
  };
  learner.train(90, observer);  // 15-step episodes
  EXPECT_EQ(log.events, (std::vector<std::string>{"episode 15", "episode 30", "episode 45",
                                                  "evaluation 45", "episode 60", "checkpoint 60",
                                                  "episode 75", "episode 90", "evaluation 90"}));
  EXPECT_EQ(curve_at_evaluation, (std::vector<std::uint64_t>{45, 90}));
}

TEST(RunObserver, RunAgentEvaluatesAtExactMultiplesAndEndsEpisodesAtTheGuard) {
  udil::Td3Config config;
  config.actor_hidden = config.critic_hidden = {8, 8};
  config.random_steps = 20;
  config.batch_size = 8;
  udil::Rng rng(0);
  udil::toy::PointMass env;
  udil::Td3<float> agent(env.observation_dim(), env.action_dim(), config, rng);
  udil::ReplayBuffer<float> buffer(env.observation_dim(), env.action_dim(), 100);
  EventLog log;
  const udil::RunSchedule schedule{
      .max_episode_steps = 10, .evaluation_interval = 25, .checkpoint_interval = 25};
  EXPECT_EQ(udil::run_agent(env, agent, buffer, 50, rng, schedule, log.observer()), 50U);
  // No checkpoint time at the run's end: a resumed run would start finished.
  EXPECT_EQ(log.events, (std::vector<std::string>{"episode 10", "episode 20", "evaluation 25",
                                                  "episode 30", "checkpoint 30", "episode 40",
                                                  "evaluation 50", "episode 50"}));
}

}  // namespace
