#pragma once
/// @file
/// One numpy array in the .npy format (versions 1.0, 2.0 and 3.0), read and written without
/// Python: element types b1 i1 i2 i4 i8 u1 u2 u4 u8 f4 f8, little or big endian, C or Fortran
/// order, any number of dimensions (up to 32). Malformed input throws `udil::FileError` naming the
/// file (and the .npz member) and the problem.

#include <udil/core/errors.hpp>
#include <udil/io/detail/bytes.hpp>
#include <udil/io/detail/npy_header.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace udil {

/// Element type of an .npy array (numpy's dtype without byte order).
enum class NpyType : std::uint8_t {
  boolean,
  int8,
  int16,
  int32,
  int64,
  uint8,
  uint16,
  uint32,
  uint64,
  float32,
  float64
};

/// Bytes per element of `type`.
constexpr std::size_t npy_item_size(NpyType type) noexcept {
  switch (type) {
    case NpyType::boolean:
    case NpyType::int8:
    case NpyType::uint8:
      return 1;
    case NpyType::int16:
    case NpyType::uint16:
      return 2;
    case NpyType::int32:
    case NpyType::uint32:
    case NpyType::float32:
      return 4;
    default:
      return 8;
  }
}

/// numpy's type code of `type` without the byte-order character, e.g. "f8" for float64.
constexpr std::string_view npy_type_code(NpyType type) noexcept {
  constexpr std::string_view codes[] = {"b1", "i1", "i2", "i4", "i8", "u1",
                                        "u2", "u4", "u8", "f4", "f8"};
  return codes[static_cast<std::size_t>(type)];
}

/// Byte order of the elements in a written file.
enum class ByteOrder : std::uint8_t { little, big };

namespace detail {

/// The NpyType of a C++ element type; other types fail to compile with a sentence.
template <class T>
constexpr NpyType npy_type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return NpyType::boolean;
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return NpyType::int8;
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return NpyType::int16;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return NpyType::int32;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return NpyType::int64;
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return NpyType::uint8;
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return NpyType::uint16;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return NpyType::uint32;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return NpyType::uint64;
  else if constexpr (std::is_same_v<T, float>)
    return NpyType::float32;
  else if constexpr (std::is_same_v<T, double>)
    return NpyType::float64;
  else
    static_assert(sizeof(T) == 0,
                  "udil::NpyArray: the element type must be bool, a fixed-width "
                  "integer (int8_t ... uint64_t), float or double.");
}

/// Calls `f(T{})` with the C++ element type of `type`.
template <class F>
decltype(auto) visit_npy_type(NpyType type, F&& f) {
  switch (type) {
    case NpyType::boolean:
      return f(bool{});
    case NpyType::int8:
      return f(std::int8_t{});
    case NpyType::int16:
      return f(std::int16_t{});
    case NpyType::int32:
      return f(std::int32_t{});
    case NpyType::int64:
      return f(std::int64_t{});
    case NpyType::uint8:
      return f(std::uint8_t{});
    case NpyType::uint16:
      return f(std::uint16_t{});
    case NpyType::uint32:
      return f(std::uint32_t{});
    case NpyType::uint64:
      return f(std::uint64_t{});
    case NpyType::float32:
      return f(float{});
    default:
      return f(double{});
  }
}

/// Reverses the byte order of every `item`-byte element of `data` in place.
inline void swap_bytes(unsigned char* data, std::size_t bytes, std::size_t item) noexcept {
  if (item == 1) return;
  for (std::size_t i = 0; i + item <= bytes; i += item) std::reverse(data + i, data + i + item);
}

/// The product of the non-zero dimensions, or 0 when it exceeds 2^56 elements (so that the byte
/// count, up to 8 bytes per element, cannot overflow 64 bits).
inline std::uint64_t checked_extent(const std::vector<std::uint64_t>& shape) noexcept {
  std::uint64_t n = 1;
  for (const std::uint64_t d : shape) {
    if (d == 0) continue;
    if (n > (std::uint64_t{1} << 56) / d) return 0;
    n *= d;
  }
  return n;
}

}  // namespace detail

/// One n-dimensional numpy array in memory: element type, shape, element order and the elements
/// themselves in this machine's byte order.
struct NpyArray {
  NpyType type = NpyType::float64;   ///< Element type.
  std::vector<std::uint64_t> shape;  ///< numpy's shape; empty for a 0-d array (one element).
  bool fortran_order = false;        ///< Column-major (first index fastest); otherwise C order.
  std::vector<unsigned char> data;   ///< size() elements of npy_item_size(type) bytes each.

  /// The number of elements (the product of the shape; 1 for a 0-d array).
  std::uint64_t size() const noexcept {
    std::uint64_t n = 1;
    for (const std::uint64_t d : shape) n *= d;
    return n;
  }

