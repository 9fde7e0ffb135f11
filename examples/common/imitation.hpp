#pragma once
/// @file
/// What the cross-domain imitation programs (udil-sweep-imitate, udil-walker-imitate) share: the
/// run settings and their command-line options, the learning-curve report (stdout and CSV), and
/// the adversarial (UDIL and its ablations) and GWIL runs on any environment.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <udil/baselines/gwil.hpp>
#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/rl/dac_learner.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/sac.hpp>
#include <udil/rl/td3.hpp>
#include <udil/rl/training_log.hpp>

#include "common/resume.hpp"

namespace udil::examples {

/// What learns, and from what (each program offers its own subset, see add_method_option).
enum class Method {
  udil,           ///< UDIL: the policy, g and D together.
  udil_frozen_g,  ///< Ablation: g stays at its initialisation.
  udil_states,    ///< Ablation: D on single states (no time-invariance constraint).
  udil_oracle,    ///< g fixed to the learner's entries named as the embedding's.
  gwil,           ///< Gromov-Wasserstein imitation from the first demonstration, full states.
  goal,           ///< Simplified UDIL: goal distance in f.
  goal_full,      ///< XIRL-style baseline: goal distance in the full shared state.
  reward,         ///< No imitation: the environment's sparse reward (the ceiling).
  reward_dense,   ///< No imitation: the environment's dense reward.
};

/// Each method's name on the command line.
inline const std::map<std::string, Method>& method_names() {
  static const std::map<std::string, Method> names{{"udil", Method::udil},
                                                   {"udil-frozen-g", Method::udil_frozen_g},
                                                   {"udil-states", Method::udil_states},
                                                   {"udil-oracle", Method::udil_oracle},
                                                   {"gwil", Method::gwil},
                                                   {"goal", Method::goal},
                                                   {"goal-full", Method::goal_full},
                                                   {"reward", Method::reward},
                                                   {"reward-dense", Method::reward_dense}};
  return names;
}

/// The command-line name of `method`.
inline std::string method_name(Method method) {
  for (const auto& [name, m] : method_names())
    if (m == method) return name;
  throw InvalidArgument("method_name: unknown method");
}

/// The settings every imitation run has.
struct ImitationRun {
  Method method = Method::udil;         ///< Learner (the programs list their choices).
  std::uint64_t steps = 20'000;         ///< Learner env steps.
  std::uint64_t seed = 0;               ///< Seed of everything stochastic.
  int eval_episodes = 20;               ///< Deterministic episodes per evaluation.
  std::uint64_t eval_interval = 5'000;  ///< Env steps between evaluations.
  std::uint64_t eval_seed = 1'000'000;  ///< Evaluation episode i is reset with eval_seed + i.
  int hidden = 256;                     ///< Width of the two hidden layers of actor and critics.
  /// Policy-learner settings that override the learner's defaults when set (TD3: DAC's; SAC:
  /// imitation_sac_config's). The first two are TD3's only.
  std::optional<std::uint64_t> actor_lr_halving;  ///< Env steps per halving of its step (0: never).
  std::optional<double> exploration_noise;        ///< Std of the Gaussian exploration noise.
  std::optional<Eigen::Index> batch;              ///< Minibatch size.
  std::optional<double> discount;                 ///< gamma.
  std::optional<std::uint64_t> random_steps;      ///< Uniform-random env steps before learning.
  std::string csv;                      ///< Learning curve as CSV (empty: none).
  std::string checkpoint;               ///< Checkpoint file (empty: none).
  std::uint64_t checkpoint_interval = 50'000;  ///< Env steps between checkpoints.
  /// Continue a checkpoint written under other training settings under these (else refused).
  bool allow_changed_settings = false;
  std::string
      embedding_dump;  ///< Adversarial methods: CSV of g(s) and the expert's z (empty: none).
  /// Adversarial methods: learners started side by side, each trained `candidate_steps` env
  /// steps; the one whose D is fooled most is continued (see best_candidate). 1: a single run.
  int candidates = 1;
  std::uint64_t candidate_steps = 50'000;  ///< Env steps of each candidate.
  /// Adversarial methods with g's prune: starts whose |W| at the prune step the run's own prune
  /// adds to its g's (see prune_pool); 1: the run's own g alone.
  int prune_pool = 1;
};

/// Adds the options of `run` (all but `method`, whose choices differ per program) to `app`.
inline void add_run_options(CLI::App& app, ImitationRun& run) {
  app.add_option("--steps", run.steps, "learner env steps")->capture_default_str();
  app.add_option("--seed", run.seed, "seed of everything stochastic")->capture_default_str();
  app.add_option("--eval-episodes", run.eval_episodes, "episodes per evaluation")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--eval-interval", run.eval_interval, "env steps between evaluations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--hidden", run.hidden, "width of the two hidden layers of actor and critics")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--actor-lr-halving", run.actor_lr_halving,
                 "TD3: env steps per halving of the actor's learning rate, 0 = constant (default: "
                 "DAC's 100000)");
  app.add_option("--exploration-noise", run.exploration_noise,
                 "TD3: std of the Gaussian exploration noise (default: DAC's 0.1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--batch", run.batch,
                 "policy learner's minibatch size (default: TD3 100, SAC 256)")
      ->check(CLI::PositiveNumber);
  app.add_option("--discount", run.discount, "policy learner's discount (default: 0.99)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--random-steps", run.random_steps,
                 "env steps of uniform random actions before learning; with g on standardised "
                 "states, also what g's input statistics are taken from (default: TD3 DAC's "
                 "1000, which DAC raised to 10000 for HalfCheetah; SAC 5000)")
      ->check(CLI::PositiveNumber);
  app.add_option("--csv", run.csv,
                 "learning curve as CSV (env_steps,score_mean,score_standard_error, then the "
                 "training statistics)");
  app.add_option("--checkpoint", run.checkpoint,
                 "save the whole run here every --checkpoint-interval env steps, and continue "
                 "from it if it exists (the CSV keeps its rows up to it)");
  app.add_option("--checkpoint-interval", run.checkpoint_interval, "env steps between checkpoints")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--allow-changed-settings", run.allow_changed_settings,
               "continue a --checkpoint written under other training settings (e.g. another "
               "price on g) under this run's, listing the changes; without it such a checkpoint "
               "is refused");
  app.add_option("--embedding-dump", run.embedding_dump,
                 "adversarial methods: after training, write the expert's embedded "
                 "demonstrations and g(s) along 3 deterministic episodes of the policy (seeds "
                 "eval_seed + i) to this CSV: source,episode,t, then one column per embedding "
                 "entry (with --checkpoint and --steps at the checkpoint's, a finished run is "
                 "only dumped)");
  app.add_option("--candidates", run.candidates,
                 "adversarial methods: start this many learners (seeds seed + k * 2^32; k = 0 is "
                 "the single run), train each --candidate-steps env steps and continue the one "
                 "whose D is fooled most (lowest accuracy over its last evaluation interval). "
                 "--steps counts its own env steps; the others' come on top. Each candidate's CSV "
                 "and checkpoint are the run's with .candidate<k> before the extension")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--candidate-steps", run.candidate_steps, "env steps of each of --candidates")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--prune-pool", run.prune_pool,
                 "with --encoder-prune-step: train this many starts (seeds as --candidates's; k "
                 "= 0 is the run) to the prune step and prune the run's g to the entries whose "
                 "|W| summed over the starts is largest. --steps counts the run's own env steps; "
                 "the others' come on top. Each other start's CSV is the run's with .pool<k> "
                 "before the extension")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

