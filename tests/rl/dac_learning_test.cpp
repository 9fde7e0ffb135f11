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

// The mean of the last three evaluations (each of 20 episodes): robust to one lucky evaluation.
double settled(const std::vector<udil::EvaluationPoint>& curve) {
  EXPECT_GE(curve.size(), 3u);
  double sum = 0.0;
  for (std::size_t i = curve.size() - 3; i < curve.size(); ++i) sum += curve[i].mean;
  return sum / 3.0;
}

// Cross domain: the learner sees (-2y, d1, 0.5x, d2). With the learned g it reaches >= 70% of the
// expert's score; g drops the distractors and maps the learner's goal close to the expert's. With
// g frozen at its initialisation the learner moves away from the goal. (One seed; across seeds 1-6
// at 20k steps, 6 of 6 end >= 0.7, 0.85 +- 0.02: docs/results.md.)
TEST(DacLearning, CrossDomainReachesSeventyPercentOnlyWithTheLearnedEncoder) {
  using Learner = udil::DacLearner<udil::toy::CrossDomainPointMass>;
  const auto task = udil::toy::off_origin_point_mass();
  auto config = small_dac_config();
  const auto demos = expert_trajectories(20, task);
  Learner learned(udil::toy::CrossDomainPointMass{}, demos, config, 2);
  learned.train(15000);
  print_curve("learned g", learned.learning_curve());
  const Eigen::MatrixXd w = learned.encoder().weights().cast<double>();
  std::cout << "learned g weights (columns: -2y, d1, 0.5x, d2):\n" << w << "\n";
  config.train_encoder = false;
  Learner frozen(udil::toy::CrossDomainPointMass{}, demos, config, 2);
  frozen.train(15000);
  print_curve("frozen g", frozen.learning_curve());

  EXPECT_GE(settled(learned.learning_curve()), 0.7 * expert_score(task));
  EXPECT_LT(settled(frozen.learning_curve()), 0.0);
  const double distractors =
      std::max(w.col(1).cwiseAbs().maxCoeff(), w.col(3).cwiseAbs().maxCoeff());
  const double signal = std::max(w.col(0).cwiseAbs().maxCoeff(), w.col(2).cwiseAbs().maxCoeff());
  EXPECT_LT(distractors, 0.1 * signal);
  // g of the learner's view of the goal, against the expert's goal.
  const Eigen::Vector4d goal_seen = udil::toy::CrossDomainPointMass{}.observe(task.goal, Eigen::Vector2d::Zero());
  EXPECT_LT((w * goal_seen - task.goal).norm(), 0.25);
}

}  // namespace

namespace {

// Cross domain through a view that mixes the coordinates (R(50 deg) diag(1.5, 0.75), actions
// through R(-30 deg)): no permutation or axis scaling undoes it, so g must learn a rotation. The
// learner reaches >= 70% of the expert, and g composed with the view is the identity or the
// mirror x <-> y (equally valid: the goal (1, 1) lies on the mirror's axis), within 0.3. Seed 104
// folds g onto one direction without the price on its outputs' correlation: with
// `encoder_decorrelation = 0` this test fails, the last evaluations near -0.85 of the expert
// (0.87 with it). Over seeds:
// docs/notes/2026-12-18-session13.md.
TEST(DacLearning, CrossDomainLearnsAMixingMap) {
  const auto task = udil::toy::CrossDomainPointMass::rotated_view();
  const auto demos = expert_trajectories(20, task.task);
  udil::DacLearner<udil::toy::CrossDomainPointMass> learner(
      udil::toy::CrossDomainPointMass(task), demos, small_dac_config(), 104);
  learner.train(30000);
  print_curve("rotated view, learned g", learner.learning_curve());
  const Eigen::MatrixXd w = learner.encoder().weights().cast<double>();
  Eigen::Matrix2d on_view;
  on_view << w.col(0), w.col(2);
  const Eigen::Matrix2d composed = on_view * task.view;
  std::cout << "g composed with the view:\n" << composed << "\n";
  EXPECT_GE(settled(learner.learning_curve()), 0.7 * expert_score(task.task));
  Eigen::Matrix2d mirror;
  mirror << 0, 1, 1, 0;
  EXPECT_LT(std::min((composed - Eigen::Matrix2d::Identity()).norm(), (composed - mirror).norm()),
            0.3);
}

}  // namespace
