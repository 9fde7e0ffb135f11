#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <udil/nn/schedule.hpp>
#include <udil/io/npz.hpp>
#include <udil/nn/serialization.hpp>

namespace {

using udil::nn::Mlp;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "udil_nn_" + name; }

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects load to throw udil::FileError whose message contains `reason`.
template <class F>
void expect_rejected(F&& load, const std::string& reason) {
  try {
    load();
    FAIL() << "expected a udil::FileError mentioning '" << reason << "'";
  } catch (const udil::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(Serialization, MlpRoundTripIsExactForFloatAndDouble) {
  udil::Rng rng(1);
  Mlp<float> a({.sizes = {3, 5, 2}}, rng), b({.sizes = {3, 5, 2}}, rng);
  const std::string path = temp_path("float.bin");
  udil::nn::save_parameters(path, a);
  ASSERT_NE(a.parameters(), b.parameters());
  udil::nn::load_parameters(path, b);
  EXPECT_EQ(a.parameters(), b.parameters());
  // An .npz archive of the layer sizes and each layer's weights and bias.
  const udil::NpzArchive arrays = udil::read_npz(path);
  EXPECT_EQ(arrays.at("shape").to_vector<double>(), Eigen::Vector3d(3, 5, 2));
  EXPECT_EQ(arrays.at("layer0/weight").shape, (std::vector<std::uint64_t>{5, 3}));
  EXPECT_EQ(arrays.at("layer1/bias").to_vector<float>(), Eigen::VectorXf(a.layer_bias(1)));
  // A flat buffer of another shape keeps the one-array layout.
  udil::nn::save_parameters<float>(temp_path("flat.bin"), {4}, a.parameters());
  const auto flat = udil::nn::read_parameters<float>(temp_path("flat.bin"));
  EXPECT_EQ(flat.shape, (std::vector<std::int64_t>{4}));
  EXPECT_EQ(flat.parameters, a.parameters());

  Mlp<double> c({.sizes = {2, 2}}, rng);
  udil::nn::save_parameters(temp_path("double.bin"), c);
  const auto file = udil::nn::read_parameters<double>(temp_path("double.bin"));
  EXPECT_EQ(file.shape, (std::vector<std::int64_t>{2, 2}));
  EXPECT_EQ(file.parameters, c.parameters());
}

TEST(Serialization, WrongOrDamagedFilesAreRejectedWithAReason) {
  udil::Rng rng(2);
  Mlp<float> net({.sizes = {3, 4, 1}}, rng);
  const std::string good = temp_path("good.bin"), bad = temp_path("bad.bin");
  udil::nn::save_parameters(good, net);
  const std::string bytes = read_bytes(good);

  expect_rejected([&] { udil::nn::load_parameters(temp_path("missing.bin"), net); }, "cannot open");

  write_bytes(bad, "PK\x03\x04 not parameters at all");
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "not a zip archive");

  udil::Checkpoint other_kind;
  other_kind.put_integer("steps", 3);
  other_kind.save(bad);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "not a udil parameter file");

  write_bytes(bad, bytes.substr(0, bytes.size() - 9));
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "bad.bin: ");

  std::string flipped = bytes;
  // Past the local header's name, the .npy magic, its version and header length, the header.
  const std::size_t npy = bytes.find("\x93NUMPY", bytes.find("layer0/weight.npy"));
  ASSERT_NE(npy, std::string::npos);
  const std::size_t header = static_cast<unsigned char>(bytes[npy + 8]) +
                             256 * static_cast<unsigned char>(bytes[npy + 9]);
  const std::size_t inside = npy + 10 + header + 8;  // the third parameter
  flipped[inside] = static_cast<char>(flipped[inside] ^ 0x10);
  write_bytes(bad, flipped);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "CRC-32 mismatch");

  udil::Checkpoint layers;
  layers.put_integers("shape", {3, 4, 1});
  layers.put("layer0/weight", Eigen::MatrixXf::Zero(4, 2));
  layers.save(bad);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); },
                  "'layer0/weight' is 4x2, the layer sizes need 4x3");
  layers.put("layer0/weight", Eigen::MatrixXf::Zero(4, 3));
  layers.put("layer0/bias", Eigen::MatrixXf::Zero(4, 1));
  layers.save(bad);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "has no array 'layer1/weight'");

  Mlp<float> other({.sizes = {3, 5, 1}}, rng);
  expect_rejected([&] { udil::nn::load_parameters(good, other); }, "shape mismatch: the file holds [3, 4, 1]");

  Mlp<double> wide({.sizes = {3, 4, 1}}, rng);
  expect_rejected([&] { udil::nn::load_parameters(good, wide); }, "holds float32 parameters");
  std::remove(good.c_str());
  std::remove(bad.c_str());
}

TEST(Schedule, StepDecayAndLinear) {
  const udil::nn::StepDecaySchedule halving{.initial = 1e-3, .factor = 0.5, .interval = 100000};
  EXPECT_DOUBLE_EQ(halving.value(0), 1e-3);
  EXPECT_DOUBLE_EQ(halving.value(99999), 1e-3);
  EXPECT_DOUBLE_EQ(halving.value(250000), 2.5e-4);
  const udil::nn::LinearSchedule ramp{.initial = 1.0, .final = 0.0, .duration = 10};
  EXPECT_DOUBLE_EQ(ramp.value(5), 0.5);
  EXPECT_DOUBLE_EQ(ramp.value(20), 0.0);
  EXPECT_THROW((udil::nn::StepDecaySchedule{.interval = 0}.value(1)), udil::InvalidArgument);
  static_assert(udil::nn::LearningRateSchedule<udil::nn::ConstantSchedule>);
}

}  // namespace
