#include <gtest/gtest.h>

#include <udil/rl/training_log.hpp>

#include "curves/learning_curves.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temporary(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(TrainingLog, ProgressLineHasStepsRateEtaAndEvaluation) {
  EXPECT_EQ(udil::format_progress(1000, 5000, 500.0, std::make_pair(0.8125, 0.03)),
            "steps 1000/5000 (20%) | 500 steps/s | ETA 0:00:08 | eval 0.8125 +- 0.03");
  EXPECT_EQ(udil::format_progress(0, 10, 0.0, std::nullopt), "steps 0/10 (0%) | 0 steps/s");
}

TEST(TrainingLog, AResumedProgressLineCountsOnlyTheStepsSinceItStarted) {
  std::ostringstream out;
  udil::ProgressLine line(200, out, 100);  // resumed at 100 env steps
  line.report(100);                         // nothing taken since: no rate, no ETA
  EXPECT_EQ(out.str(), "steps 100/200 (50%) | 0 steps/s\n");
  out.str("");
  line.report(150, std::make_pair(0.5, 0.125));
  EXPECT_EQ(out.str().rfind("steps 150/200 (75%) | ", 0), 0u);
  EXPECT_NE(out.str().find(" | eval 0.5 +- 0.12\n"), std::string::npos);
}

TEST(TrainingLog, RunLogHasTheScoreColumnsThenTheNamedOnes) {
  const std::string path = temporary("udil_run_log.csv");
  {
    udil::RunLog log(path);
    log.write(100, 0.5, 0.25, {{"d_accuracy", 0.75}, {"actor_loss", std::nan("")}});
    log.write(200, 0.625, 0.125, {{"d_accuracy", 0.5}, {"actor_loss", -2.0}});
    EXPECT_EQ(log.last_steps(), 200u);
    EXPECT_THROW(log.write(300, 0.0, 0.0, {{"other", 1.0}}), udil::InvalidArgument);
  }
  EXPECT_EQ(read_all(path),
            "env_steps,score_mean,score_standard_error,d_accuracy,actor_loss\n"
            "100,0.500000,0.250000,0.75,nan\n"
            "200,0.625000,0.125000,0.5,-2\n");
  std::filesystem::remove(path);
}

TEST(TrainingLog, UdilCurvesReadsEveryColumnOfARunLogAndSkipsNaN) {
  const std::string path = temporary("udil_run_log_curves.csv");
  {
    udil::RunLog log(path);
    log.write(100, 0.5, 0.25, {{"actor_loss", std::nan("")}});
    log.write(200, 0.625, 0.125, {{"actor_loss", -2.0}});
  }
  const auto score = udil::examples::read_run_csv(path);
  ASSERT_EQ(score.points.size(), 2u);
  EXPECT_DOUBLE_EQ(score.points[1].value, 0.625);
  EXPECT_DOUBLE_EQ(score.points[1].standard_error, 0.125);
  const auto loss = udil::examples::read_run_csv(path, "actor_loss");
  ASSERT_EQ(loss.points.size(), 1u);  // the NaN row has no point
  EXPECT_EQ(loss.points[0].env_steps, 200u);
  EXPECT_DOUBLE_EQ(loss.points[0].value, -2.0);
  std::filesystem::remove(path);
}

TEST(TrainingLog, AResumedRunLogKeepsItsRowsUpToTheCheckpoint) {
  const std::string path = temporary("udil_run_log_resume.csv");
  {
    udil::RunLog log(path);
    for (std::uint64_t t : {100, 200, 300}) log.write(t, 0.5, 0.0, {{"x", 1.0}});
  }
  {
    udil::RunLog log(path, 200);  // the checkpoint was at 200 env steps
    EXPECT_EQ(log.last_steps(), 200u);
    log.write(300, 0.75, 0.0, {{"x", 2.0}});
    EXPECT_THROW(log.write(400, 0.0, 0.0), udil::InvalidArgument);  // the kept header has x
  }
  EXPECT_EQ(read_all(path),
            "env_steps,score_mean,score_standard_error,x\n"
            "100,0.500000,0.000000,1\n"
            "200,0.500000,0.000000,1\n"
            "300,0.750000,0.000000,2\n");
  std::ofstream(path) << "env_steps,score_mean\nnot a row\n";
  EXPECT_THROW(udil::RunLog(path, 100), udil::FileError);
  std::filesystem::remove(path);
}

TEST(TrainingLog, ARunLogWithoutAPathWritesNothing) {
  udil::RunLog log("");
  log.write(100, 0.5, 0.0);
  EXPECT_FALSE(log.last_steps().has_value());
  EXPECT_TRUE(log.path().empty());
}

}  // namespace
