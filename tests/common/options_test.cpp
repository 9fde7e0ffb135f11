// The example programs' shared command-line options (examples/common): what each accepts, what
// it rejects, and the default it shows.
#include "common/body_option.hpp"
#include "common/embedding_option.hpp"
#include "common/imitation.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using udil::EmbeddingOptions;
using udil::EmbeddingSize;

// Parses `args` (after the program name) into a fresh app that has only --embedding.
EmbeddingOptions parse_embedding(std::vector<std::string> args) {
  EmbeddingOptions options;
  CLI::App app;
  udil::examples::add_embedding_option(app, options);
  args.insert(args.begin(), "program");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return options;
}

TEST(EmbeddingOption, AcceptsElbowAllAndAPositiveCount) {
  EXPECT_EQ(parse_embedding({}).size, EmbeddingOptions{}.size);
  EXPECT_EQ(parse_embedding({"--embedding", "elbow"}).size, EmbeddingSize::elbow);
  EXPECT_EQ(parse_embedding({"--embedding", "all"}).size, EmbeddingSize::all);
  const EmbeddingOptions three = parse_embedding({"--embedding", "3"});
  EXPECT_EQ(three.size, EmbeddingSize::top_d);
  EXPECT_EQ(three.top_d, 3);
}

TEST(EmbeddingOption, RejectsAnythingElseNamingTheValue) {
  for (const std::string bad : {"0", "-2", "3x", "x", "", "1.5", "9999999999"}) {
    try {
      parse_embedding({"--embedding", bad});
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const CLI::ValidationError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(EmbeddingOption, NamesEachSizeAsItIsParsed) {
  for (const std::string name : {"elbow", "all", "1", "12"}) {
    EmbeddingOptions options;
    ASSERT_TRUE(udil::examples::set_embedding_size(options, name));
    EXPECT_EQ(udil::examples::embedding_size_name(options), name);
  }
  EmbeddingOptions unchanged;
  unchanged.size = EmbeddingSize::all;
  EXPECT_FALSE(udil::examples::set_embedding_size(unchanged, "none"));
  EXPECT_EQ(unchanged.size, EmbeddingSize::all);
}

TEST(MethodOption, OffersOnlyTheProgramsChoices) {
  using udil::examples::Method;
  Method method = udil::examples::method_names().at("udil");
  CLI::App app;
  udil::examples::add_method_option(app, method, {"udil", "udil-frozen-g"}, "what learns");
  const char* frozen_g[] = {"program", "--method", "udil-frozen-g"};
  app.parse(3, frozen_g);
  EXPECT_EQ(udil::examples::method_name(method), "udil-frozen-g");
  const char* gwil[] = {"program", "--method", "gwil"};
  EXPECT_THROW(app.parse(3, gwil), CLI::ValidationError);
}

TEST(BodyOption, TakesOneOfTheBodiesAndListsThem) {
  const std::vector<std::string> bodies{"hopper", "walker", "cheetah"};
  EXPECT_EQ(udil::examples::either_of(bodies), "hopper, walker or cheetah");
  std::string body = "hopper", every = "hopper";
  CLI::App app;
  auto* option = udil::examples::add_body_option(app, "--body", body, bodies, "body");
  EXPECT_NE(option->get_description().find("hopper, walker or cheetah"), std::string::npos);
  udil::examples::add_body_option(app, "--bodies", every, bodies, "bodies", "all");
  const char* walker_all[] = {"program", "--body", "walker", "--bodies", "all"};
  app.parse(5, walker_all);
  EXPECT_EQ(body, "walker");
  EXPECT_EQ(every, "all");
  const char* all[] = {"program", "--body", "all"};
  EXPECT_THROW(app.parse(3, all), CLI::ValidationError);
  const char* ant[] = {"program", "--bodies", "ant"};
  EXPECT_THROW(app.parse(3, ant), CLI::ValidationError);
}

// Parses `args` (after the program name) into the run options alone.
udil::examples::ImitationRun parse_run(std::vector<const char*> args) {
  udil::examples::ImitationRun run;
  CLI::App app;
  udil::examples::add_run_options(app, run);
  args.insert(args.begin(), "program");
  app.parse(static_cast<int>(args.size()), args.data());
  return run;
}

TEST(RunOptions, PolicyLearnerSettingsKeepTheLearnersDefaultsUnlessGiven) {
  const udil::Td3Config dac = udil::dac_td3_config();
  const udil::Td3Config td3 = udil::examples::imitation_td3_config(parse_run({"--hidden", "32"}));
  EXPECT_EQ(td3.actor_hidden, (std::vector<Eigen::Index>{32, 32}));
  EXPECT_EQ(td3.actor_lr_halving_period, dac.actor_lr_halving_period);
  EXPECT_EQ(td3.exploration_noise, dac.exploration_noise);
  EXPECT_EQ(td3.batch_size, dac.batch_size);
  EXPECT_EQ(td3.discount, dac.discount);
  EXPECT_EQ(td3.random_steps, dac.random_steps);
  EXPECT_EQ(udil::examples::imitation_sac_config(parse_run({})).batch_size, 256);
  EXPECT_EQ(udil::examples::imitation_sac_config(parse_run({})).random_steps,
            udil::SacConfig{}.random_steps);

  const udil::examples::ImitationRun set =
      parse_run({"--actor-lr-halving", "0", "--exploration-noise", "0.3", "--batch", "64",
                 "--discount", "0.95", "--random-steps", "10000"});
  const udil::Td3Config changed = udil::examples::imitation_td3_config(set);
  EXPECT_EQ(changed.actor_lr_halving_period, 0U);
  EXPECT_EQ(changed.exploration_noise, 0.3);
  EXPECT_EQ(changed.batch_size, 64);
  EXPECT_EQ(changed.discount, 0.95);
  EXPECT_EQ(changed.random_steps, 10000U);
  const udil::SacConfig sac = udil::examples::imitation_sac_config(
      parse_run({"--batch", "64", "--discount", "0.95", "--random-steps", "2000"}));
  EXPECT_EQ(sac.batch_size, 64);
  EXPECT_EQ(sac.discount, 0.95);
  EXPECT_EQ(sac.random_steps, 2000U);
}

TEST(RunOptions, RejectsTd3SettingsForSacAndImpossibleValues) {
  EXPECT_THROW(udil::examples::imitation_sac_config(parse_run({"--exploration-noise", "0.2"})),
               udil::InvalidArgument);
  EXPECT_THROW(udil::examples::imitation_sac_config(parse_run({"--actor-lr-halving", "0"})),
               udil::InvalidArgument);
  EXPECT_THROW(parse_run({"--discount", "1.5"}), CLI::ValidationError);
  EXPECT_THROW(parse_run({"--batch", "0"}), CLI::ValidationError);
  EXPECT_THROW(parse_run({"--random-steps", "0"}), CLI::ValidationError);
  EXPECT_THROW(parse_run({"--exploration-noise", "-0.1"}), CLI::ValidationError);
}

TEST(RunOptions, CandidatesHaveDistinctSeedsAndFilesAndStepsThatFitTheRun) {
  using udil::examples::candidate_seed;
  using udil::examples::start_path;
  EXPECT_EQ(candidate_seed(7, 0), 7U);  // candidate 0 is the single run
  EXPECT_EQ(candidate_seed(7, 2), 7U + (2ULL << 32));
  EXPECT_EQ(start_path("runs/a.csv", "candidate", 1), "runs/a.candidate1.csv");
  EXPECT_EQ(start_path("runs/a.csv", "pool", 3), "runs/a.pool3.csv");
  EXPECT_EQ(start_path("a", "candidate", 2), "a.candidate2");
  EXPECT_EQ(start_path("", "pool", 1), "");

  const udil::examples::ImitationRun single = parse_run({});
  EXPECT_EQ(single.candidates, 1);
  EXPECT_NO_THROW(udil::examples::check_candidates(single));
  EXPECT_NO_THROW(udil::examples::check_candidates(
      parse_run({"--candidates", "3", "--candidate-steps", "10000", "--eval-interval", "5000"})));
  EXPECT_THROW(parse_run({"--candidates", "0"}), CLI::ValidationError);
  // D's accuracy is read at an evaluation, and a candidate cannot outrun the run.
  EXPECT_THROW(udil::examples::check_candidates(parse_run(
                   {"--candidates", "2", "--candidate-steps", "1000", "--eval-interval", "5000"})),
               udil::InvalidArgument);
  EXPECT_THROW(
      udil::examples::check_candidates(parse_run({"--candidates", "2", "--candidate-steps", "50000",
                                                  "--steps", "20000", "--eval-interval", "5000"})),
      udil::InvalidArgument);
}

TEST(RunOptions, PrunePoolNeedsThePruneAndNoCandidates) {
  udil::DacConfig pruned;
  pruned.encoder_prune_step = 20000;
  const auto pool = parse_run({"--prune-pool", "5"});
  EXPECT_EQ(pool.prune_pool, 5);
  EXPECT_EQ(parse_run({}).prune_pool, 1);
  EXPECT_NO_THROW(udil::examples::check_candidates(pool, pruned));
  EXPECT_THROW(parse_run({"--prune-pool", "0"}), CLI::ValidationError);
  try {
    udil::examples::check_candidates(pool, udil::DacConfig{});
    FAIL() << "a prune pool without a prune was accepted";
  } catch (const udil::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("needs --encoder-prune-step"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(udil::examples::check_candidates(
                   parse_run({"--prune-pool", "2", "--candidates", "2", "--candidate-steps",
                              "10000", "--eval-interval", "5000"}),
                   pruned),
               udil::InvalidArgument);
}

}  // namespace
