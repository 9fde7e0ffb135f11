// udil-toy-cross-domain: UDIL's learner on the cross-domain point-mass toy, with the knobs that
// decide whether the learned map g recovers the expert's coordinates. Prints each evaluation (and
// writes it, with D's statistics and g's weights, to --csv), the final discriminator accuracy and
// g's weights (columns: the two views of the position
// interleaved with the two distractors).
//
//   udil-toy-cross-domain [--steps 12000] [--seed 1] [--reward airl|gail] [--frozen] [--oracle]
//                         [--rotated] [--csv run.csv] [the UDIL options of
//                         common/adversarial_options.hpp, e.g. --decorrelation 0]
#include <toy/cross_domain_point_mass.hpp>
#include <toy/imitation_setup.hpp>

#include <CLI/CLI.hpp>
#include <Eigen/LU>

#include "common/adversarial_options.hpp"
#include "common/allocator.hpp"
#include "common/imitation.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <string>

namespace {

// Sets g to the map back to the expert's (x, y): the inverse of the view, on the view's entries.
template <class Learner>
void set_oracle_map(Learner& learner, const Eigen::Matrix2d& view) {
  auto& encoder = learner.encoder();
  const Eigen::Matrix2f inverse = view.inverse().cast<float>();
  Eigen::Matrix<float, 2, 4> w = Eigen::Matrix<float, 2, 4>::Zero();
  w.col(0) = inverse.col(0);
  w.col(2) = inverse.col(1);
  const auto bound = static_cast<float>(learner.config().encoder_bound);
  auto theta = encoder.parameters();
  // Raw parameters are column-major, and W = M tanh(theta / 2).
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i)
      theta(j * w.rows() + i) = 2.0f * std::atanh(w(i, j) / bound);
}

}  // namespace

int main(int argc, char** argv) {
  udil::examples::keep_freed_memory_for_reuse();
  CLI::App app{"UDIL on the cross-domain point-mass toy (learner sees -2y, d1, 0.5x, d2)"};
  std::uint64_t steps = 12000, seed = 1;
  std::string csv;
  bool frozen = false, oracle = false, rotated = false;
  udil::examples::AdversarialOptions adversarial;
  adversarial.config = udil::toy::small_dac_config();
  app.add_option("--steps", steps, "learner env steps")->capture_default_str();
  app.add_option("--seed", seed, "seed of everything stochastic")->capture_default_str();
  udil::examples::add_adversarial_options(app, adversarial);
  const std::map<std::string, udil::RewardForm> rewards{{"airl", udil::RewardForm::airl},
                                                        {"gail", udil::RewardForm::gail}};
  app.add_option("--reward", adversarial.config.reward, "reward from D's logit: airl (r = D) or gail")
      ->transform(CLI::CheckedTransformer(rewards));
  app.add_flag("--frozen", frozen, "never train g (the ablation)");
  app.add_flag("--oracle", oracle, "start g at the exact map back to the expert's coordinates");
  app.add_flag("--rotated", rotated,
               "the view that mixes coordinates (R(50 deg) diag(1.5, 0.75); actions through "
               "R(-30 deg)) instead of (-2y, 0.5x)");
  app.add_option("--csv", csv, "learning curve, D's statistics and g's weights as CSV (udil-curves plots it)");
  CLI11_PARSE(app, argc, argv);
  udil::DacConfig config = adversarial.resolve();
  config.train_encoder = !frozen;

  try {
    const auto expert = udil::toy::expert_trajectories(20, udil::toy::off_origin_point_mass());
    const auto task = rotated ? udil::toy::CrossDomainPointMass::rotated_view()
                              : udil::toy::CrossDomainPointMass::Config{};
    udil::DacLearner<udil::toy::CrossDomainPointMass> learner(
        udil::toy::CrossDomainPointMass(task), expert, config, seed);
    if (oracle) set_oracle_map(learner, task.view);
    udil::examples::ImitationRun run;
    run.steps = steps;
    run.eval_interval = config.evaluation_interval;
    udil::examples::CurveReport report(csv, "score", steps);
    udil::examples::train_and_report(learner, run, report, [](auto& l) {
      return udil::examples::adversarial_columns(l, {}, {});
    });
    std::cout << "discriminator accuracy " << learner.statistics().discriminator_accuracy
              << "\ng weights\n"
              << learner.encoder().weights() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "udil-toy-cross-domain: " << e.what() << '\n';
    return 1;
  }
}
