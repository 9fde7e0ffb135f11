#pragma once
/// @file
/// The header of an .npy file: a Python dict literal such as
/// `{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }`. Parsed here by a small
/// recursive-descent reader that accepts exactly what numpy writes (and the `3L` integers of old
/// Python 2 files), and rejects everything else with a message saying what it found.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace udil::detail {

/// The three fields of an .npy header.
struct NpyHeaderFields {
  std::string descr;                 ///< e.g. "<f8".
  bool fortran_order = false;        ///< Column-major element order.
  std::vector<std::uint64_t> shape;  ///< Empty for a 0-d array.
};

/// Parses the header text; on failure returns nullopt and sets `error`.
class NpyHeaderParser {
 public:
  explicit NpyHeaderParser(std::string_view text) : text_(text) {}

  std::optional<NpyHeaderFields> parse(std::string& error) {
    NpyHeaderFields fields;
    bool seen_descr = false, seen_order = false, seen_shape = false;
    skip_space();
    if (!eat('{')) return fail(error, "expected '{' at the start of the header");
    for (;;) {
      skip_space();
      if (eat('}')) break;
      std::string key;
      if (!read_string(key)) return fail(error, "expected a quoted key in the header");
      skip_space();
      if (!eat(':')) return fail(error, "expected ':' after key '" + key + "'");
      skip_space();
      if (key == "descr") {
        if (seen_descr) return fail(error, "key 'descr' appears twice");
        seen_descr = true;
        if (peek() == '[')
          return fail(error, "structured dtypes (a list in 'descr') are not supported");
        if (!read_string(fields.descr)) return fail(error, "'descr' must be a quoted type string");
      } else if (key == "fortran_order") {
        if (seen_order) return fail(error, "key 'fortran_order' appears twice");
        seen_order = true;
        if (eat_word("True"))
          fields.fortran_order = true;
        else if (eat_word("False"))
          fields.fortran_order = false;
        else
          return fail(error, "'fortran_order' must be True or False");
      } else if (key == "shape") {
        if (seen_shape) return fail(error, "key 'shape' appears twice");
        seen_shape = true;
        if (!read_shape(fields.shape, error)) return std::nullopt;
      } else {
        return fail(error, "unexpected key '" + key + "' in the header");
      }
      skip_space();
      if (eat(',')) continue;
      skip_space();
      if (eat('}')) break;
      return fail(error, "expected ',' or '}' after the value of '" + key + "'");
    }
    skip_space();
    if (pos_ != text_.size()) return fail(error, "unexpected text after the header dict");
    if (!seen_descr) return fail(error, "the header has no 'descr'");
    if (!seen_order) return fail(error, "the header has no 'fortran_order'");
    if (!seen_shape) return fail(error, "the header has no 'shape'");
    return fields;
  }

 private:
  static std::optional<NpyHeaderFields> fail(std::string& error, std::string message) {
    error = std::move(message);
    return std::nullopt;
  }
  static bool bad(std::string& error, std::string message) {
    error = std::move(message);
    return false;
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  bool eat_word(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  // A '...' or "..." literal without escapes (numpy never writes any in these fields).
  bool read_string(std::string& out) {
    const char quote = peek();
    if (quote != '\'' && quote != '"') return false;
    const std::size_t end = text_.find(quote, pos_ + 1);
    if (end == std::string_view::npos) return false;
    out.assign(text_.substr(pos_ + 1, end - pos_ - 1));
    if (out.find('\\') != std::string::npos) return false;
    pos_ = end + 1;
    return true;
  }
  bool read_shape(std::vector<std::uint64_t>& shape, std::string& error) {
    if (!eat('(')) return bad(error, "'shape' must be a tuple");
    for (;;) {
      skip_space();
      if (eat(')')) return true;
      if (peek() < '0' || peek() > '9')
        return bad(error, "'shape' must hold non-negative integers");
      std::uint64_t value = 0;
      while (peek() >= '0' && peek() <= '9') {
        const auto digit = static_cast<std::uint64_t>(peek() - '0');
        if (value > (max_dimension - digit) / 10)
          return bad(error, "a dimension in 'shape' is larger than 2^40");
        value = value * 10 + digit;
        ++pos_;
      }
      eat('L');
      shape.push_back(value);
      if (shape.size() > max_dims) return bad(error, "'shape' has more than 32 dimensions");
      skip_space();
      if (eat(',')) continue;
      skip_space();
      if (eat(')')) return true;
      return bad(error, "expected ',' or ')' in 'shape'");
    }
  }

  static constexpr std::uint64_t max_dimension = std::uint64_t{1} << 40;
  static constexpr std::size_t max_dims = 32;
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace udil::detail
