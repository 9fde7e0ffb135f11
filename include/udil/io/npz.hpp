#pragma once
/// @file
/// A named set of numpy arrays in the .npz format of `np.savez` / `np.savez_compressed`: a zip
/// archive whose members `<name>.npy` are .npy files, stored or deflate-compressed. Malformed input
/// throws `udil::FileError` naming the file, the member and the problem.

#include <udil/core/errors.hpp>
#include <udil/io/detail/bytes.hpp>
#include <udil/io/detail/zip.hpp>
#include <udil/io/npy.hpp>

#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace udil {

/// The arrays of an .npz file by name (the member name without ".npy", as `np.load` shows them).
using NpzArchive = std::map<std::string, NpyArray>;

namespace detail {

/// The array name of member `z` (its name without ".npy"), or "" for a directory entry to skip.
inline std::string npz_key(const ZipEntry& z, const std::string& path) {
  if (!z.name.empty() && z.name.back() == '/' && z.uncompressed_size == 0) return {};
  if (z.name.size() <= 4 || z.name.compare(z.name.size() - 4, 4, ".npy") != 0)
    throw FileError(path,
                    "member '" + z.name + "' is not an .npy array (its name must end in .npy)");
  return z.name.substr(0, z.name.size() - 4);
}

/// The arrays of an .npz file as views into `bytes` (stored members) or into `inflated` (deflated
/// ones), so a large array is never copied; the same checks as parse_npz.
inline std::map<std::string, NpyView> parse_npz_views(ByteView bytes, const std::string& path,
                                                      std::deque<Bytes>& inflated) {
  std::map<std::string, NpyView> views;
  for (const ZipEntry& z : list_zip(bytes, path)) {
    const std::string key = npz_key(z, path);
    if (key.empty()) continue;
    if (views.count(key) != 0) throw FileError(path, "member '" + z.name + "' appears twice");
    inflated.emplace_back();
    views.emplace(key,
                  parse_npy_view(zip_member_bytes(bytes, z, path, inflated.back()), path, z.name));
  }
  return views;
}

}  // namespace detail

/// Parses the bytes of an .npz file; `path` names it in error messages. Directory entries are
/// skipped; a member that is not `<name>.npy`, or a duplicate name, is an error.
inline NpzArchive parse_npz(detail::ByteView bytes, const std::string& path) {
  NpzArchive arrays;
  for (const detail::ZipEntry& z : detail::list_zip(bytes, path)) {
    const std::string key = detail::npz_key(z, path);
    if (key.empty()) continue;
    if (arrays.count(key) != 0) throw FileError(path, "member '" + z.name + "' appears twice");
    detail::Bytes inflated;
    const detail::ByteView member = detail::zip_member_bytes(bytes, z, path, inflated);
    arrays.emplace(key, inflated.empty() ? parse_npy(member, path, z.name)
                                         : parse_npy(std::move(inflated), path, z.name));
  }
  return arrays;
}

/// The bytes of an .npz file holding `arrays` (members deflated when `compress`, else stored),
/// readable by `np.load`. Throws InvalidArgument for an empty name or an inconsistent array.
inline detail::Bytes encode_npz(const NpzArchive& arrays, bool compress = true) {
  std::vector<detail::ZipInput> members;
  members.reserve(arrays.size());
  for (const auto& [name, array] : arrays) {
    if (name.empty()) throw InvalidArgument("udil::encode_npz: an array name is empty");
    members.push_back({name + ".npy", encode_npy(array)});
  }
  return detail::encode_zip(members, compress);
}

/// Reads the .npz file at `path`.
inline NpzArchive read_npz(const std::string& path) {
  return parse_npz(detail::read_file(path).view(), path);
}

/// Writes `arrays` to the .npz file at `path` atomically (an existing file is replaced whole or
/// left untouched).
inline void write_npz(const std::string& path, const NpzArchive& arrays, bool compress = true) {
  detail::write_file_atomically(path, encode_npz(arrays, compress));
}

}  // namespace udil
