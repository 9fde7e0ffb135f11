// The .npy reader and writer: every element type, byte orders, element orders, header layout,
// and a clear FileError for every kind of malformed input.

#include <udil/io/npy.hpp>

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace {

using udil::FileError;
using udil::NpyArray;
using udil::NpyType;
using udil::test::expect_error;

// An .npy file with the given header text (padded like numpy's) and data bytes.
std::vector<unsigned char> make_npy(std::string header, const std::vector<unsigned char>& data,
                                    int version = 1) {
  const std::size_t preamble = version == 1 ? 10 : 12;
  header.append(63 - (preamble + header.size()) % 64, ' ');
  header += '\n';
  std::vector<unsigned char> out = {
      0x93, 'N', 'U', 'M', 'P', 'Y', static_cast<unsigned char>(version), 0};
  if (version == 1)
    udil::detail::append_le16(out, static_cast<std::uint16_t>(header.size()));
  else
    udil::detail::append_le32(out, static_cast<std::uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

template <class T>
void expect_round_trip() {
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(3, 2);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<T>(i % 2 == 0 ? i : 1);
  const NpyArray a = NpyArray::from_eigen(m);
  EXPECT_EQ(a.type, udil::detail::npy_type_of<T>());
  EXPECT_EQ(a.shape, (std::vector<std::uint64_t>{3, 2}));
  for (const auto order : {udil::ByteOrder::little, udil::ByteOrder::big}) {
    const NpyArray b = udil::parse_npy(udil::encode_npy(a, order), "mem.npy");
    EXPECT_EQ(a, b);
    EXPECT_EQ((b.to_matrix<T>()), m);
  }
}

TEST(Npy, RoundTripsEveryElementType) {
  expect_round_trip<bool>();
  expect_round_trip<std::int8_t>();
  expect_round_trip<std::int16_t>();
  expect_round_trip<std::int32_t>();
  expect_round_trip<std::int64_t>();
  expect_round_trip<std::uint8_t>();
  expect_round_trip<std::uint16_t>();
  expect_round_trip<std::uint32_t>();
  expect_round_trip<std::uint64_t>();
  expect_round_trip<float>();
  expect_round_trip<double>();
}

TEST(Npy, HeaderIsNumpysDictPaddedTo64Bytes) {
  const NpyArray a = NpyArray::from_eigen(Eigen::VectorXd::LinSpaced(5, 0, 1));
  const auto bytes = udil::encode_npy(a, udil::ByteOrder::big);
  const std::size_t header_len = udil::detail::load_le16(&bytes[8]);
  EXPECT_EQ((10 + header_len) % 64, 0u);
  EXPECT_EQ(bytes[10 + header_len - 1], '\n');
  const std::string header(bytes.begin() + 10,
                           bytes.begin() + 10 + static_cast<std::ptrdiff_t>(header_len));
  EXPECT_EQ(header.rfind("{'descr': '>f8', 'fortran_order': False, 'shape': (5,), }", 0), 0u)
      << header;
  // Big-endian doubles: the most significant byte (sign and exponent) comes first; 1.0 = 3f f0 00
  // ...
  EXPECT_EQ(bytes[bytes.size() - 8], 0x3f);
  EXPECT_EQ(bytes[bytes.size() - 7], 0xf0);
}

TEST(Npy, FortranOrderIsReadAsColumnMajor) {
  // A (2, 3) Fortran array 0..5 in memory: element [i, j] = i + 2 j.
  std::vector<unsigned char> data;
  for (std::int32_t v = 0; v < 6; ++v)
    udil::detail::append_le32(data, static_cast<std::uint32_t>(v));
  const NpyArray a = udil::parse_npy(
      make_npy("{'descr': '<i4', 'fortran_order': True, 'shape': (2, 3), }", data), "f.npy");
  EXPECT_TRUE(a.fortran_order);
  Eigen::MatrixXd want(2, 3);
  want << 0, 2, 4, 1, 3, 5;
  EXPECT_EQ(a.to_matrix(), want);
  Eigen::VectorXd c_order(6);
  c_order << 0, 2, 4, 1, 3, 5;
  EXPECT_EQ(a.to_vector(), c_order);
  EXPECT_EQ(udil::parse_npy(udil::encode_npy(a), "f.npy"), a);  // written back in Fortran order
}

TEST(Npy, FortranOrderOfThreeDimensionsFlattensTrailingDimensionsInCOrder) {
  // Shape (2, 3, 2), element [i, j, k] = 100 i + 10 j + k, stored with i fastest, then j, then k.
  std::vector<unsigned char> data;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 2; ++i) data.push_back(static_cast<unsigned char>(100 * i + 10 * j + k));
  const NpyArray a = udil::parse_npy(
      make_npy("{'descr': '|u1', 'fortran_order': True, 'shape': (2, 3, 2), }", data), "f.npy");
  const Eigen::MatrixXd m = a.to_matrix();
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 6);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) EXPECT_EQ(m(i, j * 2 + k), 100 * i + 10 * j + k);
}