/// Adds --method, choosing among `choices` (command-line names, see method_names).
inline CLI::Option* add_method_option(CLI::App& app, Method& method,
                                      const std::vector<std::string>& choices,
                                      const std::string& description) {
  std::map<std::string, Method> offered;
  for (const std::string& name : choices) offered.emplace(name, method_names().at(name));
  return app.add_option("--method", method, description)
      ->transform(CLI::CheckedTransformer(offered))
      ->default_str(method_name(method));
}

/// DAC's TD3 settings with hidden layers of `run.hidden` and the overrides `run` sets.
inline Td3Config imitation_td3_config(const ImitationRun& run) {
  Td3Config c = dac_td3_config();
  c.actor_hidden = {run.hidden, run.hidden};
  c.critic_hidden = {run.hidden, run.hidden};
  c.actor_lr_halving_period = run.actor_lr_halving.value_or(c.actor_lr_halving_period);
  c.exploration_noise = run.exploration_noise.value_or(c.exploration_noise);
  c.batch_size = run.batch.value_or(c.batch_size);
  c.discount = run.discount.value_or(c.discount);
  c.random_steps = run.random_steps.value_or(c.random_steps);
  return c;
}

/// SAC with hidden layers of `run.hidden`, minibatches of 256 and Adam steps of 3e-4 (Haarnoja et
/// al.'s settings, affordable where XIRL's 1024-wide networks and batches are not); XIRL's
/// initial temperature 0.1 and 5000 random steps.
inline SacConfig imitation_sac_config(const ImitationRun& run) {
  if (run.actor_lr_halving || run.exploration_noise)
    throw InvalidArgument("--actor-lr-halving and --exploration-noise are TD3's; SAC has neither");
  SacConfig c;
  c.actor_hidden = {run.hidden, run.hidden};
  c.critic_hidden = {run.hidden, run.hidden};
  c.batch_size = run.batch.value_or(256);
  c.discount = run.discount.value_or(c.discount);
  c.random_steps = run.random_steps.value_or(c.random_steps);
  c.actor_learning_rate = c.critic_learning_rate = c.temperature_learning_rate = 3e-4;
  return c;
}