  /// The elements of `values` as a C-order array: shape (rows,) for a compile-time column vector,
  /// (rows, cols) otherwise; the element type follows the Scalar.
  template <class Derived>
  static NpyArray from_eigen(const Eigen::DenseBase<Derived>& values) {
    using T = typename Derived::Scalar;
    NpyArray a;
    a.type = detail::npy_type_of<T>();
    const auto rows = static_cast<std::uint64_t>(values.rows());
    const auto cols = static_cast<std::uint64_t>(values.cols());
    if constexpr (Derived::ColsAtCompileTime == 1)
      a.shape = {rows};
    else
      a.shape = {rows, cols};
    // eval() is a reference for a plain matrix and a temporary for an expression.
    const auto& plain = values.eval();
    a.data.resize(static_cast<std::size_t>(rows * cols) * sizeof(T));
    unsigned char* out = a.data.data();
    for (Eigen::Index i = 0; i < values.rows(); ++i)
      for (Eigen::Index j = 0; j < values.cols(); ++j, out += sizeof(T)) {
        const T v = plain(i, j);
        std::memcpy(out, &v, sizeof(T));
      }
    return a;
  }

  /// The elements as a matrix of `Scalar` (converted from any element type): a 0-d array gives
  /// 1 x 1, shape (n,) gives n x 1, (r, c) gives r x c, and (r, ...) gives r rows holding the
  /// remaining dimensions flattened in C order.
  template <class Scalar = double>
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> to_matrix() const {
    Eigen::Index rows = 1, cols = 1;
    if (shape.size() == 1) {
      rows = static_cast<Eigen::Index>(shape[0]);
    } else if (shape.size() >= 2) {
      rows = static_cast<Eigen::Index>(shape[0]);
      std::uint64_t rest = 1;
      for (std::size_t i = 1; i < shape.size(); ++i) rest *= shape[i];
      cols = static_cast<Eigen::Index>(rest);
    }
    check_data();
    return detail::visit_npy_type(
        type, [&](auto tag) -> Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> {
          using T = decltype(tag);
          if (shape.size() <= 1 || (shape.size() == 2 && fortran_order))
            return raw<T>(data, rows, cols).template cast<Scalar>();
          if (!fortran_order) return raw<T>(data, cols, rows).transpose().template cast<Scalar>();
          return raw<T>(c_order_data(), cols, rows).transpose().template cast<Scalar>();
        });
  }

  /// All elements as a vector of `Scalar`, in C order (row by row), whatever the shape.
  template <class Scalar = double>
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> to_vector() const {
    check_data();
    const auto n = static_cast<Eigen::Index>(size());
    return detail::visit_npy_type(type, [&](auto tag) -> Eigen::Matrix<Scalar, Eigen::Dynamic, 1> {
      using T = decltype(tag);
      if (!fortran_order || shape.size() <= 1) return raw<T>(data, n, 1).template cast<Scalar>();
      return raw<T>(c_order_data(), n, 1).template cast<Scalar>();
    });
  }

  /// Equal type, shape, order and elements.
  bool operator==(const NpyArray&) const = default;

 private:
  void check_data() const {
    if (!shape.empty() && detail::checked_extent(shape) == 0)
      throw InvalidArgument("udil::NpyArray: the shape has more than 2^56 elements");
    if (static_cast<std::uint64_t>(data.size()) != size() * npy_item_size(type))
      throw InvalidArgument("udil::NpyArray: data holds " + std::to_string(data.size()) +
                            " bytes but the shape and type need " +
                            std::to_string(size() * npy_item_size(type)));
  }
  // The bytes as a column-major rows x cols matrix of T (memcpy: no aliasing or alignment issues).
  template <class T>
  static Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> raw(
      const std::vector<unsigned char>& bytes, Eigen::Index rows, Eigen::Index cols) {
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(rows, cols);
    if (m.size() > 0)
      std::memcpy(m.data(), bytes.data(), static_cast<std::size_t>(m.size()) * sizeof(T));
    return m;
  }
  // The elements of a Fortran-order array rearranged into C order.
  std::vector<unsigned char> c_order_data() const {
    const std::size_t item = npy_item_size(type);
    const std::size_t n = static_cast<std::size_t>(size());
    std::vector<unsigned char> out(data.size());
    const std::size_t dims = shape.size();
    std::vector<std::uint64_t> index(dims, 0), stride(dims, 1);
    for (std::size_t d = 1; d < dims; ++d) stride[d] = stride[d - 1] * shape[d - 1];
    std::uint64_t offset = 0;  // Fortran offset of `index`
    for (std::size_t k = 0; k < n; ++k) {
      std::memcpy(out.data() + k * item, data.data() + offset * item, item);
      for (std::size_t d = dims; d-- > 0;) {  // advance the C-order multi-index
        if (++index[d] < shape[d]) {
          offset += stride[d];
          break;
        }
        offset -= (index[d] - 1) * stride[d];
        index[d] = 0;
      }
    }
    return out;
  }
};

