#pragma once
/// @file
/// `--embedding elbow|all|N`: how many of the expert's dimensions the task-relevant embedding
/// keeps, the same flag in every program that finds one.

#include <CLI/CLI.hpp>

#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>

#include <udil/core/errors.hpp>
#include <udil/embedding/embedding_options.hpp>

namespace udil::examples {

/// Sets `options.size` (and `top_d`) from `choice`: elbow (the paper), all, or a positive number d
/// (the d dimensions of highest MI).
inline void set_embedding_size(EmbeddingOptions& options, const std::string& choice) {
  if (choice == "elbow") {
    options.size = EmbeddingSize::elbow;
    return;
  }
  if (choice == "all") {
    options.size = EmbeddingSize::all;
    return;
  }
  try {
    std::size_t used = 0;
    const int d = std::stoi(choice, &used);
    if (used != choice.size() || d < 1) throw std::invalid_argument(choice);
    options.size = EmbeddingSize::top_d;
    options.top_d = d;
  } catch (const std::exception&) {
    throw InvalidArgument("'" + choice +
                          "' is not elbow, all or a positive number of dimensions");
  }
}

/// The command-line name of `options`' size (the inverse of set_embedding_size).
inline std::string embedding_size_name(const EmbeddingOptions& options) {
  switch (options.size) {
    case EmbeddingSize::all: return "all";
    case EmbeddingSize::top_d: return std::to_string(options.top_d);
    case EmbeddingSize::elbow: break;
  }
  return "elbow";
}

/// Adds --embedding to `app`, parsed into `options`.
inline CLI::Option* add_embedding_option(CLI::App& app, EmbeddingOptions& options) {
  return app
      .add_option_function<std::string>(
          "--embedding",
          [&options](const std::string& choice) {
            try {
              set_embedding_size(options, choice);
            } catch (const InvalidArgument& e) {
              throw CLI::ValidationError("--embedding", e.what());
            }
          },
          "expert dimensions the embedding keeps: elbow (the paper), a number d (the d of "
          "highest MI) or all")
      ->default_str(embedding_size_name(options));
}

}  // namespace udil::examples