/// Named values reported beside an evaluation (training statistics, g's weights).
using Columns = RunLog::Columns;

/// The learning curve as it is measured: one line on stdout per evaluation, a progress line with
/// the rate and the time left on stderr, and the same row in the run log (udil/rl/training_log.hpp)
/// if one was asked for.
class CurveReport {
 public:
  /// `metric` names the score on stdout (e.g. "score", "distance"); `total_steps` is the run's
  /// length. With `resumed_steps` (a run continued from its checkpoint), an existing log keeps its
  /// rows of at most that many env steps: all the run had reported when the checkpoint was written.
  CurveReport(const std::string& csv_path, std::string metric, std::uint64_t total_steps,
              std::optional<std::uint64_t> resumed_steps = std::nullopt)
      : metric_(std::move(metric)),
        log_(csv_path, resumed_steps),
        progress_(total_steps, std::cerr, resumed_steps.value_or(0)) {}

  /// The env steps of the log's last row (nothing without a log or before its first row).
  std::optional<std::uint64_t> last_steps() const { return log_.last_steps(); }

  /// Reports the evaluation after `steps` env steps, with `extra` columns (the same names, in the
  /// same order, in every row).
  void operator()(std::uint64_t steps, const Evaluation& e, const Columns& extra = {}) {
    std::printf("steps %8llu  %s %.3f +- %.3f\n", static_cast<unsigned long long>(steps),
                metric_.c_str(), e.mean, e.standard_error);
    std::fflush(stdout);
    progress_.report(steps, std::make_pair(e.mean, e.standard_error));
    log_.write(steps, e.mean, e.standard_error, extra);
  }

 private:
  std::string metric_;
  RunLog log_;
  ProgressLine progress_;
};

/// Trains `learner` (DacLearner or GwilLearner) to run.steps, reports each evaluation as it is
/// made, with `columns(learner)` beside it (plus a final one if training ended between
/// evaluations), and saves the learner to run.checkpoint at its checkpoint times.
template <class Learner, class ColumnsOf>
void train_and_report(Learner& learner, const ImitationRun& run, CurveReport& report,
                      const ColumnsOf& columns) {
  const auto report_point = [&](const EvaluationPoint& p) {
    report(p.env_steps, Evaluation{{}, p.mean, p.standard_error}, columns(learner));
  };
  // A resumed run's log holds its evaluations up to the checkpoint, unless the checkpoint was
  // written before the row (by an older program): such rows come first.
  for (const EvaluationPoint& p : learner.learning_curve())
    if (report.last_steps() && p.env_steps > *report.last_steps()) report_point(p);
  RunObserver observer;
  // Each row is written before the checkpoint of the same episode end.
  observer.on_evaluation = [&](std::uint64_t) { report_point(learner.learning_curve().back()); };
  if (!run.checkpoint.empty())
    observer.on_checkpoint = [&](std::uint64_t) { learner.save_checkpoint(run.checkpoint); };
  if (learner.env_steps() < run.steps) learner.train(run.steps - learner.env_steps(), observer);
  const auto& curve = learner.learning_curve();
  const bool final_reported = report.last_steps() && *report.last_steps() >= learner.env_steps();
  if (!final_reported && (curve.empty() || curve.back().env_steps != learner.env_steps()))
    report(learner.env_steps(), learner.evaluate_policy(), columns(learner));
}

