#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <udil/nn/schedule.hpp>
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
  // Header: 8 magic + 3 * 4 + 3 shape entries * 8 + 8 count, then 32 floats and the CRC.
  EXPECT_EQ(read_bytes(path).size(), 8u + 12u + 24u + 8u + 32u * 4u + 4u);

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
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "not a udil parameter file");

  std::string v2 = bytes;
  v2[8] = 2;
  write_bytes(bad, v2);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "version 2 is not supported");

  write_bytes(bad, bytes.substr(0, bytes.size() - 9));
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "size mismatch");
  write_bytes(bad, bytes.substr(0, 14));
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "truncated");

  std::string flipped = bytes;
  flipped[60] = static_cast<char>(flipped[60] ^ 0x10);  // inside the parameters
  write_bytes(bad, flipped);
  expect_rejected([&] { udil::nn::load_parameters(bad, net); }, "checksum mismatch");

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
