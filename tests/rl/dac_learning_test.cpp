// End-to-end imitation on the point-mass toys: same domain, and across domains with learned g.
#include <gtest/gtest.h>

#include "dac_common.hpp"

#include <toy/cross_domain_point_mass.hpp>

#include <iostream>

namespace {

using udil::test::point_mass_demonstrations;
using udil::test::toy_dac_config;

double expert_score() {
  udil::toy::PointMass env;
  return udil::evaluate(env, [&](const Eigen::Vector2d& o) { return env.expert_action(o); }, 20, 1'000'000).mean;
}

void print_curve(const char* name, const std::vector<udil::EvaluationPoint>& curve) {
  std::cout << name << ":";
  for (const auto& p : curve) std::cout << " " << p.env_steps << ":" << p.mean;
  std::cout << "\n";
}

TEST(DacLearning, SameDomainReachesEightyPercentOfTheExpert) {
  using Learner = udil::DacLearner<udil::toy::PointMass>;
  auto config = toy_dac_config();
  Learner learner(udil::toy::PointMass{}, point_mass_demonstrations(20), config, 0,
                  Learner::Encoder::selection(2, {0, 1}));
  learner.train(12000);
  print_curve("same domain", learner.learning_curve());
  const double expert = expert_score();
  EXPECT_GE(learner.learning_curve().back().mean, 0.8 * expert);
}

TEST(DacLearning, CrossDomainNeedsTheLearnedEncoder) {
  using Learner = udil::DacLearner<udil::toy::CrossDomainPointMass>;
  auto config = toy_dac_config();
  const auto demos = point_mass_demonstrations(20);
  Learner learned(udil::toy::CrossDomainPointMass{}, demos, config, 1);
  learned.train(15000);
  print_curve("learned g", learned.learning_curve());
  std::cout << "g weights:\n" << learned.encoder().weights() << "\n";
  config.train_encoder = false;
  Learner frozen(udil::toy::CrossDomainPointMass{}, demos, config, 1);
  frozen.train(15000);
  print_curve("frozen g", frozen.learning_curve());
  const double expert = expert_score();
  EXPECT_GE(learned.learning_curve().back().mean, 0.7 * expert);
  EXPECT_LT(frozen.learning_curve().back().mean, learned.learning_curve().back().mean - 0.2);
}

}  // namespace