TEST(Npy, ShapesOfZeroOneAndThreeDimensions) {
  std::vector<unsigned char> one(8);
  const double v = -1.5;
  std::memcpy(one.data(), &v, 8);
  const NpyArray scalar = udil::parse_npy(
      make_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (), }", one), "s.npy");
  EXPECT_TRUE(scalar.shape.empty());
  EXPECT_EQ(scalar.size(), 1u);
  EXPECT_EQ(scalar.to_matrix()(0, 0), -1.5);
  const NpyArray empty = udil::parse_npy(
      make_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (0, 7), }", {}), "e.npy");
  EXPECT_EQ(empty.to_matrix().rows(), 0);
  EXPECT_EQ(empty.to_matrix().cols(), 7);
  std::vector<unsigned char> cube(12);
  for (int i = 0; i < 12; ++i) cube[static_cast<std::size_t>(i)] = static_cast<unsigned char>(i);
  const NpyArray c = udil::parse_npy(
      make_npy("{'descr': '|i1', 'fortran_order': False, 'shape': (2, 3, 2), }", cube), "c.npy");
  const Eigen::MatrixXd m = c.to_matrix();
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(1, 0), 6);
  EXPECT_EQ(m(1, 5), 11);
}

TEST(Npy, AcceptsVersion2PythonTwoIntegersAndDoubleQuotes) {
  std::vector<unsigned char> data(16, 0);
  const NpyArray a = udil::parse_npy(
      make_npy("{\"descr\": \"<i8\", \"fortran_order\": False, \"shape\": (2L,)}", data, 2),
      "old.npy");
  EXPECT_EQ(a.type, NpyType::int64);
  EXPECT_EQ(a.shape, (std::vector<std::uint64_t>{2}));
}

TEST(Npy, EveryTruncationThrowsAFileErrorNamingTheFile) {
  const Eigen::MatrixXf m = Eigen::VectorXf::LinSpaced(12, -1, 1).reshaped(4, 3);
  const auto bytes = udil::encode_npy(NpyArray::from_eigen(m));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<unsigned char> prefix(bytes.begin(),
                                            bytes.begin() + static_cast<std::ptrdiff_t>(n));
    expect_error<FileError>([&] { udil::parse_npy(prefix, "cut.npy"); },
                            {"cut.npy: ", "truncated"});
  }
}