/// What a UDIL run reports beside each evaluation: D's and TD3's statistics since the previous
/// evaluation and every weight of g, named "g.<embedding entry>.<learner state entry>" (and
/// "g.<embedding entry>.bias"). Unnamed entries are numbered.
template <class Learner>
Columns adversarial_columns(Learner& learner, const std::vector<std::string>& state_names,
                            const std::vector<std::string>& embedding_names) {
  const DacStatistics& s = learner.statistics();
  Columns c{{"discriminator_loss", s.discriminator_loss},
            {"discriminator_accuracy", s.discriminator_accuracy},
            {"expert_accuracy", s.expert_accuracy},
            {"learner_accuracy", s.learner_accuracy},
            {"gradient_penalty", s.gradient_penalty},
            {"critic_loss", s.critic_loss},
            {"mean_reward", s.mean_reward},
            {"reward_spread", s.reward_spread},
            {"encoder_dependence", s.encoder_dependence}};
  const auto name = [](const std::vector<std::string>& names, Eigen::Index i) {
    return static_cast<std::size_t>(i) < names.size() ? names[static_cast<std::size_t>(i)]
                                                      : std::to_string(i);
  };
  const auto w = learner.encoder().weights();
  const auto b = learner.encoder().bias();
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    for (Eigen::Index j = 0; j < w.cols(); ++j)
      c.emplace_back("g." + name(embedding_names, i) + "." + name(state_names, j),
                     static_cast<double>(w(i, j)));
    if (learner.config().encoder_bias)
      c.emplace_back("g." + name(embedding_names, i) + ".bias", static_cast<double>(b(i)));
  }
  return c;
}

/// `config` with the run's TD3 and evaluation settings, and the ablation `run.method` names:
/// udil_frozen_g freezes g, udil_states gives D single states instead of transitions (the oracle,
/// udil_oracle, is a given encoder: see run_adversarial).
inline DacConfig adversarial_config(DacConfig config, const ImitationRun& run) {
  config.td3 = imitation_td3_config(run);
  config.evaluation_interval = run.eval_interval;
  config.evaluation_episodes = run.eval_episodes;
  config.evaluation_seed = run.eval_seed;
  if (run.method == Method::udil_frozen_g) config.train_encoder = false;
  if (run.method == Method::udil_states) config.discriminator.transitions = false;
  return config;
}

/// Names of the learner's state entries and of the expert's embedding entries, for the columns of
/// g's weights (either may be empty: numbered then).
struct EntryNames {
  std::vector<std::string> state;      ///< One per learner observation entry.
  std::vector<std::string> embedding;  ///< One per embedding entry.
};

/// Writes what D compares, to `run.embedding_dump`: the expert's embedded demonstrations
/// (source "expert") and g(s) along 3 deterministic episodes of the learner's policy (source
/// "learner", reset seeds eval_seed + i), one row per state.
template <Environment Env>
void dump_embeddings(DacLearner<Env>& learner, const std::vector<Eigen::MatrixXd>& expert_embedded,
                     const ImitationRun& run, const std::vector<std::string>& embedding_names) {
  std::FILE* out = std::fopen(run.embedding_dump.c_str(), "w");
  if (!out) throw FileError(run.embedding_dump, "cannot open for writing");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> close(out, &std::fclose);
  const Eigen::Index d = learner.encoder().output_dim();
  std::fprintf(out, "source,episode,t");
  for (Eigen::Index k = 0; k < d; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (i < embedding_names.size())
      std::fprintf(out, ",%s", embedding_names[i].c_str());
    else
      std::fprintf(out, ",z%td", k);
  }
  std::fprintf(out, "\n");
  const auto row = [&](const char* source, std::size_t episode, Eigen::Index t, const auto& z) {
    std::fprintf(out, "%s,%zu,%td", source, episode, t);
    for (Eigen::Index k = 0; k < d; ++k) std::fprintf(out, ",%.9g", static_cast<double>(z(k)));
    std::fprintf(out, "\n");
  };
  for (std::size_t i = 0; i < expert_embedded.size(); ++i)
    for (Eigen::Index t = 0; t < expert_embedded[i].rows(); ++t)
      row("expert", i, t, expert_embedded[i].row(t));
  Env env;
  nn::Matrix<float> z;
  for (std::size_t e = 0; e < 3; ++e) {
    typename Env::Observation s = env.reset(run.eval_seed + e);
    for (Eigen::Index t = 0;; ++t) {
      learner.encoder().forward(s.template cast<float>(), z);
      row("learner", e, t, z.col(0));
      const auto step = env.step(learner.act(s, t));
      if (step.terminated || step.truncated) {
        learner.encoder().forward(step.observation.template cast<float>(), z);
        row("learner", e, t + 1, z.col(0));
        break;
      }
      s = step.observation;
    }
  }
  if (std::ferror(out)) throw FileError(run.embedding_dump, "write failed");
  std::printf("embeddings written to %s\n", run.embedding_dump.c_str());
}

