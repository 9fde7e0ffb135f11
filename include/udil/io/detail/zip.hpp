#pragma once
/// @file
/// The subset of the zip container that .npz files use: members stored or deflate-compressed,
/// found through the central directory. Every offset and size is checked against the bytes
/// present; zip64 archives (over 4 GiB or 65535 members), encryption, split archives and other
/// compression methods are rejected with a message saying so. Writing is deterministic (fixed
/// timestamps), so the same arrays give the same file bit for bit.

#include <udil/core/errors.hpp>
#include <udil/io/detail/bytes.hpp>

#include <zlib.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace udil::detail {

/// One member of a zip archive, as found in its central directory.
struct ZipEntry {
  std::string name;                     ///< The member's file name.
  std::uint16_t method = 0;             ///< 0 stored, 8 deflate.
  std::uint32_t crc = 0;                ///< CRC-32 of the uncompressed bytes.
  std::uint64_t compressed_size = 0;    ///< Bytes in the archive.
  std::uint64_t uncompressed_size = 0;  ///< Bytes after inflating.
  std::uint64_t data_offset = 0;        ///< Where the member's (compressed) bytes start.
};

inline constexpr std::uint32_t zip_local_signature = 0x04034b50;
inline constexpr std::uint32_t zip_central_signature = 0x02014b50;
inline constexpr std::uint32_t zip_end_signature = 0x06054b50;
/// Deflate cannot expand data by more than about 1032:1; a header claiming more is corrupt.
inline constexpr std::uint64_t deflate_max_ratio = 1032;

/// The members of the zip archive `bytes` (read from `path`, named in errors).
inline std::vector<ZipEntry> list_zip(ByteView bytes, const std::string& path) {
  const std::uint64_t size = bytes.size();
  if (size < 22)
    throw FileError(path,
                    "truncated: " + std::to_string(size) + " bytes is too short for a zip archive");
  // The end-of-central-directory record: the last signature whose comment ends inside the file.
  std::uint64_t end = size;
  const std::uint64_t lowest = size >= 22 + 65535 ? size - 22 - 65535 : 0;
  for (std::uint64_t pos = size - 22 + 1; pos-- > lowest;) {
    if (load_le32(&bytes[pos]) == zip_end_signature &&
        pos + 22 + load_le16(&bytes[pos + 20]) <= size) {
      end = pos;
      break;
    }
  }
  if (end == size)
    throw FileError(path, "no end-of-central-directory record: truncated, or not a zip archive");
  const unsigned char* e = &bytes[end];
  const std::uint16_t disk = load_le16(e + 4), cd_disk = load_le16(e + 6);
  const std::uint16_t entries_here = load_le16(e + 8), entries = load_le16(e + 10);
  const std::uint32_t cd_size = load_le32(e + 12), cd_offset = load_le32(e + 16);
  if (entries == 0xFFFF || cd_size == 0xFFFFFFFF || cd_offset == 0xFFFFFFFF)
    throw FileError(path, "zip64 archives (over 4 GiB or 65535 members) are not supported");
  if (disk != 0 || cd_disk != 0 || entries_here != entries)
    throw FileError(path, "split (multi-disk) zip archives are not supported");
  if (!in_range(cd_offset, cd_size, end))
    throw FileError(path, "the central directory (offset " + std::to_string(cd_offset) + ", " +
                              std::to_string(cd_size) +
                              " bytes) lies outside the file: truncated or corrupt");

  std::vector<ZipEntry> list;
  list.reserve(entries);
  std::uint64_t pos = cd_offset;
  const std::uint64_t cd_end = std::uint64_t{cd_offset} + cd_size;
  for (unsigned i = 0; i < entries; ++i) {
    const std::string where = "central directory entry " + std::to_string(i);
    if (!in_range(pos, 46, cd_end) || load_le32(&bytes[pos]) != zip_central_signature)
      throw FileError(path, where + " is missing or corrupt");
    const unsigned char* c = &bytes[pos];
    ZipEntry z;
    const std::uint16_t flags = load_le16(c + 8);
    z.method = load_le16(c + 10);
    z.crc = load_le32(c + 16);
    z.compressed_size = load_le32(c + 20);
    z.uncompressed_size = load_le32(c + 24);
    const std::uint16_t name_len = load_le16(c + 28), extra_len = load_le16(c + 30),
                        comment_len = load_le16(c + 32);
    std::uint64_t local = load_le32(c + 42);
    if (!in_range(pos + 46, std::uint64_t{name_len} + extra_len + comment_len, cd_end))
      throw FileError(path, where + " runs past the end of the central directory");
    z.name.assign(reinterpret_cast<const char*>(c + 46), name_len);
    const std::string member = "member '" + z.name + "'";
    // A zip64 extra field replaces exactly the 32-bit fields that hold 0xFFFFFFFF, in this order.
    if (z.uncompressed_size == 0xFFFFFFFF || z.compressed_size == 0xFFFFFFFF ||
        local == 0xFFFFFFFF) {
      const unsigned char* x = c + 46 + name_len;
      const unsigned char* x_end = x + extra_len;
      bool found = false;
      while (x_end - x >= 4) {
        const std::uint16_t id = load_le16(x), len = load_le16(x + 2);
        if (x_end - x - 4 < len) break;
        if (id == 0x0001) {
          const unsigned char* v = x + 4;
          const unsigned char* v_end = v + len;
          const auto take = [&](std::uint64_t& field) {
            if (field != 0xFFFFFFFF) return true;
            if (v_end - v < 8) return false;
            field = load_le64(v);
            v += 8;
            return true;
          };
          found = take(z.uncompressed_size) && take(z.compressed_size) && take(local);
          break;
        }
        x += 4 + len;
      }
      if (!found)
        throw FileError(path, member + ": sizes marked as zip64 but no valid zip64 extra field");
    }
    if (flags & 0x0041)
      throw FileError(path, member + " is encrypted; encryption is not supported");
    if (z.method != 0 && z.method != 8)
      throw FileError(path, member + " uses compression method " + std::to_string(z.method) +
                                "; only stored (0) and deflate (8) are supported");
    if (!in_range(local, 30, cd_offset) || load_le32(&bytes[local]) != zip_local_signature)
      throw FileError(path, member + ": local header (offset " + std::to_string(local) +
                                ") is missing or corrupt");
    const std::uint16_t local_name_len = load_le16(&bytes[local + 26]),
                        local_extra_len = load_le16(&bytes[local + 28]);
    z.data_offset = local + 30 + local_name_len + local_extra_len;
    if (!in_range(local + 30, local_name_len, cd_offset) ||
        std::string_view(reinterpret_cast<const char*>(&bytes[local + 30]), local_name_len) !=
            z.name)
      throw FileError(path, member + ": the local header names a different member");
    if (!in_range(z.data_offset, z.compressed_size, cd_offset))
      throw FileError(
          path, member + ": its " + std::to_string(z.compressed_size) +
                    " bytes of data run past the start of the central directory (truncated?)");
    if (z.method == 0 && z.compressed_size != z.uncompressed_size)
      throw FileError(path, member + " is stored but its sizes differ (" +
                                std::to_string(z.compressed_size) + " vs " +
                                std::to_string(z.uncompressed_size) + ")");
    if (z.method == 8 && z.uncompressed_size > deflate_max_ratio * z.compressed_size + 64)
      throw FileError(path, member + " claims " + std::to_string(z.uncompressed_size) +
                                " bytes from " + std::to_string(z.compressed_size) +
                                " compressed: impossible for deflate");
    list.push_back(std::move(z));
    pos += 46 + std::uint64_t{name_len} + extra_len + comment_len;
  }
  return list;
}

