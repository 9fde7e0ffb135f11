#pragma once
/// @file
/// Expert policies of the walkers: the TD3 actor (a tanh MLP) saved as an nn parameter file
/// (layer sizes and each layer's arrays only, no critics or optimiser state), and loaded as a
/// policy.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/nn/mlp.hpp>
#include <udil/nn/serialization.hpp>

namespace udil::walker {

/// A deterministic policy: a ReLU MLP with tanh output mapping observations to actions in [-1, 1].
class ExpertPolicy {
 public:
  /// Wraps a trained actor network (copied).
  explicit ExpertPolicy(const nn::Mlp<float>& actor) : actor_(actor) {}

  /// Loads an actor saved by `save`. Throws FileError when the file is missing or malformed.
  static ExpertPolicy load(const std::string& path) {
    const nn::ParameterFile<float> file = nn::read_parameters<float>(path);
    nn::MlpConfig config;
    for (const std::int64_t s : file.shape) {
      if (s <= 0)
        throw FileError(path, "not a walker expert: a layer size is " + std::to_string(s));
      config.sizes.push_back(static_cast<Eigen::Index>(s));
    }
    if (config.sizes.size() < 2)
      throw FileError(path, "not a walker expert: the shape holds " +
                                std::to_string(config.sizes.size()) +
                                " layer sizes, needs 2 or more");
    config.hidden = nn::Activation::relu;
    config.output = nn::Activation::tanh;
    Rng unused(0);  // the initial weights are overwritten below
    nn::Mlp<float> actor(config, unused);
    if (file.parameters.size() != actor.parameter_count())
      throw FileError(path, "holds " + std::to_string(file.parameters.size()) +
                                " parameters, the layer sizes need " +
                                std::to_string(actor.parameter_count()));
    actor.parameters() = file.parameters;
    return ExpertPolicy(actor);
  }

  /// Saves the actor's layer sizes and parameters to `path` (an nn parameter file, atomically).
  void save(const std::string& path) const { nn::save_parameters(path, actor_); }

  /// The action for one observation. Throws InvalidArgument on a size mismatch.
  Eigen::VectorXd act(const Eigen::Ref<const Eigen::VectorXd>& observation) const {
    if (observation.size() != actor_.input_dim())
      throw InvalidArgument("walker::ExpertPolicy: observation of length " +
                            std::to_string(observation.size()) + ", the policy takes " +
                            std::to_string(actor_.input_dim()));
    const Eigen::MatrixXf x = observation.cast<float>();
    Eigen::MatrixXf y;
    actor_.predict(x, y);
    return y.col(0).cast<double>();
  }

  /// Observation length the policy takes.
  Eigen::Index observation_dim() const { return actor_.input_dim(); }
  /// Action length it returns.
  Eigen::Index action_dim() const { return actor_.output_dim(); }

 private:
  nn::Mlp<float> actor_;
};

}  // namespace udil::walker
