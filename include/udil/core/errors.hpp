#pragma once
/// @file
/// The exceptions udil throws for bad input. Each derives from a standard exception so callers can
/// catch them generically; the message always says what was wrong and where.

#include <stdexcept>
#include <string>

namespace udil {

/// A caller passed an argument that cannot be used (wrong dimension, NaN, impossible setting).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A file could not be read or written, or its content is malformed. The message names the file.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem), path_(path) {}
  /// The file the problem was found in.
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// A computation produced a non-finite value (a diverged loss, an exploding network).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace udil
