// Must not compile: the type lacks step(); the diagnostic must name the missing requirement.
#include <udil/core/environment.hpp>

struct NoStep {
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Matrix<double, 1, 1>;
  Eigen::Index observation_dim() const { return 2; }
  Eigen::Index action_dim() const { return 1; }
  Observation reset(std::uint64_t) { return Observation::Zero(); }
};

static_assert(udil::check_environment<NoStep>());
