#pragma once
/// @file
/// Expert policies of the walkers: the TD3 actor (a tanh MLP) saved as a small udil checkpoint
/// (layer sizes and parameters only, no critics or optimiser state), and loaded as a policy.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/nn/mlp.hpp>

namespace udil::walker {

/// A deterministic policy: a ReLU MLP with tanh output mapping observations to actions in [-1, 1].
class ExpertPolicy {
 public:
  /// Wraps a trained actor network (copied).
  explicit ExpertPolicy(const nn::Mlp<float>& actor) : actor_(actor) {}

  /// Loads an actor saved by `save`. Throws FileError when the file is missing or malformed.
  static ExpertPolicy load(const std::string& path) {
    const Checkpoint c = Checkpoint::load(path);
    if (!c.contains("actor_sizes") || !c.contains("actor_parameters"))
      throw FileError(path, "not a walker expert (needs entries actor_sizes and actor_parameters)");
    nn::MlpConfig config;
    for (std::uint64_t s : c.integers("actor_sizes")) config.sizes.push_back(static_cast<Eigen::Index>(s));
    config.hidden = nn::Activation::relu;
    config.output = nn::Activation::tanh;
    Rng unused(0);  // the initial weights are overwritten below
    nn::Mlp<float> actor(config, unused);
    const Eigen::MatrixXf p = c.matrix<float>("actor_parameters");
    if (p.size() != actor.parameter_count())
      throw FileError(path, "actor_parameters has " + std::to_string(p.size()) + " values, the sizes need " +
                                std::to_string(actor.parameter_count()));
    actor.parameters() = Eigen::Map<const Eigen::VectorXf>(p.data(), p.size());
    return ExpertPolicy(actor);
  }

  /// Saves the actor's sizes and parameters to `path` (atomically).
  void save(const std::string& path) const {
    Checkpoint c;
    std::vector<std::uint64_t> sizes;
    for (Eigen::Index s : actor_.config().sizes) sizes.push_back(static_cast<std::uint64_t>(s));
    c.put_integers("actor_sizes", sizes);
    c.put("actor_parameters", Eigen::VectorXf(actor_.parameters()));
    c.save(path);
  }

  /// The action for one observation. Throws InvalidArgument on a size mismatch.
  Eigen::VectorXd operator()(const Eigen::Ref<const Eigen::VectorXd>& observation) const {
    if (observation.size() != actor_.input_dim())
      throw InvalidArgument("walker::ExpertPolicy: observation of length " + std::to_string(observation.size()) +
                            ", the policy takes " + std::to_string(actor_.input_dim()));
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
