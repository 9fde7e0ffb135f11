#pragma once
/// @file
/// Byte-level helpers of the io/ module: little-endian fields, range checks, whole-file reads and
/// atomic file writes (temporary file in the same folder, flushed to disk, then renamed).

#include <udil/core/errors.hpp>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace udil::detail {

/// An owned byte buffer.
using Bytes = std::vector<unsigned char>;
/// A read-only view of bytes.
using ByteView = std::span<const unsigned char>;

/// A 16-bit little-endian field at `p`.
inline std::uint16_t load_le16(const unsigned char* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
/// A 32-bit little-endian field at `p`.
inline std::uint32_t load_le32(const unsigned char* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
/// A 64-bit little-endian field at `p`.
inline std::uint64_t load_le64(const unsigned char* p) noexcept {
  return static_cast<std::uint64_t>(load_le32(p)) |
         (static_cast<std::uint64_t>(load_le32(p + 4)) << 32);
}
/// Appends `v` as 16-bit little endian.
inline void append_le16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<unsigned char>(v));
  out.push_back(static_cast<unsigned char>(v >> 8));
}
/// Appends `v` as 32-bit little endian.
inline void append_le32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

/// True when [offset, offset + length) lies inside a buffer of `total` bytes (overflow-safe).
inline bool in_range(std::uint64_t offset, std::uint64_t length, std::uint64_t total) noexcept {
  return offset <= total && length <= total - offset;
}

/// The text of errno value `e`.
inline std::string errno_text(int e) { return std::strerror(e); }

/// The content of a file in memory. Not a std::vector: its bytes are not zeroed before the read
/// overwrites them (for a large file that first pass costs as much as the read).
class FileBuffer {
 public:
  explicit FileBuffer(std::size_t size)
      : bytes_(size ? new unsigned char[size] : nullptr), size_(size) {}
  unsigned char* data() noexcept { return bytes_.get(); }
  std::size_t size() const noexcept { return size_; }
  /// All the bytes.
  ByteView view() const noexcept { return {bytes_.get(), size_}; }

 private:
  std::unique_ptr<unsigned char[]> bytes_;
  std::size_t size_;
};

/// Reads the whole file at `path`; throws FileError when it cannot.
inline FileBuffer read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(path, "cannot open for reading: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw FileError(path, "cannot stat: " + errno_text(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw FileError(path, "not a regular file");
  }
  FileBuffer bytes(static_cast<std::size_t>(st.st_size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      const int e = errno;
      ::close(fd);
      throw FileError(path,
                      got == 0 ? "file shrank while being read" : "read failed: " + errno_text(e));
    }
    done += static_cast<std::size_t>(got);
  }
  ::close(fd);
  return bytes;
}

/// Writes `data` to `path` so that `path` holds either its old content or all of `data`, never a
/// part: the bytes go to a new temporary file in the same folder, are flushed to disk, and the
/// temporary file is renamed over `path`. On failure the temporary file is removed.
inline void write_file_atomically(const std::string& path, ByteView data) {
  static std::atomic<unsigned> counter{0};
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST)
      throw FileError(path, "cannot create temporary file '" + tmp + "': " + errno_text(errno));
  }
  if (fd < 0) throw FileError(path, "cannot find a free temporary file name beside it");
  const auto fail = [&](const std::string& what) {
    const int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw FileError(path, what + ": " + errno_text(e));
  };
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t put = ::write(fd, data.data() + done, data.size() - done);
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) fail("write failed");
    done += static_cast<std::size_t>(put);
  }
  if (::fsync(fd) != 0) fail("flushing to disk failed");
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, "closing failed: " + errno_text(e));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, "cannot replace it with the new content: " + errno_text(e));
  }
}

}  // namespace udil::detail
