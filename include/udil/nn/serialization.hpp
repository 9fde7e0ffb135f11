#pragma once
/// @file
/// Networks and optimisers on disk, as `Checkpoint` entries (io/checkpoint.hpp: an .npz archive
/// that `numpy.load` opens).
/// - A parameter file is a checkpoint with two arrays: `shape` (uint64: what the parameters belong
///   to; an Mlp stores its layer sizes) and `parameters` (float32 or float64, n x 1: the flat
///   buffer in order). A wrong or damaged file is rejected with a reason.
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

/// Reads a parameter file, checking its structure, the checksums and the scalar type. Throws
/// udil::FileError saying what is wrong.
template <class Scalar>
ParameterFile<Scalar> read_parameters(const std::string& path) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "udil::nn::read_parameters: Scalar must be float or double");
  const Checkpoint c = Checkpoint::load(path);
  if (!c.contains("shape") || !c.contains("parameters"))
    throw FileError(path, "not a udil parameter file (needs the arrays 'shape' and 'parameters')");
  const NpyType stored = c.type_of("parameters");
  if (stored != udil::detail::npy_type_of<Scalar>())
    throw FileError(path, "holds " + detail::type_name(stored) + " parameters but " +
                              detail::type_name(udil::detail::npy_type_of<Scalar>()) +
                              " were requested");
  ParameterFile<Scalar> result;
  for (const std::uint64_t s : c.integers("shape")) result.shape.push_back(static_cast<std::int64_t>(s));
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

/// Saves an Mlp's parameters (shape = its layer sizes).
template <class Scalar>
void save_parameters(const std::string& path, const Mlp<Scalar>& network) {
  save_parameters<Scalar>(path, parameter_shape(network), network.parameters());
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
