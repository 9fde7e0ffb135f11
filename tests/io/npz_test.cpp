// The .npz reader and writer: stored and deflated members, deterministic output, and a FileError
// (never a crash) for truncated, corrupted or unsupported archives.

#include <udil/io/npz.hpp>

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using udil::FileError;
using udil::NpyArray;
using udil::NpzArchive;
using udil::test::expect_error;

NpzArchive sample() {
  NpzArchive arrays;
  arrays["obs"] =
      NpyArray::from_eigen(Eigen::MatrixXd::NullaryExpr(20, 3, [](Eigen::Index i, Eigen::Index j) {
        return std::sin(static_cast<double>(7 * i + j));
      }));
  arrays["zeros"] = NpyArray::from_eigen(Eigen::MatrixXf::Zero(500, 4));
  arrays["flags"] = NpyArray::from_eigen(Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(7, true));
  return arrays;
}

// Offsets of the first local header's method field and of the end-of-central-directory record.
constexpr std::size_t local_method = 8;
std::size_t end_record(const std::vector<unsigned char>& zip) { return zip.size() - 22; }

TEST(Npz, RoundTripsStoredAndCompressed) {
  const NpzArchive arrays = sample();
  for (const bool compress : {false, true}) {
    const auto bytes = udil::encode_npz(arrays, compress);
    EXPECT_EQ(udil::detail::load_le16(&bytes[local_method]), compress ? 8 : 0);
    EXPECT_EQ(udil::parse_npz(bytes, "mem.npz"), arrays);
  }
  // Deflate shrinks the all-zero member: the compressed archive is much smaller.
  EXPECT_LT(udil::encode_npz(arrays, true).size() * 2, udil::encode_npz(arrays, false).size());
}

TEST(Npz, OutputIsDeterministic) {
  EXPECT_EQ(udil::encode_npz(sample(), true), udil::encode_npz(sample(), true));
}

TEST(Npz, EmptyArchiveAndDirectoryEntries) {
  EXPECT_TRUE(udil::parse_npz(udil::encode_npz({}), "e.npz").empty());
  const auto zip = udil::detail::encode_zip(
      {{"dir/", {}}, {"a.npy", udil::encode_npy(NpyArray::from_eigen(Eigen::VectorXd::Ones(2)))}},
      false);
  const NpzArchive arrays = udil::parse_npz(zip, "d.npz");
  ASSERT_EQ(arrays.size(), 1u);
  EXPECT_EQ(arrays.begin()->first, "a");
}

TEST(Npz, EveryTruncationThrowsAFileError) {
  const auto bytes = udil::encode_npz(sample(), true);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<unsigned char> prefix(bytes.begin(),
                                            bytes.begin() + static_cast<std::ptrdiff_t>(n));
    expect_error<FileError>([&] { udil::parse_npz(prefix, "cut.npz"); }, {"cut.npz: "});
  }
}

TEST(Npz, EverySingleByteCorruptionIsCaughtOrHarmless) {
  // Flipping any byte must either still parse (e.g. a padding space in an .npy header) or throw a
  // FileError; never crash or throw anything else. Payload bytes are covered by the CRC.
  NpzArchive arrays;
  arrays["a"] = NpyArray::from_eigen(Eigen::Vector3d(1, 2, 3));
  arrays["b"] = NpyArray::from_eigen(Eigen::Matrix<std::int32_t, 2, 2>::Identity());
  for (const bool compress : {false, true}) {
    const auto bytes = udil::encode_npz(arrays, compress);
    int errors = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      auto bad = bytes;
      bad[i] ^= 0x5a;
      try {
        udil::parse_npz(bad, "flip.npz");
      } catch (const FileError&) {
        ++errors;
      }
    }
    EXPECT_GT(errors, static_cast<int>(bytes.size()) / 2);
  }
}

TEST(Npz, CorruptDataFailsTheCrc) {
  auto bytes = udil::encode_npz(sample(), false);
  bytes[30 + 9 + 128 + 3] ^= 1;  // a data byte of the first member (flags.npy: 128-byte header)
  expect_error<FileError>([&] { udil::parse_npz(bytes, "crc.npz"); },
                          {"crc.npz: member 'flags.npy'", "CRC-32 mismatch"});
}

TEST(Npz, UnsupportedArchivesSaySo) {
  const auto good = udil::encode_npz(sample(), true);
  {
    auto bytes = good;
    bytes[end_record(bytes) + 10] = 0xFF;
    bytes[end_record(bytes) + 11] = 0xFF;
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); }, {"zip64"});
  }
  {
    auto bytes = good;
    bytes[end_record(bytes) + 4] = 1;
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); }, {"multi-disk"});
  }
  const std::size_t cd = udil::detail::load_le32(&good[end_record(good) + 16]);
  {
    auto bytes = good;
    bytes[cd + 10] = 12;  // bzip2
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); }, {"compression method 12"});
  }
  {
    auto bytes = good;
    bytes[cd + 8] |= 1;
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); }, {"encrypted"});
  }
  {
    auto bytes = good;
    bytes[end_record(bytes) + 19] = 0x7f;  // central directory offset far past the end
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); },
                            {"central directory", "outside the file"});
  }
  {
    auto bytes = good;
    bytes[cd + 45] = 0x7f;  // local header offset past the central directory
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); },
                            {"local header", "missing or corrupt"});
  }
  {
    auto bytes = good;
    bytes[cd + 27] = 0x40;  // uncompressed size 1 GiB from a few hundred bytes
    expect_error<FileError>([&] { udil::parse_npz(bytes, "z.npz"); }, {"impossible for deflate"});
  }
  expect_error<FileError>([&] { udil::parse_npz(std::vector<unsigned char>(100, 'x'), "x.npz"); },
                          {"x.npz: no end-of-central-directory record"});
}

TEST(Npz, MembersMustBeNpyArrays) {
  const auto text = udil::detail::encode_zip({{"readme.txt", {'h', 'i'}}}, true);
  expect_error<FileError>([&] { udil::parse_npz(text, "t.npz"); },
                          {"member 'readme.txt' is not an .npy array"});
  const auto twice = udil::detail::encode_zip(
      {{"a.npy", udil::encode_npy(NpyArray::from_eigen(Eigen::VectorXd::Ones(2)))},
       {"a.npy", udil::encode_npy(NpyArray::from_eigen(Eigen::VectorXd::Ones(2)))}},
      false);
  expect_error<FileError>([&] { udil::parse_npz(twice, "t.npz"); }, {"appears twice"});
  const auto junk =
      udil::detail::encode_zip({{"a.npy", {'n', 'o', 'p', 'e', 0, 0, 0, 0, 0, 0, 0}}}, true);
  expect_error<FileError>([&] { udil::parse_npz(junk, "t.npz"); },
                          {"t.npz: member 'a.npy': bad magic"});
}

TEST(Npz, FilesRoundTripAtomically) {
  udil::test::TempDir dir;
  const std::string path = dir.file("a.npz");
  udil::write_npz(path, sample());
  EXPECT_EQ(udil::read_npz(path), sample());
  NpzArchive bad = sample();
  bad["bad"].shape = {5};  // data does not match the shape: encoding fails before any write
  expect_error<udil::InvalidArgument>([&] { udil::write_npz(path, bad); }, {"need 40"});
  EXPECT_EQ(udil::read_npz(path), sample());
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.npz"});  // no temporary file left behind
  expect_error<FileError>([&] { udil::write_npz(dir.file("no/such/dir.npz"), sample()); },
                          {"no/such/dir.npz", "cannot create temporary file"});
}

}  // namespace
