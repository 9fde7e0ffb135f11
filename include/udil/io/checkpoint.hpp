#pragma once
/// @file
/// Checkpoints: a named set of float/double matrices, unsigned integers and texts in one .npz
/// archive (`numpy.load` opens it), written atomically (temporary file, flush to disk, rename).
/// Each matrix is a 2-d Fortran-order float32/float64 array, each integer list a 1-d uint64 array,
/// each text a 1-d uint8 array of its bytes; the array `udil_checkpoint` holds the format version.
/// Loading checks every member's CRC-32 and the archive's structure, so a damaged or truncated file
/// is rejected with its name and the problem.

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/npz.hpp>

#include <Eigen/Core>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace udil {

/// A named collection of matrices and integers, saved and loaded as one verified file.
class Checkpoint {
 public:
  /// The format version this code writes and reads (1 was a udil-specific binary layout).
  static constexpr std::uint64_t version = 2;
  /// The reserved array holding the version, which marks an .npz archive as a checkpoint.
  static constexpr const char* version_entry = "udil_checkpoint";

  /// A checkpoint holding only its format version.
  Checkpoint() { arrays_.emplace(version_entry, version_array()); }

  /// Store a float or double matrix (or vector) under `name`, replacing any previous entry.
  template <class Derived>
  void put(const std::string& name, const Eigen::MatrixBase<Derived>& value) {
    using Scalar = typename Derived::Scalar;
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "udil::Checkpoint stores float or double matrices only.");
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> plain = value;
    NpyArray a;
    a.type = detail::npy_type_of<Scalar>();
    a.shape = {static_cast<std::uint64_t>(plain.rows()), static_cast<std::uint64_t>(plain.cols())};
    a.fortran_order = true;  // Eigen's order: one memcpy each way (NpyArray holds host order)
    a.data.resize(static_cast<std::size_t>(plain.size()) * sizeof(Scalar));
    if (!a.data.empty()) std::memcpy(a.data.data(), plain.data(), a.data.size());
    store(name, std::move(a));
  }

  /// Store unsigned integers under `name` (a 1-d uint64 array).
  void put_integers(const std::string& name, const std::vector<std::uint64_t>& values) {
    NpyArray a;
    a.type = NpyType::uint64;
    a.shape = {values.size()};
    a.data.resize(values.size() * sizeof(std::uint64_t));
    if (!a.data.empty()) std::memcpy(a.data.data(), values.data(), a.data.size());
    store(name, std::move(a));
  }

  /// Store one unsigned integer under `name`.
  void put_integer(const std::string& name, std::uint64_t value) { put_integers(name, {value}); }

  /// Store a text under `name` (its bytes as a 1-d uint8 array).
  void put_text(const std::string& name, const std::string& text) {
    NpyArray a;
    a.type = NpyType::uint8;
    a.shape = {text.size()};
    a.data.resize(text.size());
    if (!text.empty()) std::memcpy(a.data.data(), text.data(), text.size());
    store(name, std::move(a));
  }

  /// Store a generator's complete state under `name`.
  void put_rng(const std::string& name, const Rng& rng) {
    const Rng::State s = rng.state();
    put_integers(name,
                 {s.words[0], s.words[1], s.words[2], s.words[3],
                  std::bit_cast<std::uint64_t>(s.spare_normal), s.has_spare_normal ? 1u : 0u});
  }

  /// What error messages call this checkpoint: its file, or "<checkpoint in memory>".
  const std::string& source() const { return source_; }

  /// Whether an entry called `name` exists.
  bool contains(const std::string& name) const { return arrays_.count(name) != 0; }

  /// The element type of the entry `name`.
  NpyType type_of(const std::string& name) const {
    const auto it = arrays_.find(name);
    if (it == arrays_.end()) throw FileError(source_, "checkpoint has no entry '" + name + "'");
    return it->second.type;
  }

  /// The matrix stored under `name`; its element type must be `Scalar`. A 1-d array is a column.
  template <class Scalar>
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> matrix(const std::string& name) const {
    const NpyArray& a = find(name, detail::npy_type_of<Scalar>());
    if (a.shape.size() > 2)
      throw FileError(source_, "checkpoint entry '" + name + "' has " +
                                   std::to_string(a.shape.size()) + " dimensions, expected 1 or 2");
    return a.to_matrix<Scalar>();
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
    const NpyArray& a = find(name, NpyType::uint64);
    if (a.shape.size() > 1)
      throw FileError(source_, "checkpoint entry '" + name + "' is not a list of integers (" +
                                   std::to_string(a.shape.size()) + " dimensions)");
    std::vector<std::uint64_t> out(a.size());
    if (!out.empty()) std::memcpy(out.data(), a.data.data(), out.size() * sizeof(std::uint64_t));
    return out;
  }

  /// The text stored under `name` by `put_text`.
  std::string text(const std::string& name) const {
    const NpyArray& a = find(name, NpyType::uint8);
    if (a.shape.size() != 1)
      throw FileError(source_, "checkpoint entry '" + name + "' is not a text (" +
                                   std::to_string(a.shape.size()) + " dimensions)");
    return std::string(a.data.begin(), a.data.end());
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

  /// Write the file atomically: a crash leaves either the old or the new checkpoint, never half
  /// of one. Members are stored, not deflated: replay buffers barely compress and deflating
  /// hundreds of megabytes at every checkpoint would cost seconds.
  void save(const std::string& path) const { detail::write_file_atomically(path, serialise()); }

  /// Read and verify a file written by `save`.
  static Checkpoint load(const std::string& path) {
    return parse(detail::read_file(path).view(), path);
  }

  /// Parse the bytes of a checkpoint file; `source` names them in error messages.
  static Checkpoint parse(detail::ByteView bytes, const std::string& source) {
    Checkpoint c;
    c.source_ = source;
    c.arrays_ = parse_npz(bytes, source);
    const auto marker = c.arrays_.find(version_entry);
    if (marker == c.arrays_.end())
      throw FileError(source, std::string("not a udil checkpoint (an .npz archive without the '") +
                                  version_entry + "' array)");
    const std::vector<std::uint64_t> v = c.integers(version_entry);
    if (v.size() != 1 || v[0] != version)
      throw FileError(source, "checkpoint format version " +
                                  (v.size() == 1 ? std::to_string(v[0]) : std::string("?")) +
                                  " is not supported (this build reads version " +
                                  std::to_string(version) + ")");
    return c;
  }

  /// The bytes `save` writes.
  detail::Bytes serialise() const { return encode_npz(arrays_, /*compress=*/false); }

 private:
  static NpyArray version_array() {
    NpyArray v;
    v.type = NpyType::uint64;
    v.shape = {1};
    v.data.resize(sizeof(std::uint64_t));
    std::memcpy(v.data.data(), &version, sizeof(std::uint64_t));
    return v;
  }
  void store(const std::string& name, NpyArray a) {
    if (name.empty() || name == version_entry)
      throw InvalidArgument("udil::Checkpoint: the entry name '" + name + "' is reserved or empty");
    arrays_[name] = std::move(a);
  }
  static std::string shape(Eigen::Index r, Eigen::Index c) {
    return std::to_string(r) + "x" + std::to_string(c);
  }
  const NpyArray& find(const std::string& name, NpyType type) const {
    if (type_of(name) != type)
      throw FileError(source_, "checkpoint entry '" + name + "' holds " +
                                   std::string(npy_type_code(type_of(name))) + ", expected " +
                                   std::string(npy_type_code(type)));
    return arrays_.at(name);
  }

  NpzArchive arrays_;
  std::string source_ = "<checkpoint in memory>";
};

}  // namespace udil
