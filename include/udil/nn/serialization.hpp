#pragma once
/// @file
/// Networks and optimisers on disk, as `Checkpoint` entries (io/checkpoint.hpp: an .npz archive
/// that `numpy.load` opens).
/// - A parameter file is a checkpoint with `shape` (uint64: what the parameters belong to) and the
///   parameters, float32 or float64: an Mlp's as one array per layer l, `layer<l>/weight`
///   (outputs x inputs) and `layer<l>/bias` (outputs x 1), with its layer sizes as the shape;
///   any other flat buffer as `parameters` (n x 1). A wrong or damaged file is rejected with a
///   reason.
/// - An Adam optimiser's state goes into any checkpoint as the entries `<name>.m`, `<name>.v`,
///   `<name>.steps` and `<name>.learning_rate` (which schedules change); every learner that
///   checkpoints an optimiser stores it this way.

#include <udil/core/errors.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/mlp.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace udil::nn {

/// The contents of a parameter file.
template <class Scalar>
struct ParameterFile {
  std::vector<std::int64_t> shape;  ///< what the parameters belong to (an Mlp: its layer sizes)
  Vector<Scalar> parameters;        ///< the flat parameter buffer
};

namespace detail {

inline std::string shape_string(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

inline std::string type_name(NpyType type) {
  if (type == NpyType::float32) return "float32";
  if (type == NpyType::float64) return "float64";
  return std::string(npy_type_code(type));
}

}  // namespace detail

/// Writes `parameters` with their `shape` to `path` (atomically). Throws udil::FileError on
/// failure, InvalidArgument for a negative shape entry.
template <class Scalar>
void save_parameters(const std::string& path, const std::vector<std::int64_t>& shape,
                     const Eigen::Ref<const Vector<Scalar>>& parameters) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::nn::save_parameters: Scalar must be float or double");
  std::vector<std::uint64_t> stored;
  for (const std::int64_t s : shape) {
    if (s < 0)
      throw InvalidArgument("udil::nn::save_parameters: shape " + detail::shape_string(shape) +
                            " has a negative entry");
    stored.push_back(static_cast<std::uint64_t>(s));
  }
  Checkpoint c;
  c.put_integers("shape", stored);
  c.put("parameters", parameters);
  c.save(path);
}

namespace detail {

inline std::string layer_name(std::size_t l, const char* part) {
  return "layer" + std::to_string(l) + "/" + part;
}

// The flat buffer of an Mlp's file (`shape` = its layer sizes): each layer's weights, column by
// column, then its bias, as Mlp::parameters() holds them.
template <class Scalar>
Vector<Scalar> read_layers(const std::string& path, const Checkpoint& c,
                           const std::vector<std::int64_t>& sizes) {
  if (sizes.size() < 2)
    throw FileError(path, "holds layers but its shape " + shape_string(sizes) +
                              " is not an Mlp's layer sizes (2 or more)");
  std::vector<Matrix<Scalar>> parts;
  Eigen::Index total = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const std::pair<const char*, Eigen::Index> layer_parts[] = {{"weight", sizes[l]}, {"bias", 1}};
    for (const auto& [part, cols] : layer_parts) {
      const std::string name = layer_name(l, part);
      if (!c.contains(name)) throw FileError(path, "has no array '" + name + "'");
      Matrix<Scalar> m = c.matrix<Scalar>(name);
      const Eigen::Index rows = sizes[l + 1];
      if (m.rows() != rows || m.cols() != cols)
        throw FileError(path, "'" + name + "' is " + std::to_string(m.rows()) + "x" +
                                  std::to_string(m.cols()) + ", the layer sizes need " +
                                  std::to_string(rows) + "x" + std::to_string(cols));
      total += m.size();
      parts.push_back(std::move(m));
    }
  }
  Vector<Scalar> flat(total);
  Eigen::Index offset = 0;
  for (const Matrix<Scalar>& m : parts) {
    flat.segment(offset, m.size()) = m.reshaped();
    offset += m.size();
  }
  return flat;
}

}  // namespace detail