namespace detail {

/// A parsed .npy array whose elements stay where they are (in the file's byte order).
struct NpyView {
  NpyType type = NpyType::float64;   ///< Element type.
  std::vector<std::uint64_t> shape;  ///< numpy's shape.
  bool fortran_order = false;        ///< Column-major element order.
  bool swapped = false;  ///< The elements are in the other byte order than this machine's.
  ByteView data;         ///< The element bytes.
  /// The number of elements.
  std::uint64_t size() const noexcept {
    std::uint64_t n = 1;
    for (const std::uint64_t d : shape) n *= d;
    return n;
  }
};

/// Parses and checks an .npy file without copying its elements (see parse_npy).
inline NpyView parse_npy_view(ByteView bytes, const std::string& path, const std::string& member) {
  const auto fail = [&](const std::string& problem) -> FileError {
    return FileError(path, member.empty() ? problem : "member '" + member + "': " + problem);
  };
  static constexpr unsigned char magic[] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (bytes.size() < 10)
    throw fail("truncated: " + std::to_string(bytes.size()) +
               " bytes, an .npy file has at least 10");
  if (!std::equal(std::begin(magic), std::end(magic), bytes.begin()))
    throw fail("bad magic: not an .npy array (expected \\x93NUMPY)");
  const unsigned major = bytes[6], minor = bytes[7];
  if (major < 1 || major > 3 || minor != 0)
    throw fail("unsupported .npy format version " + std::to_string(major) + "." +
               std::to_string(minor));
  std::uint64_t header_start = 10, header_len = detail::load_le16(&bytes[8]);
  if (major >= 2) {
    if (bytes.size() < 12) throw fail("truncated: the version-2 header length is cut off");
    header_start = 12;
    header_len = detail::load_le32(&bytes[8]);
  }
  if (!detail::in_range(header_start, header_len, bytes.size()))
    throw fail("truncated: the header claims " + std::to_string(header_len) + " bytes, only " +
               std::to_string(bytes.size() - header_start) + " follow");
  const std::string_view text(reinterpret_cast<const char*>(bytes.data() + header_start),
                              static_cast<std::size_t>(header_len));
  std::string error;
  const auto fields = detail::NpyHeaderParser(text).parse(error);
  if (!fields) throw fail("bad header: " + error);

  NpyView a;
  a.fortran_order = fields->fortran_order;
  a.shape = fields->shape;
  const std::string& descr = fields->descr;
  const std::string_view code =
      descr.size() == 3 ? std::string_view(descr).substr(1) : std::string_view{};
  bool found = false;
  for (std::uint8_t t = 0; t <= static_cast<std::uint8_t>(NpyType::float64); ++t)
    if (code == npy_type_code(static_cast<NpyType>(t))) {
      a.type = static_cast<NpyType>(t);
      found = true;
    }
  const char order = descr.empty() ? '\0' : descr[0];
  if (!found || (order != '<' && order != '>' && order != '|' && order != '='))
    throw fail("unsupported dtype '" + descr + "' (udil reads b1, i1-i8, u1-u8, f4, f8)");
  const std::size_t item = npy_item_size(a.type);
  if (order == '|' && item != 1)
    throw fail("dtype '" + descr + "' has no byte order but more than one byte per element");
  const bool swap =
      (order == '>') != (std::endian::native == std::endian::big) && order != '|' && order != '=';

  if (a.shape.size() > 0 && detail::checked_extent(a.shape) == 0)
    throw fail("shape too large: more than 2^56 elements");
  const std::uint64_t need = a.size() * item;
  const std::uint64_t data_start = header_start + header_len;
  const std::uint64_t have = bytes.size() - data_start;
  if (have != need)
    throw fail(std::string(have < need ? "truncated" : "trailing bytes") + ": shape and dtype '" +
               descr + "' need " + std::to_string(need) + " data bytes, the file has " +
               std::to_string(have));
  a.data = bytes.subspan(static_cast<std::size_t>(data_start));
  a.swapped = swap;
  if (a.type == NpyType::boolean)
    for (std::size_t i = 0; i < a.data.size(); ++i)
      if (a.data[i] > 1)
        throw fail("bool element " + std::to_string(i) + " holds byte value " +
                   std::to_string(a.data[i]));
  return a;
}

// parse_npy, taking the element bytes from `owned` (the same bytes as `bytes`) when given, to
// spare a copy of a large array.
inline NpyArray parse_npy_impl(ByteView bytes, const std::string& path, const std::string& member,
                               Bytes* owned) {
  const NpyView view = parse_npy_view(bytes, path, member);
  NpyArray a;
  a.type = view.type;
  a.shape = view.shape;
  a.fortran_order = view.fortran_order;
  if (owned) {
    owned->erase(owned->begin(), owned->begin() + (view.data.data() - bytes.data()));
    a.data = std::move(*owned);
  } else {
    a.data.assign(view.data.begin(), view.data.end());
  }
  if (view.swapped) swap_bytes(a.data.data(), a.data.size(), npy_item_size(a.type));
  return a;
}

/// A view of an in-memory array.
inline NpyView view_of(const NpyArray& a) {
  return {a.type, a.shape, a.fortran_order, false, ByteView(a.data)};
}

}  // namespace detail