TEST(Npy, MalformedHeadersGiveTheProblem) {
  const std::vector<unsigned char> eight(8, 0);
  const auto parse = [&](const std::string& header, const std::vector<unsigned char>& data) {
    return [=] { udil::parse_npy(make_npy(header, data), "bad.npy", "obs.npy"); };
  };
  expect_error<FileError>(parse("{'descr': '<c16', 'fortran_order': False, 'shape': (), }",
                                std::vector<unsigned char>(16)),
                          {"bad.npy: member 'obs.npy': ", "unsupported dtype '<c16'"});
  expect_error<FileError>(parse("{'descr': '<U4', 'fortran_order': False, 'shape': (), }",
                                std::vector<unsigned char>(16)),
                          {"unsupported dtype"});
  expect_error<FileError>(
      parse("{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (), }", eight),
      {"structured"});
  expect_error<FileError>(parse("{'descr': '|f8', 'fortran_order': False, 'shape': (), }", eight),
                          {"no byte order"});
  expect_error<FileError>(parse("{'descr': '<f8', 'shape': (), }", eight), {"no 'fortran_order'"});
  expect_error<FileError>(parse("{'descr': '<f8', 'fortran_order': 0, 'shape': (), }", eight),
                          {"True or False"});
  expect_error<FileError>(
      parse("{'descr': '<f8', 'fortran_order': False, 'shape': (-1,), }", eight),
      {"non-negative integers"});
  expect_error<FileError>(
      parse("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), 'x': 1}", eight),
      {"unexpected key 'x'"});
  expect_error<FileError>(
      parse("{'descr': '<f8', 'fortran_order': False, 'shape': (1099511627777,), }", eight),
      {"larger than 2^40"});
  expect_error<FileError>(
      parse("{'descr': '<f8', 'fortran_order': False, 'shape': (1099511627776, 1099511627776), }",
            eight),
      {"more than 2^56"});
  // 2^62 elements of 8 bytes would wrap the byte count to 0 and match an empty data section.
  expect_error<FileError>(
      parse("{'descr': '<f8', 'fortran_order': False, 'shape': (1099511627776, 4194304), }", {}),
      {"more than 2^56"});
  expect_error<FileError>(parse("{'descr': '<f8', 'fortran_order': False, 'shape': (), } x", eight),
                          {"after the header"});
  expect_error<FileError>(parse("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", eight),
                          {"truncated", "need 16 data bytes, the file has 8"});
  expect_error<FileError>(parse("{'descr': '<f8', 'fortran_order': False, 'shape': (), }",
                                std::vector<unsigned char>(9)),
                          {"trailing bytes"});
  expect_error<FileError>(
      parse("{'descr': '|b1', 'fortran_order': False, 'shape': (2,), }", {1, 2}),
      {"bool element 1 holds byte value 2"});
  std::vector<unsigned char> wrong_magic =
      make_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (), }", eight);
  wrong_magic[1] = 'X';
  expect_error<FileError>([&] { udil::parse_npy(wrong_magic, "m.npy"); }, {"m.npy: bad magic"});
  std::vector<unsigned char> version9 =
      make_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (), }", eight);
  version9[6] = 9;
  expect_error<FileError>([&] { udil::parse_npy(version9, "v.npy"); }, {"version 9.0"});
}

TEST(Npy, EncodeRejectsInconsistentArrays) {
  NpyArray a;
  a.shape = {3};
  a.data.resize(16);
  expect_error<udil::InvalidArgument>([&] { udil::encode_npy(a); }, {"need 24"});
  expect_error<udil::InvalidArgument>([&] { (void)a.to_matrix(); }, {"need 24"});
}

TEST(Npy, FilesRoundTripAndMissingFilesAreNamed) {
  udil::test::TempDir dir;
  const NpyArray a = NpyArray::from_eigen(Eigen::MatrixXd::Constant(5, 2, 0.1));
  udil::write_npy(dir.file("a.npy"), a);
  EXPECT_EQ(udil::read_npy(dir.file("a.npy")), a);
  expect_error<FileError>([&] { udil::read_npy(dir.file("none.npy")); }, {"none.npy: cannot open"});
  expect_error<FileError>([&] { udil::read_npy(dir.file("")); }, {"not a regular file"});
}

}  // namespace