/// The learner of run_adversarial, untrained: on `training` and `evaluation` (fresh `Env`s
/// unless given), with `config` completed by adversarial_config and the run's checkpoint
/// settings; g is learned, or fixed to `encoder` if one is given (the oracle).
template <Environment Env>
DacLearner<Env> make_adversarial_learner(
    const std::vector<Eigen::MatrixXd>& expert_embedded, const DacConfig& config,
    const ImitationRun& run,
    std::optional<AffineEncoder<Eigen::Dynamic, float>> encoder = std::nullopt,
    Env training = Env{}, Env evaluation = Env{}) {
  DacConfig c = adversarial_config(config, run);
  if (!run.checkpoint.empty()) c.checkpoint_interval = run.checkpoint_interval;
  return encoder ? DacLearner<Env>(std::move(training), std::move(evaluation), expert_embedded, c,
                                   run.seed, std::move(*encoder))
                 : DacLearner<Env>(std::move(training), std::move(evaluation), expert_embedded, c,
                                   run.seed);
}

/// The seed of candidate (or pool start) `k` of a run with `seed` (k = 0: the run's own, so
/// candidate 0 is the single run).
inline std::uint64_t candidate_seed(std::uint64_t seed, int k) {
  return seed + (static_cast<std::uint64_t>(k) << 32);
}

/// `path` with ".<kind><k>" before its extension (kind "candidate": "run.csv" ->
/// "run.candidate1.csv"); empty stays empty.
inline std::string start_path(const std::string& path, const std::string& kind, int k) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() /
          (p.stem().string() + "." + kind + std::to_string(k) + p.extension().string()))
      .string();
}

/// Throws `InvalidArgument` unless `run`'s candidates can be trained and told apart, and its prune
/// pool (`config`'s prune step) formed.
inline void check_candidates(const ImitationRun& run, const DacConfig& config = {}) {
  if (run.prune_pool < 1)
    throw InvalidArgument("--prune-pool " + std::to_string(run.prune_pool) + ": must be >= 1");
  if (run.prune_pool > 1 && config.encoder_prune_step == 0)
    throw InvalidArgument("--prune-pool " + std::to_string(run.prune_pool) +
                          ": needs --encoder-prune-step (it pools the starts' g at the prune)");
  if (run.prune_pool > 1 && run.candidates > 1)
    throw InvalidArgument("--prune-pool and --candidates: choose one way to use several starts");
  if (run.candidates < 1)
    throw InvalidArgument("--candidates " + std::to_string(run.candidates) + ": must be >= 1");
  if (run.candidates == 1) return;
  if (run.candidate_steps < run.eval_interval || run.candidate_steps > run.steps)
    throw InvalidArgument("--candidate-steps " + std::to_string(run.candidate_steps) +
                          ": must be at least --eval-interval (" +
                          std::to_string(run.eval_interval) +
                          "; D's accuracy is read at an evaluation) and at most --steps (" +
                          std::to_string(run.steps) + ")");
}

/// Throws `InvalidArgument` if `run` asks for several starts (--candidates, --prune-pool), which
/// only the adversarial methods have; `why` says what the method lacks.
inline void refuse_several_starts(const ImitationRun& run, const std::string& why) {
  if (run.candidates > 1)
    throw InvalidArgument("--candidates: for the adversarial methods only (" + why + ")");
  if (run.prune_pool > 1)
    throw InvalidArgument("--prune-pool: for the adversarial methods only (" + why + ")");
}