/// CRC-32 of `data` (zlib's, in chunks its 32-bit length accepts).
inline std::uint32_t crc32_of(ByteView data) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  const unsigned char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(left, UINT_MAX));
    crc = ::crc32(crc, p, chunk);
    p += chunk;
    left -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

/// The uncompressed bytes of member `z`, CRC-checked: a view into `bytes` for a stored member
/// (no copy), or into `storage`, which receives the inflated bytes of a deflated one.
inline ByteView zip_member_bytes(ByteView bytes, const ZipEntry& z, const std::string& path,
                                 Bytes& storage) {
  const std::string member = "member '" + z.name + "'";
  const ByteView packed = bytes.subspan(static_cast<std::size_t>(z.data_offset),
                                        static_cast<std::size_t>(z.compressed_size));
  if (z.method == 0) {
    if (crc32_of(packed) != z.crc)
      throw FileError(path, member + ": CRC-32 mismatch (corrupt data)");
    return packed;
  }
  Bytes& out = storage;
  out.resize(static_cast<std::size_t>(z.uncompressed_size));
  z_stream s{};
  if (inflateInit2(&s, -MAX_WBITS) != Z_OK)
    throw FileError(path, member + ": zlib failed to initialise");
  std::size_t in_left = packed.size(), out_left = out.size();
  s.next_in = const_cast<Bytef*>(packed.data());
  s.next_out = out.data();
  int rc = Z_OK;
  while (rc == Z_OK) {
    // Feed at most 1 GiB per call: zlib's counters are 32-bit.
    const auto in_chunk = static_cast<uInt>(std::min<std::size_t>(in_left, 1u << 30));
    const auto out_chunk = static_cast<uInt>(std::min<std::size_t>(out_left, 1u << 30));
    s.avail_in = in_chunk;
    s.avail_out = out_chunk;
    rc = inflate(&s, Z_NO_FLUSH);
    in_left -= in_chunk - s.avail_in;
    out_left -= out_chunk - s.avail_out;
    if (rc == Z_OK && s.avail_out == out_chunk && s.avail_in == in_chunk)
      rc = Z_BUF_ERROR;  // no progress
  }
  inflateEnd(&s);
  if (rc != Z_STREAM_END) {
    std::string why =
        rc == Z_DATA_ERROR ? "corrupt deflate data" : "the deflate stream ends early or runs long";
    throw FileError(path, member + ": " + why);
  }
  if (out_left != 0)
    throw FileError(path, member + ": inflates to " + std::to_string(out.size() - out_left) +
                              " bytes, the directory says " + std::to_string(out.size()));
  if (crc32_of(out) != z.crc) throw FileError(path, member + ": CRC-32 mismatch (corrupt data)");
  return out;
}

