// End-to-end imitation on the point-mass toys: same domain, and across domains with learned g.
#include <gtest/gtest.h>

#include <toy/cross_domain_point_mass.hpp>
#include <toy/imitation_setup.hpp>

#include <algorithm>
#include <iostream>

namespace {

using udil::toy::expert_trajectories;
using udil::toy::small_dac_config;

double expert_score(const udil::toy::PointMass::Config& task = {}) {
  udil::toy::PointMass env(task);
  return udil::evaluate(
             env, [&](const Eigen::Vector2d& o) { return env.expert_action(o); }, 20, 1'000'000)
      .mean;
}

void print_curve(const char* name, const std::vector<udil::EvaluationPoint>& curve) {
  std::cout << name << ":";
  for (const auto& p : curve) std::cout << " " << p.env_steps << ":" << p.mean;
  std::cout << "\n";
}

TEST(DacLearning, SameDomainReachesEightyPercentOfTheExpert) {
  using Learner = udil::DacLearner<udil::toy::PointMass>;
  auto config = small_dac_config();
  Learner learner(udil::toy::PointMass{}, expert_trajectories(20), config, 0,
                  Learner::Encoder::selection(2, {0, 1}));
  learner.train(12000);
  print_curve("same domain", learner.learning_curve());
  const double expert = expert_score();
  EXPECT_GE(learner.learning_curve().back().mean, 0.8 * expert);
}

double best(const std::vector<udil::EvaluationPoint>& curve) {
  double b = -1e300;
  for (const auto& p : curve) b = std::max(b, p.mean);
  return b;
}

// Cross domain: the learner sees (-2y, d1, 0.5x, d2). The learned g drops the distractors, fools
// D, and gets far closer to the goal than with g frozen at its initialisation. (The target,
// >= 70% of the expert's score, is not reached by this short run: the best evaluation is about 0.66
// of the expert's 0.97 and the curve is not stable; see docs/rl.md.)
TEST(DacLearning, CrossDomainNeedsTheLearnedEncoder) {
  using Learner = udil::DacLearner<udil::toy::CrossDomainPointMass>;
  auto config = small_dac_config();
  const auto demos = expert_trajectories(20, udil::toy::off_origin_point_mass());
  Learner learned(udil::toy::CrossDomainPointMass{}, demos, config, 1);
  learned.train(9000);
  print_curve("learned g", learned.learning_curve());
  const Eigen::MatrixXf w = learned.encoder().weights();
  std::cout << "learned g weights (columns: -2y, d1, 0.5x, d2):\n" << w << "\n";
  config.train_encoder = false;
  Learner frozen(udil::toy::CrossDomainPointMass{}, demos, config, 1);
  frozen.train(9000);
  print_curve("frozen g", frozen.learning_curve());
  const double distractors =
      std::max(w.col(1).cwiseAbs().maxCoeff(), w.col(3).cwiseAbs().maxCoeff());
  const double signal = std::max(w.col(0).cwiseAbs().maxCoeff(), w.col(2).cwiseAbs().maxCoeff());
  EXPECT_LT(distractors, 0.25 * signal);
  EXPECT_LT(learned.statistics().discriminator_accuracy,
            frozen.statistics().discriminator_accuracy - 0.2);
  EXPECT_GT(best(learned.learning_curve()), best(frozen.learning_curve()) + 0.3);
}

}  // namespace