/// The candidates of `run` (see --candidates): learner k from `make(run with candidate k's seed,
/// steps, CSV and checkpoint)`, trained to run.candidate_steps (continued from its checkpoint if
/// one exists) and reported to its own CSV. Returns the one whose D is fooled most, which is the
/// adversarial objective itself: D's accuracy over the candidate's last evaluation interval, the
/// lowest kept (ties: the first). Its CSV becomes run.csv and its state run.checkpoint.
template <class Learner, class MakeLearner, class ColumnsOf>
std::unique_ptr<Learner> best_candidate(const ImitationRun& run, const std::string& metric,
                                        const MakeLearner& make, const ColumnsOf& columns) {
  std::unique_ptr<Learner> best;
  int best_k = 0;
  for (int k = 0; k < run.candidates; ++k) {
    ImitationRun c = run;
    c.seed = candidate_seed(run.seed, k);
    c.steps = run.candidate_steps;
    c.csv = start_path(run.csv, "candidate", k);
    c.checkpoint = start_path(run.checkpoint, "candidate", k);
    std::unique_ptr<Learner> learner = make(c);
    CurveReport report(c.csv, metric, c.steps,
                       resume_from_checkpoint(*learner, c.checkpoint, c.allow_changed_settings));
    train_and_report(*learner, c, report, columns);
    const double accuracy = learner->statistics().discriminator_accuracy;
    if (!std::isfinite(accuracy))
      throw InvalidArgument("--candidate-steps " + std::to_string(run.candidate_steps) +
                            ": candidate " + std::to_string(k) +
                            " has no D accuracy at its last evaluation (D had not started; give "
                            "more steps than the random ones)");
    std::printf("candidate %d (seed %llu): D accuracy %.6f at %llu env steps\n", k,
                static_cast<unsigned long long>(c.seed), accuracy,
                static_cast<unsigned long long>(learner->env_steps()));
    if (!best || accuracy < best->statistics().discriminator_accuracy) {
      best = std::move(learner);
      best_k = k;
    }
  }
  std::printf("continuing candidate %d\n", best_k);
  std::fflush(stdout);
  if (!run.csv.empty())
    std::filesystem::copy_file(start_path(run.csv, "candidate", best_k), run.csv,
                               std::filesystem::copy_options::overwrite_existing);
  if (!run.checkpoint.empty()) best->save_checkpoint(run.checkpoint);
  return best;
}

/// The pool of `run`'s prune (--prune-pool): the summed |W| of g of starts 1 .. run.prune_pool - 1
/// (seeds candidate_seed(run.seed, k)), each from `make_unpruned` (the run's settings without
/// the prune) and trained to `prune_step` env steps, where the run's own prune falls (the end of
/// the episode that reaches it); each reports to the run's CSV with ".pool<k>". A start costs
/// only `prune_step` env steps, so it is trained again rather than checkpointed.
template <class Learner, class MakeLearner, class ColumnsOf>
Eigen::MatrixXd prune_pool(const ImitationRun& run, std::uint64_t prune_step,
                           const std::string& metric, const MakeLearner& make_unpruned,
                           const ColumnsOf& columns) {
  Eigen::MatrixXd pool;
  for (int k = 1; k < run.prune_pool; ++k) {
    ImitationRun c = run;
    c.seed = candidate_seed(run.seed, k);
    c.steps = prune_step;
    c.csv = start_path(run.csv, "pool", k);
    c.checkpoint.clear();
    std::unique_ptr<Learner> learner = make_unpruned(c);
    CurveReport report(c.csv, metric, c.steps, std::nullopt);
    train_and_report(*learner, c, report, columns);
    const Eigen::MatrixXd evidence = learner->encoder_prune_evidence();
    pool = pool.size() ? Eigen::MatrixXd(pool + evidence) : evidence;
    Eigen::Index row = 0, col = 0;
    evidence.maxCoeff(&row, &col);
    std::printf("prune pool start %d (seed %llu): largest |W| %.4f at (%td, %td), %llu env steps\n",
                k, static_cast<unsigned long long>(c.seed), evidence(row, col), row, col,
                static_cast<unsigned long long>(learner->env_steps()));
  }
  std::fflush(stdout);
  return pool;
}

/// Makes the training and the evaluation environment of one learner.
template <class Env>
using EnvironmentsMaker = std::function<std::pair<Env, Env>()>;

