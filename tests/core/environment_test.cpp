#include <gtest/gtest.h>

#include <udil/core/environment.hpp>

namespace {

struct Line {
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Matrix<double, 1, 1>;
  Eigen::Index observation_dim() const { return 2; }
  Eigen::Index action_dim() const { return 1; }
  Observation reset(std::uint64_t) { return Observation::Zero(); }
  udil::Step<Observation> step(const Action&) { return {Observation::Zero(), 0.0, false, false}; }
  double task_metric() const { return 0.0; }
};

struct WrongScalar : Line {
  using Observation = Eigen::Vector2f;
};

struct NoStep {
  using Observation = Eigen::Vector2d;
  using Action = Eigen::Matrix<double, 1, 1>;
  Eigen::Index observation_dim() const { return 2; }
  Eigen::Index action_dim() const { return 1; }
  Observation reset(std::uint64_t) { return Observation::Zero(); }
};

static_assert(udil::Environment<Line>);
static_assert(udil::EnvironmentWithMetric<Line>);
static_assert(udil::check_environment<Line>());
static_assert(!udil::Environment<WrongScalar>, "observations must be double vectors");
static_assert(!udil::Environment<NoStep>);
static_assert(!udil::Environment<int>);

TEST(Environment, ConceptAcceptsAMinimalEnvironment) {
  Line env;
  EXPECT_EQ(env.reset(0).size(), env.observation_dim());
}

}  // namespace
