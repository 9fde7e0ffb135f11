#pragma once
/// @file
/// Checkpoints: a named set of float/double matrices and unsigned integers in one binary file,
/// written atomically (temporary file, flush to disk, rename) and verified by a CRC-32 on load.
/// Format (little endian), version 1:
///   "UDILCKPT" | u32 version | u32 entry count |
///   per entry: u32 name length | name bytes | u8 type (1 f32, 2 f64, 3 u64) |
///              u64 rows | u64 cols | rows*cols values, column-major |
///   u32 CRC-32 (zlib) of every preceding byte.

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>

#include <zlib.h>
#include <Eigen/Core>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace udil {

/// A named collection of matrices and integers, saved and loaded as one verified file.
class Checkpoint {
 public:
  /// Element type of an entry, as stored in the file.
  enum class Type : std::uint8_t { f32 = 1, f64 = 2, u64 = 3 };

  /// The format version this code writes and reads.
  static constexpr std::uint32_t version = 1;

  /// Store a float or double matrix (or vector) under `name`, replacing any previous entry.
  template <class Derived>
  void put(const std::string& name, const Eigen::MatrixBase<Derived>& value) {
    using Scalar = typename Derived::Scalar;
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "udil::Checkpoint stores float or double matrices only.");
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> plain = value;
    Entry e;
    e.type = std::is_same_v<Scalar, float> ? Type::f32 : Type::f64;
    e.rows = static_cast<std::uint64_t>(plain.rows());
    e.cols = static_cast<std::uint64_t>(plain.cols());
    e.bytes.resize(static_cast<std::size_t>(plain.size()) * sizeof(Scalar));
    if (!e.bytes.empty()) std::memcpy(e.bytes.data(), plain.data(), e.bytes.size());
    entries_[name] = std::move(e);
  }

  /// Store unsigned integers under `name` (a column of u64).
  void put_integers(const std::string& name, const std::vector<std::uint64_t>& values) {
    Entry e;
    e.type = Type::u64;
    e.rows = values.size();
    e.cols = 1;
    e.bytes.resize(values.size() * sizeof(std::uint64_t));
    if (!e.bytes.empty()) std::memcpy(e.bytes.data(), values.data(), e.bytes.size());
    entries_[name] = std::move(e);
  }

  /// Store one unsigned integer under `name`.
  void put_integer(const std::string& name, std::uint64_t value) { put_integers(name, {value}); }

  /// Store a generator's complete state under `name`.
  void put_rng(const std::string& name, const Rng& rng) {
    const Rng::State s = rng.state();
    put_integers(name,
                 {s.words[0], s.words[1], s.words[2], s.words[3],
                  std::bit_cast<std::uint64_t>(s.spare_normal), s.has_spare_normal ? 1u : 0u});
  }

  /// Whether an entry called `name` exists.
  bool contains(const std::string& name) const { return entries_.count(name) != 0; }

  /// The matrix stored under `name`; its element type must be `Scalar`.
  template <class Scalar>
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> matrix(const std::string& name) const {
    const Entry& e = find(name, std::is_same_v<Scalar, float> ? Type::f32 : Type::f64);
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> out(static_cast<Eigen::Index>(e.rows),
                                                              static_cast<Eigen::Index>(e.cols));
    if (!e.bytes.empty()) std::memcpy(out.data(), e.bytes.data(), e.bytes.size());
    return out;
  }

  /// Copy the matrix under `name` into `out`, which must already have the stored shape.
  template <class Derived>
  void get(const std::string& name, Eigen::DenseBase<Derived>& out) const {
    using Scalar = typename Derived::Scalar;
    const auto m = matrix<Scalar>(name);
    if (m.rows() != out.rows() || m.cols() != out.cols())
      throw FileError(source_, "checkpoint entry '" + name + "' has shape " +
                                   shape(m.rows(), m.cols()) + ", expected " +
                                   shape(out.rows(), out.cols()));
    out = m;
  }
  /// Overload for temporaries such as `Eigen::Map`.
  template <class Derived>
  void get(const std::string& name, Eigen::DenseBase<Derived>&& out) const {
    get(name, out);
  }

  /// The integers stored under `name`.
  std::vector<std::uint64_t> integers(const std::string& name) const {
    const Entry& e = find(name, Type::u64);
    std::vector<std::uint64_t> out(e.rows * e.cols);
    if (!out.empty()) std::memcpy(out.data(), e.bytes.data(), e.bytes.size());
    return out;
  }

  /// The single integer stored under `name`.
  std::uint64_t integer(const std::string& name) const {
    const auto v = integers(name);
    if (v.size() != 1)
      throw FileError(source_, "checkpoint entry '" + name + "' holds " + std::to_string(v.size()) +
                                   " integers, expected 1");
    return v[0];
  }

  /// Restore a generator stored by `put_rng`.
  void get_rng(const std::string& name, Rng& rng) const {
    const auto v = integers(name);
    if (v.size() != 6)
      throw FileError(source_, "checkpoint entry '" + name + "' is not a generator state");
    rng.set_state({{v[0], v[1], v[2], v[3]}, std::bit_cast<double>(v[4]), v[5] != 0});
  }

  /// Write the file atomically: a temporary file next to `path` is written, flushed to disk and
  /// renamed over `path`, so a crash leaves either the old or the new checkpoint, never half of
  /// one.
  void save(const std::string& path) const {
    const std::vector<unsigned char> bytes = serialise();
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) throw FileError(tmp, "cannot open for writing");
    const bool written =
        std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