/// UDIL (or an ablation, see adversarial_config) on `Env`: learns the policy, g and D from the
/// expert's embedded trajectories, or the policy and D with g fixed to `encoder` if one is given
/// (the oracle); reports the training statistics and g beside each evaluation and prints D's
/// accuracy and the size of g at the end. With run.candidates > 1, the best of that many starts
/// is continued (best_candidate). Training and evaluation run on the environments `environments`
/// makes (fresh `Env`s if it is empty).
template <Environment Env>
void run_adversarial(const std::vector<Eigen::MatrixXd>& expert_embedded, const DacConfig& config,
                     const ImitationRun& run, const std::string& metric,
                     const EntryNames& names = {},
                     const std::optional<AffineEncoder<Eigen::Dynamic, float>>& encoder = {},
                     const EnvironmentsMaker<Env>& environments = {}) {
  check_candidates(run, config);
  const auto make_with = [&](const DacConfig& settings, const ImitationRun& r) {
    auto [training, evaluation] = environments ? environments() : std::pair<Env, Env>{};
    return std::make_unique<DacLearner<Env>>(make_adversarial_learner<Env>(
        expert_embedded, settings, r, encoder, std::move(training), std::move(evaluation)));
  };
  const auto make = [&](const ImitationRun& r) { return make_with(config, r); };
  const auto columns = [&](DacLearner<Env>& l) {
    return adversarial_columns(l, names.state, names.embedding);
  };
  std::unique_ptr<DacLearner<Env>> learner;
  std::optional<std::uint64_t> resumed;
  // Once the choice is made, the run's own checkpoint holds the chosen candidate.
  if (run.candidates > 1 && (run.checkpoint.empty() || !std::filesystem::exists(run.checkpoint))) {
    learner = best_candidate<DacLearner<Env>>(run, metric, make, columns);
    resumed = learner->env_steps();
  } else {
    learner = make(run);
    resumed = resume_from_checkpoint(*learner, run.checkpoint, run.allow_changed_settings);
  }
  if (run.prune_pool > 1 && !learner->encoder_pruned()) {
    DacConfig unpruned = config;
    unpruned.encoder_prune_step = 0;
    unpruned.encoder_prune_unit_gain = false;
    learner->set_encoder_prune_pool(prune_pool<DacLearner<Env>>(
        run, config.encoder_prune_step, metric,
        [&](const ImitationRun& r) { return make_with(unpruned, r); }, columns));
  }
  CurveReport report(run.csv, metric, run.steps, resumed);
  train_and_report(*learner, run, report, columns);
  std::printf("discriminator accuracy %.3f, |W| of g %.3f\n",
              learner->statistics().discriminator_accuracy,
              static_cast<double>(learner->encoder().weights().norm()));
  if (!run.embedding_dump.empty())
    dump_embeddings<Env>(*learner, expert_embedded, run, names.embedding);
}

/// GWIL (the paper's other baseline) on `Env` from one expert trajectory of full states; nothing
/// of part 1 is used. Reports as run_adversarial does and prints the solver's statistics at the
/// end.
template <Environment Env>
void run_gwil(const Eigen::MatrixXd& expert_states, std::int64_t horizon, const ImitationRun& run,
              const std::string& metric) {
  refuse_several_starts(run, "GWIL has no D and no g");
  GwilConfig config;
  config.td3 = imitation_td3_config(run);
  config.td3.actor_lr_halving_period = run.actor_lr_halving.value_or(0);
  // An episode's pseudo-rewards sum to minus the GW loss; scaled by the number of learner points
  // they are of order one per step.
  config.reward_scale = static_cast<double>(horizon + 1);
  config.evaluation_interval = run.eval_interval;
  config.evaluation_episodes = run.eval_episodes;
  config.evaluation_seed = run.eval_seed;
  if (!run.checkpoint.empty()) config.checkpoint_interval = run.checkpoint_interval;
  GwilLearner<Env> learner(Env{}, Env{}, expert_states, config, run.seed);
  CurveReport report(run.csv, metric, run.steps,
                     resume_from_checkpoint(learner, run.checkpoint, run.allow_changed_settings));
  train_and_report(learner, run, report, [](const GwilLearner<Env>& l) {
    const auto& s = l.statistics();
    return Columns{{"gw_loss", s.gw_loss},
                   {"solver_iterations", s.solver_iterations},
                   {"converged_fraction", s.converged_fraction}};
  });
  std::printf(
      "GW loss %.4g, solver iterations %.1f, converged %.2f (means since the last evaluation)\n",
      learner.statistics().gw_loss, learner.statistics().solver_iterations,
      learner.statistics().converged_fraction);
}

}  // namespace udil::examples
