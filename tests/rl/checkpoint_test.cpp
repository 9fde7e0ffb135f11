#include <gtest/gtest.h>

#include <udil/io/adam_state.hpp>
#include <udil/io/checkpoint.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("udil_rl_" + name)).string();
}

TEST(Checkpoint, RoundTripsMatricesIntegersAndGenerators) {
  udil::Checkpoint c;
  const Eigen::MatrixXf f = Eigen::MatrixXf::Random(3, 4);
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(5, -1, 1);
  udil::Rng rng(42);
  rng.normal();  // leaves a spare normal in the state
  c.put("f", f);
  c.put("d", d);
  c.put_integers("ints", {1, 2, 0xffffffffffffffffULL});
  c.put_rng("rng", rng);
  const auto path = temp_path("roundtrip.ckpt");
  c.save(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const auto r = udil::Checkpoint::load(path);
  EXPECT_EQ(r.matrix<float>("f"), f);
  Eigen::VectorXd d2(5);
  r.get("d", d2);
  EXPECT_EQ(d2, d);
  EXPECT_EQ(r.integers("ints"), (std::vector<std::uint64_t>{1, 2, 0xffffffffffffffffULL}));
  udil::Rng restored;
  r.get_rng("rng", restored);
  EXPECT_EQ(restored.state(), rng.state());
  EXPECT_EQ(restored.normal(), rng.normal());
  std::filesystem::remove(path);
}

TEST(Checkpoint, RejectsWrongShapesTypesAndNames) {
  udil::Checkpoint c;
  c.put("m", Eigen::MatrixXd::Zero(2, 2));
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(c.get("m", wrong), udil::FileError);
  EXPECT_THROW(c.matrix<float>("m"), udil::FileError);
  EXPECT_THROW(c.matrix<double>("missing"), udil::FileError);
  EXPECT_THROW(c.integer("m"), udil::FileError);
}

TEST(Checkpoint, DetectsDamageAndTruncation) {
  udil::Checkpoint c;
  c.put("m", Eigen::MatrixXd::Ones(4, 4));
  auto bytes = c.serialise();
  EXPECT_NO_THROW(udil::Checkpoint::parse(bytes, "ok"));
  auto damaged = bytes;
  damaged[30] ^= 0x10;
  try {
    udil::Checkpoint::parse(damaged, "damaged.ckpt");
    FAIL() << "a damaged file was accepted";
  } catch (const udil::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged.ckpt: checksum mismatch"), std::string::npos);
  }
  auto truncated = bytes;
  truncated.resize(bytes.size() - 9);
  EXPECT_THROW(udil::Checkpoint::parse(truncated, "t"), udil::FileError);
  std::vector<unsigned char> not_ours(40, 'x');
  EXPECT_THROW(udil::Checkpoint::parse(not_ours, "x"), udil::FileError);
  EXPECT_THROW(udil::Checkpoint::load(temp_path("does_not_exist.ckpt")), udil::FileError);
}

TEST(Checkpoint, SaveReplacesTheOldFileWhole) {
  const auto path = temp_path("replace.ckpt");
  udil::Checkpoint a, b;
  a.put_integer("version", 1);
  b.put_integer("version", 2);
  a.save(path);
  b.save(path);
  EXPECT_EQ(udil::Checkpoint::load(path).integer("version"), 2u);
  // An unwritable destination fails with a FileError and leaves no temporary behind.
  EXPECT_THROW(b.save(temp_path("no_such_dir/x.ckpt")), udil::FileError);
  std::filesystem::remove(path);
}

TEST(AdamState, RestoredOptimiserTakesTheSameNextStepAsTheOriginal) {
  using Vector = udil::nn::Adam<float>::VectorType;
  udil::nn::Adam<float> adam({.learning_rate = 0.01}, 3);
  Vector p = Vector::LinSpaced(3, -1.0f, 1.0f);
  const Vector g = Vector::LinSpaced(3, 0.5f, -0.25f);
  for (int i = 0; i < 4; ++i) adam.step(p, g);
  adam.set_learning_rate(0.003);  // as a schedule would
  udil::Checkpoint c;
  udil::save_adam_state(c, "opt", adam);
  udil::nn::Adam<float> restored({.learning_rate = 0.5}, 3);
  udil::load_adam_state(c, "opt", restored);
  EXPECT_EQ(restored.step_count(), 4);
  EXPECT_EQ(restored.learning_rate(), adam.learning_rate());
  Vector a = p, b = p;
  adam.step(a, g);
  restored.step(b, g);
  EXPECT_EQ(a, b);  // bit for bit
  udil::nn::Adam<float> wrong_size({}, 4);
  EXPECT_THROW(udil::load_adam_state(c, "opt", wrong_size), udil::FileError);
  EXPECT_THROW(udil::load_adam_state(c, "other", restored), udil::FileError);
}

}  // namespace