/// Parses the bytes of an .npy file. `path` (and `member`, for an .npz member) name the source in
/// error messages; every size and offset is checked against the bytes present.
inline NpyArray parse_npy(detail::ByteView bytes, const std::string& path,
                          const std::string& member = {}) {
  return detail::parse_npy_impl(bytes, path, member, nullptr);
}

/// parse_npy for bytes the caller gives up: the elements are moved out instead of copied.
inline NpyArray parse_npy(detail::Bytes&& bytes, const std::string& path,
                          const std::string& member = {}) {
  return detail::parse_npy_impl(bytes, path, member, &bytes);
}

/// The bytes of an .npy file holding `array` (version 1.0, or 2.0 for very long headers; header
/// padded to 64 bytes like numpy's). Throws InvalidArgument when `array` is inconsistent.
inline detail::Bytes encode_npy(const NpyArray& array, ByteOrder order = ByteOrder::little) {
  const std::size_t item = npy_item_size(array.type);
  if (array.shape.size() > 32 || (!array.shape.empty() && detail::checked_extent(array.shape) == 0))
    throw InvalidArgument(
        "udil::encode_npy: the shape has more than 32 dimensions or 2^56 elements");
  if (static_cast<std::uint64_t>(array.data.size()) != array.size() * item)
    throw InvalidArgument("udil::encode_npy: data holds " + std::to_string(array.data.size()) +
                          " bytes but the shape and type need " +
                          std::to_string(array.size() * item));
  if (array.type == NpyType::boolean &&
      std::any_of(array.data.begin(), array.data.end(), [](unsigned char b) { return b > 1; }))
    throw InvalidArgument("udil::encode_npy: a bool element is neither 0 nor 1");
  const char order_char = item == 1 ? '|' : (order == ByteOrder::little ? '<' : '>');
  std::string header = "{'descr': '";
  header += order_char;
  header += npy_type_code(array.type);
  header += "', 'fortran_order': ";
  header += array.fortran_order ? "True" : "False";
  header += ", 'shape': (";
  for (std::size_t i = 0; i < array.shape.size(); ++i) {
    if (i > 0) header += ", ";
    header += std::to_string(array.shape[i]);
  }
  if (array.shape.size() == 1) header += ",";
  header += "), }";
  const bool v2 = header.size() + 10 + 64 > 65535;  // the padded length must fit 16 bits
  const std::size_t preamble = v2 ? 12 : 10;
  header.append(63 - (preamble + header.size()) % 64, ' ');
  header += '\n';

  // Sized once and filled by memcpy (GCC 12 misreports inserts after reserve as overflows).
  const std::size_t data_start = preamble + header.size();
  detail::Bytes out(data_start + array.data.size());
  static constexpr unsigned char magic[] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  std::memcpy(out.data(), magic, sizeof magic);
  out[6] = v2 ? 2 : 1;
  out[7] = 0;
  for (std::size_t i = 0; i < preamble - 8; ++i)
    out[8 + i] = static_cast<unsigned char>(header.size() >> (8 * i));
  std::memcpy(out.data() + preamble, header.data(), header.size());
  if (!array.data.empty())
    std::memcpy(out.data() + data_start, array.data.data(), array.data.size());
  if ((order == ByteOrder::big) != (std::endian::native == std::endian::big))
    detail::swap_bytes(out.data() + data_start, array.data.size(), item);
  return out;
}

/// Reads the .npy file at `path`.
inline NpyArray read_npy(const std::string& path) {
  return parse_npy(detail::read_file(path).view(), path);
}

/// Writes `array` to the .npy file at `path` atomically (an existing file is replaced whole or
/// left untouched).
inline void write_npy(const std::string& path, const NpyArray& array,
                      ByteOrder order = ByteOrder::little) {
  detail::write_file_atomically(path, encode_npy(array, order));
}

}  // namespace udil
