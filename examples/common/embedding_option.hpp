#pragma once
/// @file
/// `--embedding elbow|all|N`: how many of the expert's dimensions the task-relevant embedding
/// keeps, the same flag in every program that finds one.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <string>

#include <udil/embedding/embedding_options.hpp>

namespace udil::examples {

/// Sets `options.size` (and `top_d`) from `choice`: elbow (the paper), all, or a positive number d
/// (the d dimensions of highest MI). False, with `options` unchanged, for anything else.
[[nodiscard]] inline bool set_embedding_size(EmbeddingOptions& options, const std::string& choice) {
  if (choice == "elbow" || choice == "all") {
    options.size = choice == "elbow" ? EmbeddingSize::elbow : EmbeddingSize::all;
    return true;
  }
  // Digits only (no sign, space or suffix), and few enough that std::stoi cannot overflow.
  const bool digits =
      !choice.empty() && choice.size() <= 9 &&
      std::all_of(choice.begin(), choice.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int d = digits ? std::stoi(choice) : 0;
  if (d < 1) return false;
  options.size = EmbeddingSize::top_d;
  options.top_d = d;
  return true;
}

/// The command-line name of `options`' size (the inverse of set_embedding_size).
inline std::string embedding_size_name(const EmbeddingOptions& options) {
  switch (options.size) {
    case EmbeddingSize::all:
      return "all";
    case EmbeddingSize::top_d:
      return std::to_string(options.top_d);
    case EmbeddingSize::elbow:
      break;
  }
  return "elbow";
}

/// Adds --embedding to `app`, parsed into `options`.
inline CLI::Option* add_embedding_option(CLI::App& app, EmbeddingOptions& options) {
  return app
      .add_option_function<std::string>(
          "--embedding",
          [&options](const std::string& choice) {
            if (set_embedding_size(options, choice)) return;
            const std::string why = "is not elbow, all or a positive number of dimensions";
            throw CLI::ValidationError("--embedding", "'" + choice + "' " + why);
          },
          "expert dimensions the embedding keeps: elbow (the paper), a number d (the d of "
          "highest MI) or all")
      ->default_str(embedding_size_name(options));
}

}  // namespace udil::examples