/// Reads a parameter file (either layout, see the file comment: an Mlp's layers come back as its
/// flat buffer), checking its structure, the checksums and the scalar type. Throws
/// udil::FileError saying what is wrong.
template <class Scalar>
ParameterFile<Scalar> read_parameters(const std::string& path) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::nn::read_parameters: Scalar must be float or double");
  const Checkpoint c = Checkpoint::load(path);
  const std::string first_layer = detail::layer_name(0, "weight");
  const bool layers = c.contains(first_layer);
  if (!c.contains("shape") || !(layers || c.contains("parameters")))
    throw FileError(path,
                    "not a udil parameter file (needs the arrays 'shape' and 'parameters', "
                    "or 'shape' and an Mlp's 'layer0/weight', ...)");
  const NpyType stored = c.type_of(layers ? first_layer : "parameters");
  if (stored != udil::detail::npy_type_of<Scalar>())
    throw FileError(path, "holds " + detail::type_name(stored) + " parameters but " +
                              detail::type_name(udil::detail::npy_type_of<Scalar>()) +
                              " were requested");
  ParameterFile<Scalar> result;
  for (const std::uint64_t s : c.integers("shape")) result.shape.push_back(static_cast<std::int64_t>(s));
  if (layers) {
    result.parameters = detail::read_layers<Scalar>(path, c, result.shape);
    return result;
  }
  const auto p = c.matrix<Scalar>("parameters");
  if (p.cols() != 1)
    throw FileError(path, "'parameters' is " + std::to_string(p.rows()) + "x" +
                              std::to_string(p.cols()) + ", expected a column");
  result.parameters = p.col(0);
  return result;
}

/// Reads `path` into `parameters`, requiring the stored shape to equal `expected_shape`.
template <class Scalar>
void load_parameters(const std::string& path, const std::vector<std::int64_t>& expected_shape,
                     Eigen::Ref<Vector<Scalar>> parameters) {
  ParameterFile<Scalar> file = read_parameters<Scalar>(path);
  if (file.shape != expected_shape)
    throw FileError(path, "shape mismatch: the file holds " + detail::shape_string(file.shape) +
                              " but " + detail::shape_string(expected_shape) + " was expected");
  if (file.parameters.size() != parameters.size())
    throw FileError(path, "holds " + std::to_string(file.parameters.size()) +
                              " parameters but the target has " + std::to_string(parameters.size()));
  parameters = file.parameters;
}

/// The shape an Mlp is saved with: its layer sizes.
template <class Scalar>
std::vector<std::int64_t> parameter_shape(const Mlp<Scalar>& network) {
  return {network.config().sizes.begin(), network.config().sizes.end()};
}

/// Saves an Mlp's parameters, one array per layer (shape = its layer sizes), atomically: numpy
/// sees `layer<l>/weight` and `layer<l>/bias`.
template <class Scalar>
void save_parameters(const std::string& path, const Mlp<Scalar>& network) {
  Checkpoint c;
  std::vector<std::uint64_t> sizes;
  for (const Eigen::Index s : network.config().sizes)
    sizes.push_back(static_cast<std::uint64_t>(s));
  c.put_integers("shape", sizes);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    c.put(detail::layer_name(l, "weight"), network.layer_weights(l));
    c.put(detail::layer_name(l, "bias"), network.layer_bias(l));
  }
  c.save(path);
}

/// Loads an Mlp's parameters; the file's layer sizes and scalar type must match the network's.
template <class Scalar>
void load_parameters(const std::string& path, Mlp<Scalar>& network) {
  auto parameters = network.parameters();
  load_parameters<Scalar>(path, parameter_shape(network), parameters);
}

/// Store `adam`'s state under `name`.
template <class Scalar>
void save_adam_state(Checkpoint& checkpoint, const std::string& name, const Adam<Scalar>& adam) {
  checkpoint.put(name + ".m", adam.first_moment());
  checkpoint.put(name + ".v", adam.second_moment());
  checkpoint.put_integer(name + ".steps", static_cast<std::uint64_t>(adam.step_count()));
  checkpoint.put(name + ".learning_rate", Eigen::Matrix<double, 1, 1>(adam.learning_rate()));
}

/// Restore into `adam` (of the same parameter count) the state stored under `name`; a missing or
/// mis-sized entry throws the checkpoint's `FileError`.
template <class Scalar>
void load_adam_state(const Checkpoint& checkpoint, const std::string& name, Adam<Scalar>& adam) {
  typename Adam<Scalar>::VectorType m(adam.parameter_count()), v(adam.parameter_count());
  checkpoint.get(name + ".m", m);
  checkpoint.get(name + ".v", v);
  adam.set_state(m, v, static_cast<std::int64_t>(checkpoint.integer(name + ".steps")));
  adam.set_learning_rate(checkpoint.matrix<double>(name + ".learning_rate")(0, 0));
}

}  // namespace udil::nn
