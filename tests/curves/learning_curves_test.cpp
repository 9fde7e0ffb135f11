#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>

#include "curves/learning_curves.hpp"

namespace {

using udil::examples::aggregate_runs;
using udil::examples::AggregateCurve;
using udil::examples::markdown_final_table;
using udil::examples::NamedCurve;
using udil::examples::parse_run_csv;
using udil::examples::RunCurve;

RunCurve parse(const std::string& text) {
  std::istringstream in(text);
  return parse_run_csv(in, "run.csv");
}

// The message of the FileError that parsing `text` throws (fails the test if none is thrown).
std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const udil::FileError& e) {
    EXPECT_EQ(e.path(), "run.csv");
    return e.what();
  }
  ADD_FAILURE() << "no FileError for:\n" << text;
  return {};
}

RunCurve run(const std::string& source, std::vector<std::uint64_t> steps,
             std::vector<double> scores) {
  RunCurve r{source, {}};
  for (std::size_t i = 0; i < steps.size(); ++i) r.points.push_back({steps[i], scores[i], 0.0});
  return r;
}

TEST(RunCsv, ReadsTheProgramsFormat) {
  // As udil-sweep-imitate writes it, plus CRLF line ends, spaces and a blank line.
  const RunCurve r = parse(
      "env_steps,score_mean,score_standard_error\r\n"
      "500,0.250000,0.050000\r\n"
      "\n"
      " 1000 , 1e-1 ,0\n");
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.source, "run.csv");
  EXPECT_EQ(r.points[0].env_steps, 500u);
  EXPECT_DOUBLE_EQ(r.points[0].value, 0.25);
  EXPECT_DOUBLE_EQ(r.points[0].standard_error, 0.05);
  EXPECT_EQ(r.points[1].env_steps, 1000u);
  EXPECT_DOUBLE_EQ(r.points[1].value, 0.1);
  EXPECT_DOUBLE_EQ(r.points[1].standard_error, 0.0);
}

TEST(RunCsv, ErrorsNameTheLineAndColumn) {
  const std::string header = "env_steps,score_mean,score_standard_error\n";
  EXPECT_EQ(parse_error(""), "run.csv: empty: no header");
  EXPECT_EQ(parse_error(header), "run.csv: no evaluation rows after the header");
  EXPECT_EQ(parse_error("500,0.1,0.0\n"),
            "run.csv: line 1, the header must name the columns env_steps and score_mean, got "
            "'500,0.1,0.0'");
  EXPECT_EQ(parse_error("env_steps,score_mean,env_steps\n"),
            "run.csv: line 1, the header names column 'env_steps' twice");
  EXPECT_EQ(parse_error(header + "500,0.1\n"),
            "run.csv: line 2, expected 3 comma-separated fields as in the header, got 2");
  EXPECT_EQ(parse_error(header + "500,0.1,0,7\n"),
            "run.csv: line 2, expected 3 comma-separated fields as in the header, got 4");
  EXPECT_EQ(parse_error(header + "500,0.1,0\n1000,abc,0\n"),
            "run.csv: line 3, column 2 (score_mean): 'abc' is not a number");
  EXPECT_EQ(parse_error(header + "500,0.1,0\n\n1000,0.2x,0\n"),
            "run.csv: line 4, column 2 (score_mean): '0.2x' is not a number");
  EXPECT_EQ(parse_error(header + "500,,0\n"),
            "run.csv: line 2, column 2 (score_mean): '' is not a number");
  EXPECT_EQ(parse_error(header + "500,nan,0\n"),
            "run.csv: line 2, column 2 (score_mean): 'nan' is not finite");
  EXPECT_EQ(parse_error(header + "500,0.1,inf\n"),
            "run.csv: line 2, column 3 (score_standard_error): 'inf' is not finite");
  EXPECT_EQ(parse_error(header + "500,0.1,-0.5\n"),
            "run.csv: line 2, column 3 (score_standard_error): '-0.5' is negative");
  EXPECT_EQ(parse_error(header + "-500,0.1,0\n"),
            "run.csv: line 2, column 1 (env_steps): '-500' is not a non-negative integer");
  EXPECT_EQ(parse_error(header + "5e2,0.1,0\n"),
            "run.csv: line 2, column 1 (env_steps): '5e2' is not a non-negative integer");
  EXPECT_EQ(parse_error(header + "1000,0.1,0\n500,0.2,0\n"),
            "run.csv: line 3, column 1 (env_steps): 500 does not increase (previous row: 1000)");
  EXPECT_EQ(parse_error(header + "500,0.1,0\n500,0.2,0\n"),
            "run.csv: line 3, column 1 (env_steps): 500 does not increase (previous row: 500)");
}

