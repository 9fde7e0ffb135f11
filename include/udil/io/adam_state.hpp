#pragma once
/// @file
/// An Adam optimiser's state in a `Checkpoint`: both moments, the step count and the learning rate
/// (which schedules change), as the entries `<name>.m`, `<name>.v`, `<name>.steps` and
/// `<name>.learning_rate`. Every learner that checkpoints an optimiser stores it this way.

#include <udil/io/checkpoint.hpp>
#include <udil/nn/adam.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace udil {

/// Store `adam`'s state under `name`.
template <class Scalar>
void save_adam_state(Checkpoint& checkpoint, const std::string& name, const nn::Adam<Scalar>& adam) {
  checkpoint.put(name + ".m", adam.first_moment());
  checkpoint.put(name + ".v", adam.second_moment());
  checkpoint.put_integer(name + ".steps", static_cast<std::uint64_t>(adam.step_count()));
  checkpoint.put(name + ".learning_rate", Eigen::Matrix<double, 1, 1>(adam.learning_rate()));
}

/// Restore into `adam` (of the same parameter count) the state stored under `name`; a missing or
/// mis-sized entry throws the checkpoint's `FileError`.
template <class Scalar>
void load_adam_state(const Checkpoint& checkpoint, const std::string& name, nn::Adam<Scalar>& adam) {
  typename nn::Adam<Scalar>::VectorType m(adam.parameter_count()), v(adam.parameter_count());
  checkpoint.get(name + ".m", m);
  checkpoint.get(name + ".v", v);
  adam.set_state(m, v, static_cast<std::int64_t>(checkpoint.integer(name + ".steps")));
  adam.set_learning_rate(checkpoint.matrix<double>(name + ".learning_rate")(0, 0));
}

}  // namespace udil
