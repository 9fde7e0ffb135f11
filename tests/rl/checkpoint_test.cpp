#include <gtest/gtest.h>

#include <udil/nn/serialization.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/io/npz.hpp>

#include <algorithm>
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
  c.put_text("text", "a = 1\nb = x y\n");
  c.put_text("empty", "");
  const auto path = temp_path("roundtrip.ckpt");
  c.save(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const auto r = udil::Checkpoint::load(path);
  EXPECT_EQ(r.matrix<float>("f"), f);
  Eigen::VectorXd d2(5);
  r.get("d", d2);
  EXPECT_EQ(d2, d);
  EXPECT_EQ(r.integers("ints"), (std::vector<std::uint64_t>{1, 2, 0xffffffffffffffffULL}));
  EXPECT_EQ(r.text("text"), "a = 1\nb = x y\n");
  EXPECT_EQ(r.text("empty"), "");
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
  EXPECT_THROW(c.text("m"), udil::FileError);
}

// The message of the FileError that parsing `bytes` throws ("" if it parses).
std::string parse_error(const std::vector<unsigned char>& bytes, const std::string& source) {
  try {
    udil::Checkpoint::parse(bytes, source);
  } catch (const udil::FileError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, DetectsDamageTruncationAndForeignFiles) {
  udil::Checkpoint c;
  c.put("m", Eigen::MatrixXd::Ones(4, 4));
  const auto bytes = c.serialise();
  EXPECT_EQ(parse_error(bytes, "ok"), "");
  // The last byte of m's elements: stored members lie in name order, m before the version.
  auto damaged = bytes;
  const std::vector<unsigned char> one = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
  const auto last = std::find_end(damaged.begin(), damaged.end(), one.begin(), one.end());
  ASSERT_NE(last, damaged.end());
  last[7] ^= 0x10;
  EXPECT_NE(parse_error(damaged, "damaged.ckpt").find("damaged.ckpt: member 'm.npy': CRC-32 mismatch"),
            std::string::npos);
  auto truncated = bytes;
  truncated.resize(bytes.size() - 9);
  EXPECT_NE(parse_error(truncated, "t").find("t: "), std::string::npos);
  EXPECT_NE(parse_error(std::vector<unsigned char>(40, 'x'), "x").find("not a zip archive"),
            std::string::npos);
  // An .npz archive that numpy wrote is not a checkpoint without the version array.
  udil::NpzArchive foreign;
  foreign["m"] = udil::NpyArray::from_eigen(Eigen::MatrixXd::Ones(2, 2));
  EXPECT_NE(parse_error(udil::encode_npz(foreign), "f.npz").find("not a udil checkpoint"),
            std::string::npos);
  foreign["udil_checkpoint"] = udil::NpyArray::from_eigen(Eigen::Matrix<std::uint64_t, 1, 1>(7));
  EXPECT_NE(parse_error(udil::encode_npz(foreign), "f.npz").find("format version 7 is not supported"),
            std::string::npos);
  EXPECT_THROW(udil::Checkpoint::load(temp_path("does_not_exist.ckpt")), udil::FileError);
  EXPECT_THROW(c.put("udil_checkpoint", Eigen::MatrixXd::Ones(1, 1)), udil::InvalidArgument);
}

TEST(Checkpoint, IsAnNpzArchiveOfPlainArrays) {
  // What numpy sees: each matrix a 2-d Fortran-order array, each integer list a 1-d uint64 one.
  udil::Checkpoint c;
  Eigen::MatrixXf f(2, 3);
  f << 1, 2, 3, 4, 5, 6;
  c.put("f", f);
  c.put_integers("ints", {4, 5});
  const udil::NpzArchive arrays = udil::parse_npz(c.serialise(), "mem");
  ASSERT_EQ(arrays.size(), 3u);
  EXPECT_EQ(arrays.at("f").shape, (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(arrays.at("f").type, udil::NpyType::float32);
  EXPECT_EQ(arrays.at("f").to_matrix<float>(), f);
  EXPECT_EQ(arrays.at("ints").shape, (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(arrays.at("ints").type, udil::NpyType::uint64);
  EXPECT_EQ(arrays.at("udil_checkpoint").to_vector<double>()(0), 2.0);
  // A C-order array written by another program reads as the same matrix.
  udil::NpzArchive foreign;
  foreign["f"] = udil::NpyArray::from_eigen(f);
  foreign["udil_checkpoint"] = arrays.at("udil_checkpoint");
  EXPECT_EQ(udil::Checkpoint::parse(udil::encode_npz(foreign), "c-order").matrix<float>("f"), f);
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
  udil::nn::save_adam_state(c, "opt", adam);
  udil::nn::Adam<float> restored({.learning_rate = 0.5}, 3);
  udil::nn::load_adam_state(c, "opt", restored);
  EXPECT_EQ(restored.step_count(), 4);
  EXPECT_EQ(restored.learning_rate(), adam.learning_rate());
  Vector a = p, b = p;
  adam.step(a, g);
  restored.step(b, g);
  EXPECT_EQ(a, b);  // bit for bit
  udil::nn::Adam<float> wrong_size({}, 4);
  EXPECT_THROW(udil::nn::load_adam_state(c, "opt", wrong_size), udil::FileError);
  EXPECT_THROW(udil::nn::load_adam_state(c, "other", restored), udil::FileError);
}

}  // namespace