TEST(RunCsv, ReadsAnyColumnByName) {
  // The imitation programs' layout: the score, then training statistics under their names.
  const std::string csv =
      "env_steps,score_mean,score_standard_error,discriminator_accuracy\n"
      "500,0.25,0.05,nan\n"
      "1000,0.5,0.01,0.75\n";
  std::istringstream in(csv);
  const RunCurve accuracy = parse_run_csv(in, "run.csv", "discriminator_accuracy");
  ASSERT_EQ(accuracy.points.size(), 1u);  // the NaN row (not measured yet) is left out
  EXPECT_EQ(accuracy.points[0].env_steps, 1000u);
  EXPECT_DOUBLE_EQ(accuracy.points[0].value, 0.75);
  EXPECT_DOUBLE_EQ(accuracy.points[0].standard_error, 0.0);
  const RunCurve score = parse(csv);
  ASSERT_EQ(score.points.size(), 2u);
  EXPECT_DOUBLE_EQ(score.points[1].standard_error, 0.01);
  std::istringstream missing(csv);
  try {
    parse_run_csv(missing, "run.csv", "critic_loss");
    FAIL() << "no exception";
  } catch (const udil::FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "run.csv: line 1, the header must name the columns env_steps and critic_loss, got "
              "'env_steps,score_mean,score_standard_error,discriminator_accuracy'");
  }
}

TEST(RunCsv, MissingFileIsAFileError) {
  try {
    udil::examples::read_run_csv("no/such/run.csv");
    FAIL() << "no exception";
  } catch (const udil::FileError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/run.csv: cannot open for reading");
  }
}

TEST(Aggregate, MeanAndStandardErrorAcrossRuns) {
  // At 100 steps the scores are 1, 2, 6: mean 3, squared deviations 4 + 1 + 9 = 14, sample
  // variance 14 / 2 = 7, s.e. sqrt(7 / 3). At 200 steps all are 0.5: s.e. exactly 0.
  const std::vector<RunCurve> runs{run("a", {100, 200}, {1.0, 0.5}),
                                   run("b", {100, 200}, {2.0, 0.5}),
                                   run("c", {100, 200}, {6.0, 0.5})};
  const AggregateCurve c = aggregate_runs(runs);
  EXPECT_EQ(c.runs, 3u);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0].env_steps, 100u);
  EXPECT_DOUBLE_EQ(c.points[0].mean, 3.0);
  EXPECT_DOUBLE_EQ(c.points[0].standard_error, std::sqrt(7.0 / 3.0));
  EXPECT_EQ(c.points[0].run_scores, (std::vector<double>{1.0, 2.0, 6.0}));
  EXPECT_DOUBLE_EQ(c.points[1].mean, 0.5);
  EXPECT_EQ(c.points[1].standard_error, 0.0);
  EXPECT_EQ(c.dropped, (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_EQ(c.final_point().env_steps, 200u);
}

TEST(Aggregate, TwoRunsAndOneRun) {
  // Two runs 0 and 1: mean 0.5, sample sd sqrt(0.5), s.e. sqrt(0.5) / sqrt(2) = 0.5.
  const std::vector<RunCurve> two{run("a", {10}, {0.0}), run("b", {10}, {1.0})};
  const AggregateCurve c2 = aggregate_runs(two);
  EXPECT_DOUBLE_EQ(c2.points[0].mean, 0.5);
  EXPECT_DOUBLE_EQ(c2.points[0].standard_error, 0.5);
  // One run: its own curve, standard error 0 (not NaN from 0 / 0).
  const std::vector<RunCurve> one{run("a", {10, 20}, {0.3, 0.7})};
  const AggregateCurve c1 = aggregate_runs(one);
  ASSERT_EQ(c1.points.size(), 2u);
  EXPECT_DOUBLE_EQ(c1.points[1].mean, 0.7);
  EXPECT_EQ(c1.points[1].standard_error, 0.0);
}

TEST(Aggregate, UpToAShorterBudgetEndsAtItsLastEvaluation) {
  const RunCurve cut = udil::examples::up_to(run("a", {100, 200, 300}, {1.0, 2.0, 3.0}), 250);
  ASSERT_EQ(cut.points.size(), 2u);
  EXPECT_EQ(cut.points.back().env_steps, 200u);
  EXPECT_EQ(udil::examples::up_to(run("a", {100, 200}, {1.0, 2.0}), 200).points.size(), 2u);
  EXPECT_THROW(udil::examples::up_to(run("a", {100}, {1.0}), 99), udil::InvalidArgument);
}

TEST(Aggregate, MismatchedStepsUseTheCommonOnes) {
  // b stopped early, c evaluated at an extra step and missed 300: the common steps are 100 and 200.
  const std::vector<RunCurve> runs{run("a", {100, 200, 300, 400}, {0.1, 0.2, 0.3, 0.4}),
                                   run("b", {100, 200, 300}, {0.3, 0.4, 0.5}),
                                   run("c", {100, 150, 200, 400}, {0.5, 9.0, 0.6, 0.7})};
  const AggregateCurve c = aggregate_runs(runs);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0].env_steps, 100u);
  EXPECT_EQ(c.points[1].env_steps, 200u);
  EXPECT_EQ(c.points[1].run_scores, (std::vector<double>{0.2, 0.4, 0.6}));
  EXPECT_DOUBLE_EQ(c.points[1].mean, 0.4);
  EXPECT_EQ(c.dropped, (std::vector<std::size_t>{2, 1, 2}));
  EXPECT_EQ(c.final_point().env_steps, 200u);
}