/// A member to write: its name and uncompressed bytes.
struct ZipInput {
  std::string name;  ///< File name inside the archive.
  Bytes data;        ///< Uncompressed content.
};

/// The bytes of a zip archive holding `members`, each deflated (zlib's default level) when
/// `compress`, else stored. Throws InvalidArgument when the archive would need zip64.
inline Bytes encode_zip(const std::vector<ZipInput>& members, bool compress) {
  if (members.size() >= 0xFFFF)
    throw InvalidArgument("udil: too many members for a zip archive without zip64");
  Bytes out, central;
  std::size_t expected = 22;  // stored size: the usual upper bound, so `out` grows at most once
  for (const ZipInput& m : members) expected += 76 + 2 * m.name.size() + m.data.size();
  out.reserve(expected);
  const auto too_big = [](std::uint64_t v) { return v >= 0xFFFFFFFFu; };
  for (const ZipInput& m : members) {
    if (m.name.empty() || m.name.size() > 0xFFFF)
      throw InvalidArgument("udil: a zip member name must have 1 to 65535 bytes");
    Bytes packed;
    const ByteView raw(m.data);
    if (compress) {
      z_stream s{};
      if (deflateInit2(&s, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) !=
          Z_OK)
        throw InvalidArgument("udil: zlib failed to initialise deflate");
      packed.resize(deflateBound(&s, static_cast<uLong>(raw.size())));
      s.next_in = const_cast<Bytef*>(raw.data());
      s.avail_in = static_cast<uInt>(raw.size());
      s.next_out = packed.data();
      s.avail_out = static_cast<uInt>(packed.size());
      const int rc = too_big(raw.size()) ? Z_BUF_ERROR : deflate(&s, Z_FINISH);
      packed.resize(s.total_out);
      deflateEnd(&s);
      if (rc != Z_STREAM_END)
        throw InvalidArgument("udil: member '" + m.name + "' could not be deflated");
    }
    const ByteView body = compress ? ByteView(packed) : raw;
    const std::uint64_t offset = out.size();
    if (too_big(raw.size()) || too_big(body.size()) ||
        too_big(offset + 30 + m.name.size() + body.size()))
      throw InvalidArgument("udil: member '" + m.name +
                            "' makes the archive larger than 4 GiB (zip64 is not written)");
    const std::uint32_t crc = crc32_of(raw);
    const bool utf8 = std::any_of(m.name.begin(), m.name.end(),
                                  [](char ch) { return static_cast<unsigned char>(ch) >= 0x80; });
    const auto common = [&](Bytes& b) {   // the fields local and central headers share
      append_le16(b, 20);                 // version needed: deflate
      append_le16(b, utf8 ? 0x0800 : 0);  // flags: UTF-8 names
      append_le16(b, compress ? 8 : 0);
      append_le16(b, 0);       // time 00:00:00
      append_le16(b, 0x0021);  // date 1980-01-01 (fixed, for reproducible files)
      append_le32(b, crc);
      append_le32(b, static_cast<std::uint32_t>(body.size()));
      append_le32(b, static_cast<std::uint32_t>(raw.size()));
      append_le16(b, static_cast<std::uint16_t>(m.name.size()));
      append_le16(b, 0);  // extra length
    };
    append_le32(out, zip_local_signature);
    common(out);
    out.insert(out.end(), m.name.begin(), m.name.end());
    out.insert(out.end(), body.begin(), body.end());

    append_le32(central, zip_central_signature);
    append_le16(central, 0x0314);  // made by: Unix, zip 2.0
    common(central);
    append_le16(central, 0);            // comment length
    append_le16(central, 0);            // disk
    append_le16(central, 0);            // internal attributes
    append_le32(central, 0644u << 16);  // external attributes: rw-r--r--
    append_le32(central, static_cast<std::uint32_t>(offset));
    central.insert(central.end(), m.name.begin(), m.name.end());
  }
  const std::uint64_t cd_offset = out.size();
  if (too_big(cd_offset + central.size()))
    throw InvalidArgument("udil: the archive would be larger than 4 GiB");
  out.insert(out.end(), central.begin(), central.end());
  append_le32(out, zip_end_signature);
  append_le16(out, 0);
  append_le16(out, 0);
  append_le16(out, static_cast<std::uint16_t>(members.size()));
  append_le16(out, static_cast<std::uint16_t>(members.size()));
  append_le32(out, static_cast<std::uint32_t>(central.size()));
  append_le32(out, static_cast<std::uint32_t>(cd_offset));
  append_le16(out, 0);  // comment length
  return out;
}

}  // namespace udil::detail
