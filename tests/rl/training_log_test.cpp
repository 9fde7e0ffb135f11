#include <gtest/gtest.h>

#include <udil/rl/training_log.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

TEST(TrainingLog, ProgressLineHasStepsRateEtaAndEvaluation) {
  EXPECT_EQ(udil::format_progress(1000, 5000, 2.0, std::make_pair(0.8125, 0.03)),
            "steps 1000/5000 (20%) | 500 steps/s | ETA 0:00:08 | eval 0.8125 +- 0.03");
  EXPECT_EQ(udil::format_progress(0, 10, 0.0, std::nullopt), "steps 0/10 (0%) | 0 steps/s");
}

TEST(TrainingLog, CsvHasHeaderRowsAndEmptyFieldsForNaN) {
  const auto path = (std::filesystem::temp_directory_path() / "udil_rl_log.csv").string();
  {
    udil::CsvLog log(path, {"env_steps", "eval_mean"});
    log.row({100, 0.5});
    log.row({200, std::nan("")});
    EXPECT_THROW(log.row({1}), udil::InvalidArgument);
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "env_steps,eval_mean\n100,0.5\n200,\n");
  std::filesystem::remove(path);
}

}  // namespace
