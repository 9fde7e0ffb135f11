#pragma once
/// @file
/// `--body`, `--expert`, `--learner`: one of an environment family's bodies, checked, with the
/// choices and the default in `--help`. The same option in every program.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace udil::examples {

/// "a, b or c" (the choices as `--help` lists them).
inline std::string either_of(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  return out;
}

/// Adds the option `name` (e.g. "--body"), parsed into `body`, one of `bodies` (plus `extra`, e.g.
/// "all", where a command takes every body at once).
inline CLI::Option* add_body_option(CLI::App& app, const std::string& name, std::string& body,
                                    const std::vector<std::string>& bodies, const std::string& what,
                                    const std::string& extra = "") {
  std::vector<std::string> choices = bodies;
  if (!extra.empty()) choices.push_back(extra);
  return app.add_option(name, body, what + ": " + either_of(choices))
      ->check(CLI::IsMember(choices))
      ->capture_default_str();
}

}  // namespace udil::examples