#if defined(__unix__) || defined(__APPLE__)
    const bool synced = written && ::fsync(::fileno(f)) == 0;
#else
    const bool synced = written;
#endif
    if (std::fclose(f) != 0 || !synced) {
      std::remove(tmp.c_str());
      throw FileError(tmp, "write failed (disk full?)");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      std::remove(tmp.c_str());
      throw FileError(path, "cannot rename the temporary file " + tmp + " onto it");
    }
  }

  /// Read and verify a file written by `save`.
  static Checkpoint load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path, "cannot open for reading");
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    return parse(bytes, path);
  }

  /// Parse bytes in the file format; `source` names them in error messages.
  static Checkpoint parse(const std::vector<unsigned char>& bytes, const std::string& source) {
    Checkpoint c;
    c.source_ = source;
    if (bytes.size() < 8 + 4 + 4 + 4 || std::memcmp(bytes.data(), magic, 8) != 0)
      throw FileError(source, "not a udil checkpoint (bad magic or too short)");
    const std::size_t body = bytes.size() - 4;
    std::uint32_t stored_crc = 0;
    std::memcpy(&stored_crc, bytes.data() + body, 4);
    if (stored_crc != crc(bytes.data(), body))
      throw FileError(source, "checksum mismatch: the file is damaged or truncated");
    std::size_t pos = 8;
    const auto take = [&](void* dst, std::size_t n) {
      if (pos + n > body) throw FileError(source, "truncated entry at byte " + std::to_string(pos));
      std::memcpy(dst, bytes.data() + pos, n);
      pos += n;
    };
    std::uint32_t file_version = 0, count = 0;
    take(&file_version, 4);
    if (file_version != version)
      throw FileError(source, "checkpoint format version " + std::to_string(file_version) +
                                  " is not supported (this build reads version " +
                                  std::to_string(version) + ")");
    take(&count, 4);
    for (std::uint32_t i = 0; i < count; ++i) {
      std::uint32_t name_length = 0;
      take(&name_length, 4);
      if (name_length > body - pos)
        throw FileError(source, "bad name length in entry " + std::to_string(i));
      std::string name(name_length, '\0');
      take(name.data(), name_length);
      Entry e;
      std::uint8_t type = 0;
      take(&type, 1);
      if (type < 1 || type > 3)
        throw FileError(source, "entry '" + name + "' has unknown type " + std::to_string(type));
      e.type = static_cast<Type>(type);
      take(&e.rows, 8);
      take(&e.cols, 8);
      const std::size_t element = e.type == Type::f32 ? 4 : 8;
      if (e.cols != 0 && e.rows > (body - pos) / element / e.cols)
        throw FileError(source, "entry '" + name + "' claims more data than the file holds");
      e.bytes.resize(e.rows * e.cols * element);
      if (!e.bytes.empty()) take(e.bytes.data(), e.bytes.size());
      c.entries_[name] = std::move(e);
    }
    if (pos != body) throw FileError(source, "trailing bytes after the last entry");
    return c;
  }

  /// The bytes `save` writes.
  std::vector<unsigned char> serialise() const {
    static_assert(
        std::endian::native == std::endian::little,
        "udil::Checkpoint writes little-endian files and supports little-endian hosts only.");
    std::vector<unsigned char> out(magic, magic + 8);
    const auto append = [&](const void* src, std::size_t n) {
      const auto* p = static_cast<const unsigned char*>(src);
      out.insert(out.end(), p, p + n);
    };
    const std::uint32_t v = version;
    const auto count = static_cast<std::uint32_t>(entries_.size());
    append(&v, 4);
    append(&count, 4);
    for (const auto& [name, e] : entries_) {
      const auto name_length = static_cast<std::uint32_t>(name.size());
      append(&name_length, 4);
      append(name.data(), name.size());
      const auto type = static_cast<std::uint8_t>(e.type);
      append(&type, 1);
      append(&e.rows, 8);
      append(&e.cols, 8);
      append(e.bytes.data(), e.bytes.size());
    }
    const std::uint32_t checksum = crc(out.data(), out.size());
    append(&checksum, 4);
    return out;
  }

 private:
  struct Entry {
    Type type = Type::f64;
    std::uint64_t rows = 0;
    std::uint64_t cols = 0;
    std::vector<unsigned char> bytes;
  };

  static constexpr char magic[8] = {'U', 'D', 'I', 'L', 'C', 'K', 'P', 'T'};

  static std::uint32_t crc(const unsigned char* data, std::size_t n) {
    uLong c = crc32(0L, Z_NULL, 0);
    while (n > 0) {  // zlib takes uInt lengths
      const uInt chunk = n > (1u << 30) ? (1u << 30) : static_cast<uInt>(n);
      c = crc32(c, data, chunk);
      data += chunk;
      n -= chunk;
    }
    return static_cast<std::uint32_t>(c);
  }
  static std::string shape(Eigen::Index r, Eigen::Index c) {
    return std::to_string(r) + "x" + std::to_string(c);
  }
  const Entry& find(const std::string& name, Type type) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) throw FileError(source_, "checkpoint has no entry '" + name + "'");
    if (it->second.type != type)
      throw FileError(source_, "checkpoint entry '" + name + "' has another element type");
    return it->second;
  }

  std::map<std::string, Entry> entries_;
  std::string source_ = "<checkpoint in memory>";
};

}  // namespace udil
