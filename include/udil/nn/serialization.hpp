#pragma once
/// @file
/// Parameters on disk: a small versioned binary format with the shape, the scalar type and a
/// CRC-32, so that a wrong or damaged file is rejected with a reason. Layout (little-endian):
///
///   offset  size      field
///   0       8         magic "UDILPRM1"
///   8       4         format version (uint32, currently 1)
///   12      4         scalar size in bytes (uint32: 4 = IEEE float32, 8 = IEEE float64)
///   16      4         shape rank k (uint32)
///   20      8 k       shape entries (int64; an Mlp stores its layer sizes)
///   20+8k   8         parameter count n (uint64)
///   28+8k   s n       parameters (s = scalar size), the flat buffer in order
///   end-4   4         CRC-32 (zlib) of every byte before it (uint32)

#include <zlib.h>

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>
#include <udil/core/errors.hpp>
#include <udil/nn/mlp.hpp>

namespace udil::nn {

static_assert(std::endian::native == std::endian::little,
              "udil::nn parameter files are little-endian; this platform is not");

/// The contents of a parameter file.
template <class Scalar>
struct ParameterFile {
  std::vector<std::int64_t> shape;  ///< what the parameters belong to (an Mlp: its layer sizes)
  Vector<Scalar> parameters;        ///< the flat parameter buffer
};

/// The current version of the parameter file format.
inline constexpr std::uint32_t parameter_format_version = 1;

namespace detail {

inline constexpr char parameter_magic[8] = {'U', 'D', 'I', 'L', 'P', 'R', 'M', '1'};

template <class T>
void append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

inline std::uint32_t crc32_of(const char* data, std::size_t size) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  while (size > 0) {  // zlib takes uInt lengths
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = ::crc32(crc, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    size -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

inline std::string shape_string(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace detail

/// Writes `parameters` with their `shape` to `path` (overwrites). Throws udil::FileError on failure.
template <class Scalar>
void save_parameters(const std::string& path, const std::vector<std::int64_t>& shape,
                     const Eigen::Ref<const Vector<Scalar>>& parameters) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::nn::save_parameters: Scalar must be float or double");
  std::string bytes(detail::parameter_magic, sizeof(detail::parameter_magic));
  detail::append(bytes, parameter_format_version);
  detail::append(bytes, static_cast<std::uint32_t>(sizeof(Scalar)));
  detail::append(bytes, static_cast<std::uint32_t>(shape.size()));
  for (const std::int64_t s : shape) detail::append(bytes, s);
  detail::append(bytes, static_cast<std::uint64_t>(parameters.size()));
  for (Eigen::Index i = 0; i < parameters.size(); ++i) detail::append(bytes, parameters(i));
  detail::append(bytes, detail::crc32_of(bytes.data(), bytes.size()));
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw FileError(path, "cannot open for writing");
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw FileError(path, "write failed");
}

/// Reads a parameter file, checking magic, version, sizes, scalar type and checksum. Throws
/// udil::FileError saying what is wrong.
template <class Scalar>
ParameterFile<Scalar> read_parameters(const std::string& path) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::nn::read_parameters: Scalar must be float or double");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw FileError(path, "cannot open for reading");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  auto need = [&](std::size_t count, const char* what) {
    if (bytes.size() < pos + count)
      throw FileError(path, std::string("truncated: the file ends inside the ") + what + " (at byte " +
                                std::to_string(bytes.size()) + ")");
  };
  auto read = [&]<class T>(T& value, const char* what) {
    need(sizeof(T), what);
    std::memcpy(&value, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
  };
  need(sizeof(detail::parameter_magic), "magic number");
  if (std::memcmp(bytes.data(), detail::parameter_magic, sizeof(detail::parameter_magic)) != 0)
    throw FileError(path, "not a udil parameter file (the first 8 bytes are not \"UDILPRM1\")");
  pos = sizeof(detail::parameter_magic);
  std::uint32_t version = 0, scalar_size = 0, rank = 0;
  read(version, "version");
  if (version != parameter_format_version)
    throw FileError(path, "format version " + std::to_string(version) + " is not supported (this build reads " +
                              std::to_string(parameter_format_version) + ")");
  read(scalar_size, "scalar size");
  read(rank, "shape rank");
  if (rank > 1024) throw FileError(path, "implausible shape rank " + std::to_string(rank) + " (damaged header?)");
  ParameterFile<Scalar> result;
  result.shape.resize(rank);
  for (auto& s : result.shape) read(s, "shape");
  std::uint64_t count = 0;
  read(count, "parameter count");
  if (scalar_size != 4 && scalar_size != 8)
    throw FileError(path, "scalar size " + std::to_string(scalar_size) + " is neither 4 (float32) nor 8 (float64)");
  const std::uint64_t expected = pos + count * scalar_size + 4;
  if (count > bytes.size() || bytes.size() != expected)
    throw FileError(path, "size mismatch: the header announces " + std::to_string(count) + " parameters (" +
                              std::to_string(expected) + " bytes in all) but the file has " +
                              std::to_string(bytes.size()) + " bytes");
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - 4, 4);
  if (detail::crc32_of(bytes.data(), bytes.size() - 4) != stored_crc)
    throw FileError(path, "checksum mismatch: the file is damaged");
  if (scalar_size != sizeof(Scalar))
    throw FileError(path, std::string("holds ") + (scalar_size == 4 ? "float32" : "float64") +
                              " parameters but " + (sizeof(Scalar) == 4 ? "float32" : "float64") +
                              " were requested");
  result.parameters.resize(static_cast<Eigen::Index>(count));
  std::memcpy(result.parameters.data(), bytes.data() + pos, count * sizeof(Scalar));
  return result;
}

/// Reads `path` into `parameters`, requiring the stored shape to equal `expected_shape`.
template <class Scalar>
void load_parameters(const std::string& path, const std::vector<std::int64_t>& expected_shape,
                     Eigen::Ref<Vector<Scalar>> parameters) {
  ParameterFile<Scalar> file = read_parameters<Scalar>(path);
  if (file.shape != expected_shape)
    throw FileError(path, "shape mismatch: the file holds " + detail::shape_string(file.shape) +
                              " but " + detail::shape_string(expected_shape) + " was expected");
  if (file.parameters.size() != parameters.size())
    throw FileError(path, "holds " + std::to_string(file.parameters.size()) + " parameters but the target has " +
                              std::to_string(parameters.size()));
  parameters = file.parameters;
}

/// The shape an Mlp is saved with: its layer sizes.
template <class Scalar>
std::vector<std::int64_t> parameter_shape(const Mlp<Scalar>& network) {
  return {network.config().sizes.begin(), network.config().sizes.end()};
}

/// Saves an Mlp's parameters (shape = its layer sizes).
template <class Scalar>
void save_parameters(const std::string& path, const Mlp<Scalar>& network) {
  save_parameters<Scalar>(path, parameter_shape(network), network.parameters());
}

/// Loads an Mlp's parameters; the file's layer sizes and scalar type must match the network's.
template <class Scalar>
void load_parameters(const std::string& path, Mlp<Scalar>& network) {
  auto parameters = network.parameters();
  load_parameters<Scalar>(path, parameter_shape(network), parameters);
}

}  // namespace udil::nn