TEST(Aggregate, NoCommonStepIsAnError) {
  const std::vector<RunCurve> runs{run("a.csv", {100, 200}, {0.1, 0.2}),
                                   run("b.csv", {150, 250}, {0.1, 0.2})};
  try {
    aggregate_runs(runs);
    FAIL() << "no exception";
  } catch (const udil::InvalidArgument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no evaluation step in common"), std::string::npos) << message;
    EXPECT_NE(message.find("b.csv: 2 evaluations, steps 150 .. 250"), std::string::npos) << message;
  }
  EXPECT_THROW(aggregate_runs(std::vector<RunCurve>{}), udil::InvalidArgument);
  EXPECT_THROW(aggregate_runs(std::vector<RunCurve>{RunCurve{"empty", {}}}), udil::InvalidArgument);
}

TEST(MarkdownTable, FinalPointOfEverySeries) {
  const std::vector<RunCurve> a{run("a0", {100, 200}, {0.0, 1.0}),
                                run("a1", {100, 200}, {0.0, 2.0}),
                                run("a2", {100, 200}, {0.0, 6.0})};
  const std::vector<RunCurve> b{run("b0", {100, 300}, {0.25, 0.125})};
  const std::vector<NamedCurve> curves{{"UDIL", aggregate_runs(a)}, {"a|b", aggregate_runs(b)}};
  // sqrt(7 / 3) = 1.5275...
  EXPECT_EQ(markdown_final_table(curves),
            "| series | runs | final env steps | final mean +- s.e. | per-seed finals |\n"
            "|---|---|---|---|---|\n"
            "| UDIL | 3 | 200 | 3.000 +- 1.528 | 1.000 / 2.000 / 6.000 |\n"
            "| a\\|b | 1 | 300 | 0.125 +- 0.000 | 0.125 |\n");
  EXPECT_EQ(markdown_final_table(std::vector<NamedCurve>{curves[1]}, 1),
            "| series | runs | final env steps | final mean +- s.e. | per-seed finals |\n"
            "|---|---|---|---|---|\n"
            "| a\\|b | 1 | 300 | 0.1 +- 0.0 | 0.1 |\n");
  EXPECT_THROW(markdown_final_table(curves, -1), udil::InvalidArgument);
  EXPECT_THROW(markdown_final_table(std::vector<NamedCurve>{{"empty", AggregateCurve{}}}),
               udil::InvalidArgument);
}

}  // namespace
