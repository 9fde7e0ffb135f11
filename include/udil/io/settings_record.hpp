#pragma once
/// @file
/// The settings a run was trained under, as ordered "name = value" lines: a learner writes them
/// into its checkpoints and compares them on resume, so that continuing a run under other
/// settings (a mistyped option, another price) is refused or reported instead of happening
/// silently. Numbers are written in their shortest exact form, enums as their underlying value,
/// lists comma-separated, an unset optional as "unset".

#include <udil/core/errors.hpp>

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace udil {

/// An ordered list of named settings with their values as text.
class SettingsRecord {
 public:
  /// Appends `name` (`prefix` + `name`, e.g. "td3." + "discount") with `value`.
  template <class T>
  void add(std::string_view name, const T& value) {
    entries_.emplace_back(prefix_ + std::string(name), format(value));
  }

  /// Appends the settings `config.record(*this)` adds, each name prefixed by `prefix`: how a
  /// configuration records the configurations it holds (e.g. DacConfig's "td3.").
  template <class Config>
  void add_group(std::string_view prefix, const Config& config) {
    const std::string outer = prefix_;
    prefix_ += std::string(prefix);
    config.record(*this);
    prefix_ = outer;
  }

  /// The settings in the order they were added.
  const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }

  /// One "name = value" line per setting.
  std::string text() const {
    std::string out;
    for (const auto& [name, value] : entries_) out += name + " = " + value + "\n";
    return out;
  }

  /// The record `text` wrote; `source` names the text in errors (a malformed line throws
  /// `FileError` with its number).
  static SettingsRecord parse(std::string_view text, const std::string& source) {
    SettingsRecord r;
    std::size_t line = 0;
    while (!text.empty()) {
      ++line;
      const std::size_t end = text.find('\n');
      const std::string_view l = text.substr(0, end);
      text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
      const std::size_t eq = l.find(" = ");
      if (eq == std::string_view::npos || eq == 0)
        throw FileError(source, "settings line " + std::to_string(line) + " is not 'name = value'");
      r.entries_.emplace_back(std::string(l.substr(0, eq)), std::string(l.substr(eq + 3)));
    }
    return r;
  }

  /// How `now` differs from this record, one line per setting: "name: A before, B now", with
  /// "absent" for a setting only one of them has.
  std::vector<std::string> differences(const SettingsRecord& now) const {
    std::vector<std::string> out;
    const auto find = [](const SettingsRecord& r, const std::string& name) -> const std::string* {
      for (const auto& [n, v] : r.entries_)
        if (n == name) return &v;
      return nullptr;
    };
    for (const auto& [name, before] : entries_) {
      const std::string* after = find(now, name);
      if (!after || *after != before)
        out.push_back(name + ": " + before + " before, " + (after ? *after : "absent") + " now");
    }
    for (const auto& [name, after] : now.entries_)
      if (!find(*this, name)) out.push_back(name + ": absent before, " + after + " now");
    return out;
  }

 private:
  static std::string format(bool v) { return v ? "true" : "false"; }
  static std::string format(const std::string& v) { return v; }
  template <class T>
  requires std::is_arithmetic_v<T>
  static std::string format(T v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
  }
  template <class T>
  requires std::is_enum_v<T>
  static std::string format(T v) {
    return format(static_cast<std::int64_t>(static_cast<std::underlying_type_t<T>>(v)));
  }
  template <class T>
  static std::string format(const std::optional<T>& v) {
    return v ? format(*v) : "unset";
  }
  template <class T>
  static std::string format(const std::vector<T>& v) {
    std::string out;
    for (const T& x : v) {
      if (!out.empty()) out += ',';
      out += format(x);
    }
    return out;
  }

  std::vector<std::pair<std::string, std::string>> entries_;
  std::string prefix_;
};

/// What a learner's `load_checkpoint` does when the checkpoint's settings differ from its own.
enum class ChangedSettings {
  refuse,  ///< throw `ChangedSettingsError` listing the differences (the default)
  allow,   ///< continue under the learner's settings and return the differences
};

/// A checkpoint was written under other training settings than those of the learner loading it.
/// Its own type so that a caller can offer the way out (allowing the change) for this refusal
/// only, not for every bad argument met while loading.
class ChangedSettingsError : public InvalidArgument {
 public:
  /// `changes` as `SettingsRecord::differences` lists them, for the checkpoint at `path`.
  ChangedSettingsError(const std::string& path, std::vector<std::string> changes)
      : InvalidArgument(message(path, changes)), path_(path), changes_(std::move(changes)) {}
  /// The checkpoint that was refused.
  const std::string& path() const noexcept { return path_; }
  /// Each changed setting, "name: old before, new now".
  const std::vector<std::string>& changes() const noexcept { return changes_; }

 private:
  static std::string message(const std::string& path, const std::vector<std::string>& changes) {
    std::string m = path + " was written under other settings (";
    for (std::size_t i = 0; i < changes.size(); ++i) {
      if (i > 0) m += "; ";
      m += changes[i];
    }
    return m + "): resume with the checkpoint's settings or allow the change";
  }

  std::string path_;
  std::vector<std::string> changes_;
};

}  // namespace udil
