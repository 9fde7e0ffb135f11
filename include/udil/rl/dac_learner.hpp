#pragma once
/// @file
/// `udil::DacLearner<Env>`: UDIL's cross-domain adversarial imitation (paper eq. 6) on top of
/// Discriminator-Actor-Critic. The discriminator D learns to tell the expert's embedded transitions
/// (z, z') from the learner's (g(s), g(s')); the affine encoder g is trained every `encoder_every`
/// discriminator steps, with its own learning rate, to fool D; the policy is trained by TD3 on
/// rewards recomputed from the current D for every minibatch. The expert enters only through its
/// embedded trajectories (rows = time, columns = embedding dimensions), e.g. from
/// `udil::ExpertEncoder::encode`.

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/imitation/affine_encoder.hpp>
#include <udil/imitation/decorrelation.hpp>
#include <udil/imitation/discriminator.hpp>
#include <udil/io/checkpoint.hpp>
#include <udil/nn/adam.hpp>
#include <udil/nn/serialization.hpp>
#include <udil/rl/detail/episode_loop.hpp>
#include <udil/rl/detail/learner_checkpoint.hpp>
#include <udil/rl/detail/running_mean.hpp>
#include <udil/rl/evaluation.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>
#include <udil/rl/td3.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace udil {

/// When the learner's networks are updated.
enum class UpdateSchedule {
  per_episode,  ///< After each episode of T steps: T discriminator updates, then T TD3 updates
                ///< (DAC).
  per_step      ///< One discriminator and one TD3 update after every env step.
};

/// What the encoder g minimises to fool D.
enum class EncoderLoss {
  minimax,        ///< Minus D's cross-entropy on the learner batch (the paper: "trained to fool D").
  non_saturating  ///< mean softplus(-D(g)): the learner's samples labelled expert; its gradient does
                  ///< not vanish where D is sure (see Discriminator::non_saturating_input_gradient).
};

/// TD3 with DAC's settings (the `Td3Config` defaults plus the actor's learning-rate halving every
/// 1e5 steps).
inline Td3Config dac_td3_config() {
  Td3Config c;
  c.actor_lr_halving_period = 100'000;
  return c;
}

namespace detail {
// A support's rows of 0s and 1s joined by '/', e.g. "100/011" (how a settings record holds it).
inline std::string support_text(const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& support) {
  std::string out;
  for (Eigen::Index i = 0; i < support.rows(); ++i) {
    if (i) out += '/';
    for (Eigen::Index j = 0; j < support.cols(); ++j) out += support(i, j) ? '1' : '0';
  }
  return out;
}
}  // namespace detail

/// Settings of a DacLearner (the run schedule's from `RunSchedule`). Defaults: DAC
/// (google-research/dac) and the paper's appendix.
struct DacConfig : RunSchedule {
  Td3Config td3 = dac_td3_config();  ///< The policy learner (DAC's TD3 settings).
  /// The discriminator (DAC: 256-256 tanh, orthogonal init, Adam 1e-3, gradient penalty 10);
  /// `embedding_dim` is taken from the expert data, `transitions = false` is the state-only
  /// ablation.
  DiscriminatorConfig discriminator{};
  RewardForm reward = RewardForm::airl;  ///< Reward from D's logit (DAC default: airl, r = D).
  Eigen::Index discriminator_batch =
      100;                     ///< Expert and learner samples per D update, each (DAC: 100 + 100).
  bool encoder_bias = false;   ///< Learn a bias in g (paper: Hopper/Walker no, HalfCheetah yes).
  double encoder_bound = 5.0;  ///< Bound on |W_ij| and |b_i| of g (paper: 5).
  /// g's entries in (-bound, bound) or (0, bound); the paper's text fits both.
  WeightRange encoder_range = WeightRange::symmetric;
  /// Where g's weights start (AffineEncoderConfig::initial_weight; unset: the range's centre).
  std::optional<double> encoder_initial_weight{};
  /// Bound on g's raw parameters (AffineEncoderConfig::logit_bound; unset: none, the paper).
  std::optional<double> encoder_logit_bound{};
  /// Which learner entries each of g's rows may weigh (embedding entries x learner state entries,
  /// AffineEncoderConfig::support); empty: every entry (the paper). Knowledge the paper's g does
  /// not have, for diagnosis: e.g. a g allowed only the learner's counterpart of each embedding
  /// entry learns its scales and nothing else.
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> encoder_support{};
  /// g acts on the learner's states standardised by the mean and sd of the replay buffer's states
  /// at the first update (the warm-up: `td3.random_steps` env steps, to the end of that episode
  /// with per-episode updates), so that no entry dominates z by its units alone (paper: raw).
  bool standardize_encoder_inputs = false;
  /// With standardize_encoder_inputs: subtract the warm-up's mean (true) or only divide by its sd
  /// (false), keeping each entry's zero, e.g. a learner ahead of its start has a positive torso x.
  bool center_encoder_inputs = true;
  /// With standardize_encoder_inputs: divide each entry by the sd of its change per step s' - s on
  /// the warm-up (true) instead of the sd of its value, so every entry's step starts with the same
  /// weight in z's step; a torso's steady drift is then not drowned by the jumps of velocities.
  bool scale_encoder_inputs_by_step = false;
  /// With standardize_encoder_inputs and center_encoder_inputs: every this many D updates (0:
  /// never), g's input shift becomes the mean of the replay buffer's states, the learner data D
  /// samples from; the scale stays the warm-up's. With the warm-up's mean, an entry the learner
  /// holds on one side of it lifts or lowers z's level through its weight's sign alone (a held
  /// joint angle above it, or the torso x of a learner that stays behind where the warm-up fell);
  /// centred on the buffer's own mean, no entry has such an offset over D's learner samples.
  std::int64_t encoder_recentering_every = 0;
  double encoder_learning_rate =
      1e-3;  ///< Adam step size of g (paper, alpha-enc: 1e-3 Hopper/HalfCheetah, 1e-4 Walker).
  /// Adam's epsilon for g. Adam steps every entry by about the learning rate whatever its
  /// gradient's size, so where g's gradient is only noise (at the true map, against a D at chance)
  /// its entries still random-walk; an epsilon well above the gradient's size makes the step
  /// proportional to the gradient (momentum SGD with step learning_rate / epsilon), and such
  /// an entry stays (paper: Adam's default, 1e-8).
  double encoder_epsilon = 1e-8;
  /// g's Adam divides every entry's step by the root of the mean second moment over all of g's
  /// parameters instead of its own, so g's entries move in proportion to their gradients: per
  /// entry, a weight on a held joint angle with a small steady gradient grows as fast as the
  /// torso's with a large one (paper: per entry, Adam's).
  bool encoder_shared_second_moment = false;
  /// Coefficient c of c sum_ij W_ij^2 on g's effective weights in g's loss. D's loss is blind to
  /// trading g's scale against the learner's motion (a learner moving at a third of the
  /// expert's pace under a g three times larger matches D as well); the price breaks that tie
  /// toward the smaller g, so toward the learner that covers more ground (paper: 0).
  double encoder_weight_decay = 0.0;
  /// Coefficient c of c sum_ij |W_ij| on g's effective weights in g's loss: unlike the squared
  /// price it pulls a small entry as hard as a large one, so an entry D's gradient holds only
  /// weakly goes to 0 and g leans on fewer of the learner's entries (paper: 0).
  double encoder_weight_l1 = 0.0;
  /// At the end of the episode in which this many env steps are reached (0: never, the paper),
  /// each row of g keeps only its `encoder_prune_keep` largest entries |W_ij| and holds the others
  /// at 0 from then on (AffineEncoder::restrict_support). The learned g on the walkers leads with
  /// the learner's counterpart of the embedding entry by 100k steps on every tuning seed, beside
  /// many small weights on the joints that D's gradient does not take back.
  std::uint64_t encoder_prune_step = 0;
  Eigen::Index encoder_prune_keep = 1;  ///< Entries each row of g keeps when it is pruned (>= 1).
  /// With encoder_prune_step (and encoder_prune_keep 1): at the prune each row's kept weight
  /// becomes the unit gain in the learner state's own units, with its sign (1 / the entry's input
  /// scale when g standardises its inputs, else 1; b stays), and g takes no more steps. D cannot
  /// tell a learner at pace v under a g of scale w from one at k v under w / k, so once g has
  /// chosen each embedding entry's counterpart a learned scale only trades distance for stretch;
  /// where the bodies share units (the walkers' positions in m), unit gain is the oracle's scale.
  bool encoder_prune_unit_gain = false;
  /// Discriminator updates per encoder update. The paper's table gives n-enc = 0.01 (Hopper,
  /// HalfCheetah) and 0.1 (Walker), read here as a rate: one encoder step per 100 (or 10) D steps.
  int encoder_every = 100;
  /// g is trained only from this many env steps on; before, D and the policy learn with g at its
  /// initialisation (paper: 0). Meant for D seeing the time: a policy that first learns to raise
  /// the initial z over t has to move to do it, so g starts from a moving learner rather than
  /// from one whose held posture it can fit.
  std::uint64_t encoder_start_steps = 0;
  bool train_encoder = true;  ///< false freezes g at its initialisation (ablation).
  EncoderLoss encoder_loss = EncoderLoss::minimax;  ///< g's objective (paper: minimax).
  /// g fools D through the change z' - z alone: D's gradient through the level z is dropped for
  /// g (D and the policy's reward still see both). A level g cannot reach (a cheetah's torso 0-250
  /// m from a hopper that moves 18 m, with |W| <= 5) otherwise pulls g onto whatever entries hold an
  /// offset. Needs D's `difference` features (paper: off).
  bool encoder_fits_change_only = false;
  /// Weight of a price on the correlation of g's outputs over each learner batch, -log det R
  /// (correlation_log_det_price), added to g's loss: it keeps g from folding a map that mixes
  /// coordinates onto one direction of the embedding, which fools D about as well early on
  /// (paper: 0, none).
  double encoder_decorrelation = 0.0;
  /// g is trained against a discriminator of its own that sees only transitions from the start of
  /// the episodes, t / T below this share of the horizon, expert's and learner's alike (D and the
  /// policy's reward still see every time). There the true map should be a fixed point of g's
  /// game whatever the policy does: no body has moved the task's objects yet, so the learner's true
  /// embedding is distributed as the expert's; over the whole episode a learner that does not do
  /// the task yet pulls g toward any entry that shifts the embedding's level toward the expert's
  /// (an offset entry, e.g. a goal distance, acting as a bias). A second D of the main D's
  /// settings, one step per D step on learner transitions drawn from the window. Needs
  /// time_in_embedding; 1: g fools the main D on every transition (paper: 1).
  double encoder_time_window = 1.0;
  /// g is trained against a discriminator of its own, of the main D's settings, on pairs of states
  /// this many steps apart in one episode, (z_t, z_{t+k}), the expert's and the learner's alike
  /// (D and the policy's reward still see single steps; with `encoder_time_window`, pairs that
  /// start inside the window). Over a stride much longer than a gait's period a joint angle's
  /// change averages out while a torso's progress adds up, so only an entry that moves steadily
  /// over the episode can match the expert's changes. Needs time_in_embedding (the times tell the
  /// learner's episodes apart) and demonstrations longer than the stride (paper: 1, single steps).
  std::int64_t encoder_stride = 1;
  /// D compares pairs of states this many steps apart in one episode, (z_t, z_{t+k}), the
  /// expert's and the learner's, and the reward of the learner's transition at t is D's on
  /// (z_t, z_{t+k}) (TD3 trains on the transitions at least k - 1 steps before their episode's
  /// end). Over a stride much longer than a gait's period, a stepping body's jitter in z averages
  /// out while its progress adds up, so a D that judges the stride rewards walking even under a g
  /// that weighs the joints a little, where a D on single steps measures the jitter in the expert's
  /// per-step spread. Needs time_in_embedding and demonstrations longer than the stride (paper:
  /// 1, D on single transitions).
  std::int64_t discriminator_stride = 1;
  /// D sees each transition's time in its episode beside z: the embedding D reads gets one more
  /// entry, t / T (T: the longest demonstration's transitions), from the demonstration's row for
  /// the expert and from the step count for the learner, never from g. The expert's level moves
  /// with t (a torso's x), so a level g builds from a held posture is wrong at most times (paper:
  /// off, D compares transitions regardless of when they happen).
  bool time_in_embedding = false;
  /// The policy and its critics see the time t / T (T as for `time_in_embedding`) after the
  /// state: with `time_in_embedding` the reward depends on t, which a policy of the state alone
  /// cannot tell apart (Pardo et al. 2018, time limits in RL). g and D never see it through this
  /// setting; `act` then needs the step (paper: off).
  bool time_in_policy = false;
  /// The learner's episode length T_L: the learner's time is t / T_L, the expert's its row / T, so
  /// both run from 0 to 1 when the bodies' episodes differ in length (the sweep arena's Longstick
  /// has 50 steps, its Gripper 100), and D sees each learner transition over the span of one
  /// expert step, [g(s); g(s) + (T_L / T)(g(s') - g(s))] (with the time: t / T_L and
  /// t / T_L + 1 / T), as a body that does the task in half the steps moves twice as far per step.
  /// 0: the demonstrations' T (nothing rescaled).
  std::uint64_t learner_horizon = 0;
  /// DAC's absorbing state for a learner environment that terminates (a hopper that falls): the
  /// terminal transition leads to an absorbing state in which the learner then stays for ever,
  /// earning D's reward for the absorbing self-loop at every step, so ending an episode is worth
  /// what D makes of it, not a silent zero. D sees it as one more embedding entry, 1 there and 0
  /// for real states, with every other entry 0 (never from g); D's learner batches hold one
  /// self-loop per terminal transition they hold (DAC adds one per terminal to its buffer). The
  /// expert's demonstrations never terminate. Needs td3.discount < 1 (DAC: on; off here, as an
  /// environment that never terminates gains nothing from it but D's extra input).
  bool absorbing_terminals = false;
  /// Keep every k-th expert transition from a random offset per trajectory (DAC: 20; 1 keeps all).
  int expert_subsampling = 20;
  UpdateSchedule schedule = UpdateSchedule::per_episode;  ///< Update schedule (DAC: per episode).

  /// Adds the fields that shape training to `r` (see `RunSchedule::record`; kept in step with the
  /// fields: a resume compares them).
  void record(SettingsRecord& r) const {
    RunSchedule::record(r);
    r.add_group("td3.", td3);
    r.add_group("discriminator.", discriminator);
    r.add("reward", reward);
    r.add("discriminator_batch", discriminator_batch);
    r.add("encoder_bias", encoder_bias);
    r.add("encoder_bound", encoder_bound);
    r.add("encoder_range", encoder_range);
    r.add("encoder_initial_weight", encoder_initial_weight);
    r.add("encoder_logit_bound", encoder_logit_bound);
    // Absent when empty, so that checkpoints written before the setting existed still match.
    if (encoder_support.size()) r.add("encoder_support", detail::support_text(encoder_support));
    r.add("standardize_encoder_inputs", standardize_encoder_inputs);
    r.add("center_encoder_inputs", center_encoder_inputs);
    r.add("scale_encoder_inputs_by_step", scale_encoder_inputs_by_step);
    r.add("encoder_recentering_every", encoder_recentering_every);
    r.add("encoder_learning_rate", encoder_learning_rate);
    r.add("encoder_epsilon", encoder_epsilon);
    r.add("encoder_shared_second_moment", encoder_shared_second_moment);
    r.add("encoder_weight_decay", encoder_weight_decay);
    r.add("encoder_weight_l1", encoder_weight_l1);
    // Absent when off, so that checkpoints written before the setting existed still match.
    if (encoder_prune_step > 0) {
      r.add("encoder_prune_step", encoder_prune_step);
      r.add("encoder_prune_keep", encoder_prune_keep);
      if (encoder_prune_unit_gain) r.add("encoder_prune_unit_gain", encoder_prune_unit_gain);
    }
    r.add("encoder_every", encoder_every);
    r.add("encoder_start_steps", encoder_start_steps);
    r.add("train_encoder", train_encoder);
    r.add("encoder_loss", encoder_loss);
    r.add("encoder_fits_change_only", encoder_fits_change_only);
    r.add("encoder_decorrelation", encoder_decorrelation);
    r.add("encoder_time_window", encoder_time_window);
    // Absent at 1, so that checkpoints written before the setting existed still match.
    if (encoder_stride != 1) r.add("encoder_stride", encoder_stride);
    if (discriminator_stride != 1) r.add("discriminator_stride", discriminator_stride);
    r.add("time_in_embedding", time_in_embedding);
    r.add("time_in_policy", time_in_policy);
    r.add("learner_horizon", learner_horizon);
    r.add("absorbing_terminals", absorbing_terminals);
    r.add("expert_subsampling", expert_subsampling);
    r.add("schedule", schedule);
  }

  /// Throws `InvalidArgument` naming the first bad field.
  void validate() const {
    td3.validate();
    const auto fail = [](const std::string& what) { throw InvalidArgument("DacConfig::" + what); };
    if (discriminator_batch < 1) fail("discriminator_batch: must be >= 1");
    if (!(encoder_bound > 0)) fail("encoder_bound: must be > 0");
    if (!(encoder_learning_rate > 0)) fail("encoder_learning_rate: must be > 0");
    if (!(encoder_epsilon > 0)) fail("encoder_epsilon: must be > 0");
    if (!(encoder_weight_decay >= 0 && std::isfinite(encoder_weight_decay)))
      fail("encoder_weight_decay: must be a finite number >= 0");
    if (!(encoder_weight_l1 >= 0 && std::isfinite(encoder_weight_l1)))
      fail("encoder_weight_l1: must be a finite number >= 0");
    if (encoder_every < 1) fail("encoder_every: must be >= 1");
    if (encoder_prune_keep < 1) fail("encoder_prune_keep: must be >= 1");
    if (encoder_prune_step > 0 && !train_encoder)
      fail("encoder_prune_step: needs train_encoder (a frozen g has no learned entries to keep)");
    if (encoder_prune_unit_gain && encoder_prune_step == 0)
      fail("encoder_prune_unit_gain: needs encoder_prune_step (it sets the pruned g's gain)");
    if (encoder_prune_unit_gain && encoder_prune_keep != 1)
      fail("encoder_prune_unit_gain: needs encoder_prune_keep 1 (one learner entry per row)");
    if (expert_subsampling < 1) fail("expert_subsampling: must be >= 1");
    if (!(encoder_decorrelation >= 0)) fail("encoder_decorrelation: must be >= 0");
    if (!(encoder_time_window > 0 && encoder_time_window <= 1))
      fail("encoder_time_window: must be in (0, 1]");
    if (encoder_time_window < 1 && !time_in_embedding)
      fail("encoder_time_window: needs time_in_embedding (the learner's time in D's embedding)");
    if (encoder_time_window < 1 && (absorbing_terminals || encoder_fits_change_only))
      fail("encoder_time_window: not with absorbing_terminals or encoder_fits_change_only");
    if (encoder_stride < 1) fail("encoder_stride: must be >= 1");
    if (encoder_stride > 1 && !(time_in_embedding && discriminator.transitions))
      fail("encoder_stride: needs time_in_embedding and a discriminator on transitions");
    if (encoder_stride > 1 && absorbing_terminals)
      fail("encoder_stride: not with absorbing_terminals");
    if (discriminator_stride < 1) fail("discriminator_stride: must be >= 1");
    if (discriminator_stride > 1 && !(time_in_embedding && discriminator.transitions))
      fail("discriminator_stride: needs time_in_embedding and a discriminator on transitions");
    if (discriminator_stride > 1 &&
        (absorbing_terminals || encoder_stride > 1 || encoder_time_window < 1))
      fail(
          "discriminator_stride: not with absorbing_terminals, encoder_stride or "
          "encoder_time_window");
    validate_schedule("DacConfig");
    if (scale_encoder_inputs_by_step && !standardize_encoder_inputs)
      fail("scale_encoder_inputs_by_step: needs standardize_encoder_inputs");
    if (encoder_recentering_every < 0) fail("encoder_recentering_every: must be >= 0");
    if (encoder_recentering_every > 0 && !(standardize_encoder_inputs && center_encoder_inputs))
      fail("encoder_recentering_every: needs centred standardize_encoder_inputs");
    if (encoder_fits_change_only &&
        !(discriminator.transitions && discriminator.features == TransitionFeatures::difference))
      fail(
          "encoder_fits_change_only: needs a discriminator on transitions with difference "
          "features [z; z' - z]");
    if (absorbing_terminals && !(td3.discount < 1))
      fail("absorbing_terminals: needs td3.discount < 1 (the absorbing state's value is its "
           "reward / (1 - discount))");
    if (absorbing_terminals && encoder_fits_change_only)
      fail("encoder_fits_change_only: not with absorbing_terminals");
  }
};

/// The configuration of the trainable g a `DacLearner` with `config` builds, from `input_dim`
/// learner entries to `output_dim` embedding entries (e.g. to build that g outside, start it at a
/// known map with `AffineEncoder::set_weights` and hand it to the learner).
inline AffineEncoderConfig encoder_config(const DacConfig& config, Eigen::Index input_dim,
                                          Eigen::Index output_dim) {
  AffineEncoderConfig c;
  c.input_dim = input_dim;
  c.output_dim = output_dim;
  c.use_bias = config.encoder_bias;
  c.max_magnitude = config.encoder_bound;
  c.range = config.encoder_range;
  c.initial_weight = config.encoder_initial_weight;
  c.logit_bound = config.encoder_logit_bound;
  c.support = config.encoder_support;
  return c;
}

/// Means of the learner's training statistics since the last log row.
struct DacStatistics {
  double discriminator_loss = std::nan("");  ///< Cross-entropy + gradient penalty.
  double discriminator_accuracy =
      std::nan("");  ///< Fraction of expert and learner samples classified right.
  double expert_accuracy = std::nan("");   ///< Fraction of expert samples D calls expert.
  double learner_accuracy = std::nan("");  ///< Fraction of learner samples D calls learner.
  double gradient_penalty = std::nan("");  ///< The penalty term.
  double critic_loss = std::nan("");       ///< TD3 critic loss.
  double mean_reward = std::nan("");       ///< Mean imitation reward of the TD3 minibatches.
  double reward_spread =
      std::nan("");  ///< Mean over TD3 minibatches of the rewards' standard deviation in each.
  /// -log det of the correlation matrix of g's outputs over each learner batch D sees: 0 when they
  /// are uncorrelated, growing as g folds the learner's states onto fewer directions (the price
  /// `encoder_decorrelation` weighs; measured whatever its weight).
  double encoder_dependence = std::nan("");
};

/// The cross-domain learner (see the file comment). `Env` is the learner's environment;
/// `EmbeddingDim` fixes the size of the expert embedding (and of g's output) at compile time, or is
/// Eigen::Dynamic to take it from the expert trajectories.
template <class Env, int EmbeddingDim = Eigen::Dynamic, class Scalar = float>
class DacLearner {
  static_assert(check_environment<Env>(),
                "udil::DacLearner<Env>: Env must be a udil::Environment.");

 public:
  using Encoder = AffineEncoder<EmbeddingDim, Scalar>;
  using Matrix = nn::Matrix<Scalar>;

  /// A learner for `env` imitating the expert's embedded trajectories (each T_i x d, rows = time,
  /// at least 2 rows); g is a trainable affine map from the learner state to the d-dim embedding.
  DacLearner(Env env, const std::vector<Eigen::MatrixXd>& expert_embedded, const DacConfig& config,
             std::uint64_t seed) requires std::copy_constructible<Env>
      : DacLearner(env, std::move(env), expert_embedded, config, seed, std::nullopt) {}

  /// As above for environments that cannot be copied: `evaluation_env` (an equal, fresh instance)
  /// runs the evaluation episodes, so they never disturb the training episode.
  DacLearner(Env env, Env evaluation_env, const std::vector<Eigen::MatrixXd>& expert_embedded,
             const DacConfig& config, std::uint64_t seed)
      : DacLearner(std::move(env), std::move(evaluation_env), expert_embedded, config, seed,
                   std::nullopt) {}

  /// As above with a given encoder (e.g. `Encoder::selection(...)` when the domains share a layout,
  /// the paper's oracle baseline); a non-trainable encoder is never updated.
  DacLearner(Env env, const std::vector<Eigen::MatrixXd>& expert_embedded, const DacConfig& config,
             std::uint64_t seed, Encoder encoder) requires std::copy_constructible<Env>
      : DacLearner(env, std::move(env), expert_embedded, config, seed,
                   std::optional<Encoder>(std::move(encoder))) {}

  /// A given encoder, for environments that cannot be copied (`evaluation_env` as above).
  DacLearner(Env env, Env evaluation_env, const std::vector<Eigen::MatrixXd>& expert_embedded,
             const DacConfig& config, std::uint64_t seed, Encoder encoder)
      : DacLearner(std::move(env), std::move(evaluation_env), expert_embedded, config, seed,
                   std::optional<Encoder>(std::move(encoder))) {}

  /// Train for `steps` more env steps (whole episodes: may overrun by less than one episode),
  /// telling `observer` of each episode, evaluation and checkpoint time (`RunObserver`). Throws
  /// `NumericalError` if a loss becomes non-finite; the last checkpoint on disk is kept.
  void train(std::uint64_t steps, const RunObserver& observer = {}) {
    const std::uint64_t end = env_steps_ + steps;
    while (env_steps_ < end) run_episode(observer);
  }

  /// Deterministic evaluation of the current policy (the env's task metric, or the return).
  Evaluation evaluate_policy() {
    const auto policy = [this](const typename Env::Observation& o, std::int64_t t) {
      return act(o, t);
    };
    return evaluate(eval_env_, policy, config_.evaluation_episodes, config_.evaluation_seed,
                    config_.max_episode_steps);
  }

  /// The deterministic action for an observation at step `t` of its episode (0 at the reset; the
  /// policy reads it only with `time_in_policy`).
  typename Env::Action act(const typename Env::Observation& observation, std::int64_t t) const {
    return typename Env::Action(td3_.act(policy_input(observation, t)));
  }
  /// The deterministic action for an observation, for a policy that does not see the time.
  typename Env::Action act(const typename Env::Observation& observation) const {
    if (config_.time_in_policy)
      throw InvalidArgument("DacLearner::act: the policy sees the time (time_in_policy): call "
                            "act(observation, step)");
    return act(observation, 0);
  }

  /// Write the whole learner state to `path` atomically (at an episode boundary: between `train`
  /// calls or from the periodic checkpoints). Resuming with `load_checkpoint` continues the same
  /// run exactly.
  void save_checkpoint(const std::string& path) const {
    Checkpoint c;
    td3_.save(c, "td3/");
    buffer_.save(c, "buffer/");
    c.put("discriminator/parameters", discriminator_.network().parameters());
    nn::save_adam_state(c, "discriminator/adam", discriminator_.optimizer());
    // g's own D under its first name (it saw only the episodes' starts), which older
    // checkpoints hold.
    if (encoder_discriminator_) {
      c.put("early_discriminator/parameters", encoder_discriminator_->network().parameters());
      nn::save_adam_state(c, "early_discriminator/adam", encoder_discriminator_->optimizer());
      if (config_.encoder_stride > 1) c.put("early_discriminator/expert", expert_strides_);
    }
    c.put("encoder/parameters", encoder_.parameters());
    if (prune_pool_.size()) c.put("encoder/prune_pool", prune_pool_);
    if (encoder_pruned_)
      c.put("encoder/pruned_support",
            nn::Vector<Scalar>(
                encoder_.config().support.template cast<Scalar>().matrix().reshaped()));
    if (encoder_.standardizes_inputs()) {
      c.put("encoder/input_shift", encoder_.input_shift());
      c.put("encoder/input_inverse_scale", encoder_.input_inverse_scale());
    }
    nn::save_adam_state(c, "encoder/adam", encoder_adam_);
    c.put("expert", expert_);
    c.put_rng("rng", rng_);
    c.put_integers("counters", {env_steps_, discriminator_updates_, episodes_,
                                events_.next_evaluation, events_.next_checkpoint});
    detail::put_settings(c, config_);
    detail::put_learning_curve(c, "learning_curve", curve_);
    detail::put_statistics(c, "statistics", statistic_fields(*this));
    c.save(path);
  }

  /// Restore a state written by `save_checkpoint` into a learner built with the same settings.
  /// A learner whose `config()` differs from the checkpoint's in a setting that shapes training
  /// (`DacConfig::record`) refuses it (`ChangedSettingsError` listing the changes, before any state
  /// is touched), or with `ChangedSettings::allow` continues under its own settings; returns the
  /// changes, "name: before, now" each.
  std::vector<std::string> load_checkpoint(const std::string& path,
                                           ChangedSettings on_change = ChangedSettings::refuse) {
    const Checkpoint c = Checkpoint::load(path);
    std::vector<std::string> changes = detail::check_settings(c, config_, on_change);
    td3_.load(c, "td3/");
    buffer_.load(c, "buffer/");
    c.get("discriminator/parameters", discriminator_.network().parameters());
    nn::load_adam_state(c, "discriminator/adam", discriminator_.optimizer());
    if (encoder_discriminator_) {
      c.get("early_discriminator/parameters", encoder_discriminator_->network().parameters());
      nn::load_adam_state(c, "early_discriminator/adam", encoder_discriminator_->optimizer());
      if (config_.encoder_stride > 1) c.get("early_discriminator/expert", expert_strides_);
    }
    prune_pool_.resize(0, 0);
    if (c.contains("encoder/prune_pool")) {
      prune_pool_.resize(encoder_.output_dim(), encoder_.input_dim());
      c.get("encoder/prune_pool", prune_pool_);
    }
    // The support before the parameters, which then overwrite what restricting did to them.
    if (c.contains("encoder/pruned_support")) {
      nn::Vector<Scalar> kept(encoder_.output_dim() * encoder_.input_dim());
      c.get("encoder/pruned_support", kept);
      encoder_.restrict_support(
          kept.reshaped(encoder_.output_dim(), encoder_.input_dim()).array() != Scalar(0));
      encoder_pruned_ = true;
    }
    c.get("encoder/parameters", encoder_.parameters());
    if (c.contains("encoder/input_shift")) {
      nn::Vector<Scalar> shift(encoder_.input_dim()), inverse_scale(encoder_.input_dim());
      c.get("encoder/input_shift", shift);
      c.get("encoder/input_inverse_scale", inverse_scale);
      encoder_.set_input_standardization(shift, inverse_scale);
    }
    nn::load_adam_state(c, "encoder/adam", encoder_adam_);
    c.get("expert", expert_);
    if (encoder_discriminator_) select_encoder_expert();
    c.get_rng("rng", rng_);
    const auto counters = c.integers("counters");
    if (counters.size() != 5)
      throw FileError(path, "checkpoint entry 'counters' has the wrong size");
    env_steps_ = counters[0];
    discriminator_updates_ = counters[1];
    episodes_ = counters[2];
    events_.next_evaluation = counters[3];
    events_.next_checkpoint = counters[4];
    curve_ = detail::get_learning_curve<EvaluationPoint>(c, "learning_curve");
    detail::get_statistics(c, "statistics", statistic_fields(*this));
    return changes;
  }

  /// Env steps taken so far.
  std::uint64_t env_steps() const { return env_steps_; }
  /// Evaluations so far, in order.
  const std::vector<EvaluationPoint>& learning_curve() const { return curve_; }
  /// Means of the training statistics since the last evaluation.
  const DacStatistics& statistics() const { return statistics_; }
  /// The policy learner.
  const Td3<Scalar>& td3() const { return td3_; }
  /// The learner encoder g.
  Encoder& encoder() { return encoder_; }
  /// The discriminator.
  const Discriminator<Eigen::Dynamic, Scalar>& discriminator() const { return discriminator_; }
  /// The learner's replay buffer (every transition so far, up to its capacity).
  const ReplayBuffer<Scalar>& replay_buffer() const { return buffer_; }
  /// The expert's transitions as D sees them (stacked [z; z'] per column, or z alone).
  const Matrix& expert_inputs() const { return expert_; }
  /// The expert's pairs g's own discriminator sees (with encoder_time_window < 1 or
  /// encoder_stride > 1; else empty), [z_t; t / T; z_{t+k}; (t + k) / T] per column, k the stride.
  const Matrix& encoder_expert_inputs() const { return encoder_expert_; }
  /// The learner's environment.
  Env& environment() { return env_; }
  /// Whether g's rows hold only their strongest entries yet (DacConfig::encoder_prune_step).
  bool encoder_pruned() const { return encoder_pruned_; }

  /// Other starts' evidence for g's prune (DacConfig::encoder_prune_step): the prune then ranks
  /// each row's entries by |W_ij| + pool(i, j) instead of this learner's |W_ij| alone. One start's
  /// choice of an embedding entry's counterpart is noisy this early (the walker's g led with a
  /// joint angle on 4 of 13 tuning seeds at 10k); the summed |W| of several starts of the same
  /// setting at their prune step (`encoder_prune_evidence` of each) is less so. `pool` is output x
  /// input dims, finite and >= 0; it is kept in checkpoints. Throws `InvalidArgument` without a
  /// prune step, after the prune, or on a malformed pool.
  void set_encoder_prune_pool(const Eigen::MatrixXd& pool) {
    const std::string where = "DacLearner::set_encoder_prune_pool: ";
    if (config_.encoder_prune_step == 0)
      throw InvalidArgument(where + "needs DacConfig::encoder_prune_step (there is no prune)");
    if (encoder_pruned_)
      throw InvalidArgument(where + "g is pruned already (now at env step " +
                            std::to_string(env_steps_) + ")");
    if (pool.rows() != encoder_.output_dim() || pool.cols() != encoder_.input_dim())
      throw InvalidArgument(where + "the pool is " + std::to_string(pool.rows()) + " x " +
                            std::to_string(pool.cols()) + ", g's weights " +
                            std::to_string(encoder_.output_dim()) + " x " +
                            std::to_string(encoder_.input_dim()));
    for (Eigen::Index j = 0; j < pool.cols(); ++j)
      for (Eigen::Index i = 0; i < pool.rows(); ++i)
        if (!std::isfinite(pool(i, j)) || pool(i, j) < 0)
          throw InvalidArgument(where + "entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                ") is " + std::to_string(pool(i, j)) +
                                "; a pool is a sum of |W|, finite and >= 0");
    prune_pool_ = pool.cast<Scalar>();
  }

  /// |W| of g, what the prune ranks: this learner's share of another start's prune pool.
  Eigen::MatrixXd encoder_prune_evidence() {
    return encoder_.weights().cwiseAbs().template cast<double>();
  }
  /// The settings (`encoder_support` holds a given encoder's support).
  const DacConfig& config() const { return config_; }

  /// The imitation reward of a batch of learner transitions (observations and next_observations,
  /// observation_dim x B) under the current g and D; with `time_in_embedding` its `contexts`
  /// (1 x B) hold each transition's time t / T, as the learner's replay buffer keeps them; with
  /// `discriminator_stride` k, next_observations hold the states k steps after the observations.
  void rewards(const TransitionBatch<Scalar>& batch, Matrix& out) {
    if (config_.time_in_embedding &&
        (batch.contexts.rows() != 1 || batch.contexts.cols() != batch.observations.cols()))
      throw InvalidArgument("DacLearner::rewards: with time_in_embedding the batch's contexts must "
                            "be 1 x B (each transition's time), got " +
                            std::to_string(batch.contexts.rows()) + " x " +
                            std::to_string(batch.contexts.cols()));
    if (config_.absorbing_terminals &&
        (batch.not_terminal.rows() != 1 || batch.not_terminal.cols() != batch.observations.cols()))
      throw InvalidArgument("DacLearner::rewards: with absorbing_terminals the batch's not_terminal "
                            "must be 1 x B, got " + std::to_string(batch.not_terminal.rows()) +
                            " x " + std::to_string(batch.not_terminal.cols()));
    embed(batch, 0, learner_inputs_, config_.discriminator_stride);
    discriminator_.rewards(learner_inputs_, config_.reward, out);
    if (!config_.absorbing_terminals || (batch.not_terminal.array() != Scalar(0)).all()) return;
    // A terminal transition's reward carries the absorbing state's value, gamma r_a / (1 - gamma):
    // TD3 does not bootstrap there, and staying absorbed earns r_a at every step whatever it does.
    absorbing_input_.setZero(learner_inputs_.rows(), 1);
    absorb(absorbing_input_, 0, true);
    discriminator_.rewards(absorbing_input_, config_.reward, absorbing_reward_);
    const double gamma = config_.td3.discount;
    const auto tail = static_cast<Scalar>(gamma / (1 - gamma) * absorbing_reward_(0, 0));
    for (Eigen::Index j = 0; j < out.cols(); ++j)
      if (batch.not_terminal(0, j) == 0) out(0, j) += tail;
  }

 private:
  DacLearner(Env env, Env evaluation_env, const std::vector<Eigen::MatrixXd>& expert_embedded,
             const DacConfig& config, std::uint64_t seed, std::optional<Encoder> encoder)
      : config_((config.validate(), config)),
        env_(std::move(env)),
        eval_env_(std::move(evaluation_env)),
        rng_(seed),
        expert_(expert_inputs(expert_embedded, config_, rng_, config_.discriminator_stride)),
        encoder_(encoder ? std::move(*encoder)
                         : make_encoder(env_, embedding_dim(expert_embedded), config_, rng_)),
        encoder_adam_({.learning_rate = config_.encoder_learning_rate,
                       .epsilon = config_.encoder_epsilon,
                       .shared_second_moment = config_.encoder_shared_second_moment},
                      encoder_.parameter_count()),
        discriminator_(
            discriminator_config(embedding_dim(expert_embedded) + extra_entries(config_), config_),
            rng_),
        td3_(env_.observation_dim() + (config_.time_in_policy ? 1 : 0), env_.action_dim(),
             config_.td3, rng_),
        buffer_(env_.observation_dim(), env_.action_dim(), config_.td3.buffer_capacity,
                keeps_time() ? 1 : 0),
        time_scale_(1.0 / (config_.learner_horizon > 0
                               ? static_cast<double>(config_.learner_horizon)
                               : static_cast<double>(longest_transitions(expert_embedded)))),
        expert_time_step_(1.0 / static_cast<double>(longest_transitions(expert_embedded))),
        change_scale_(expert_time_step_ / time_scale_),
        events_(config_) {
    if (encoder_.input_dim() != env_.observation_dim() ||
        encoder_.output_dim() != embedding_dim(expert_embedded))
      throw InvalidArgument("DacLearner: the encoder maps " + std::to_string(encoder_.input_dim()) +
                            " -> " + std::to_string(encoder_.output_dim()) +
                            " but the learner state has " + std::to_string(env_.observation_dim()) +
                            " and the expert embedding " +
                            std::to_string(embedding_dim(expert_embedded)) + " dimensions");
    // A given g brings its own support: the settings (what checkpoints record) take it, and
    // refuse another.
    if (encoder) {
      const auto& own = encoder_.config().support;
      if (!config_.encoder_support.size()) {
        config_.encoder_support = own;
      } else if (own.rows() != config_.encoder_support.rows() ||
                 own.cols() != config_.encoder_support.cols() ||
                 (own != config_.encoder_support).any()) {
        throw InvalidArgument(
            "DacLearner: DacConfig::encoder_support differs from the given encoder's support "
            "(build the encoder with encoder_config(config, ...), or leave the setting empty)");
      }
    }
    if (config_.encoder_prune_step > 0 && !encoder_.trainable())
      throw InvalidArgument(
          "DacConfig::encoder_prune_step: the given g is fixed (nothing to prune)");
    if (config_.encoder_prune_step > 0 && config_.encoder_prune_keep > encoder_.input_dim())
      throw InvalidArgument(
          "DacConfig::encoder_prune_keep: " + std::to_string(config_.encoder_prune_keep) +
          " entries per row, but g's rows have " + std::to_string(encoder_.input_dim()));
    if (config_.discriminator.standardize_inputs) discriminator_.standardize(expert_);
    if ((config_.encoder_stride > 1 || config_.discriminator_stride > 1) && change_scale_ != 1.0)
      throw InvalidArgument(
          "DacConfig: a stride (encoder_stride, discriminator_stride) needs the learner's "
          "episodes as long as the demonstrations (learner_horizon " +
          std::to_string(config_.learner_horizon) + ", demonstrations " +
          std::to_string(longest_transitions(expert_embedded)) + " steps)");
    if (config_.encoder_time_window < 1 || config_.encoder_stride > 1) {
      if (config_.encoder_stride > 1)
        expert_strides_ = expert_inputs(expert_embedded, config_, rng_, config_.encoder_stride);
      select_encoder_expert();
      encoder_discriminator_.emplace(discriminator_config(discriminator_.embedding_dim(), config_),
                                     rng_);
      // The scales of all the expert's pairs: the window's own would blow up entries that barely
      // move there.
      if (config_.discriminator.standardize_inputs)
        encoder_discriminator_->standardize(expert_pairs());
    }
  }

  // The expert's pairs of states `encoder_stride` steps apart, as D's inputs.
  const Matrix& expert_pairs() const {
    return config_.encoder_stride > 1 ? expert_strides_ : expert_;
  }

  bool keeps_time() const { return config_.time_in_embedding || config_.time_in_policy; }

  // Entries of D's embedding after g's outputs: the time, then the absorbing indicator.
  static Eigen::Index extra_entries(const DacConfig& config) {
    return (config.time_in_embedding ? 1 : 0) + (config.absorbing_terminals ? 1 : 0);
  }

  // The policy's input: the observation, then its time t / T with `time_in_policy`.
  Eigen::VectorXd policy_input(const typename Env::Observation& observation, std::int64_t t) const {
    if (!config_.time_in_policy) return Eigen::VectorXd(observation);
    const Eigen::Index n = observation.size();
    Eigen::VectorXd input(n + 1);
    // A plain copy: Eigen's copy of a fixed-size vector shorter than an AVX-512 packet into a
    // dynamic one keeps a packet path that GCC 12 flags (-Warray-bounds) though it never runs.
    std::copy_n(observation.data(), n, input.data());
    input(n) = static_cast<double>(t) * time_scale_;
    return input;
  }

  static Eigen::Index embedding_dim(const std::vector<Eigen::MatrixXd>& expert) {
    if (expert.empty()) throw InvalidArgument("DacLearner: no expert trajectories");
    const Eigen::Index d = expert.front().cols();
    if (EmbeddingDim != Eigen::Dynamic && d != EmbeddingDim)
      throw InvalidArgument("DacLearner<Env, " + std::to_string(EmbeddingDim) +
                            ">: the expert embedding has " + std::to_string(d) + " dimensions");
    return d;
  }

  static Eigen::Index longest_transitions(const std::vector<Eigen::MatrixXd>& expert) {
    Eigen::Index longest = 1;
    for (const auto& t : expert) longest = std::max(longest, t.rows() - 1);
    return longest;
  }

  // Pairs of states `span` steps apart (transitions for 1), every k-th start from a random offset
  // per trajectory, stacked as D's inputs.
  static Matrix expert_inputs(const std::vector<Eigen::MatrixXd>& expert, const DacConfig& config,
                              Rng& rng, Eigen::Index span) {
    const Eigen::Index d = embedding_dim(expert);
    if (d <= 0) throw InvalidArgument("DacLearner: the expert embedding has no dimensions");
    std::vector<std::pair<const Eigen::MatrixXd*, Eigen::Index>> kept;
    for (std::size_t i = 0; i < expert.size(); ++i) {
      const auto& t = expert[i];
      if (t.cols() != d || t.rows() < 2)
        throw InvalidArgument("DacLearner: expert trajectory " + std::to_string(i) + " is " +
                              std::to_string(t.rows()) + "x" + std::to_string(t.cols()) +
                              ", expected at least 2 rows (time) and " + std::to_string(d) +
                              " columns");
      if (!t.allFinite())
        throw InvalidArgument("DacLearner: expert trajectory " + std::to_string(i) +
                              " is not finite");
      const auto k = static_cast<std::uint64_t>(config.expert_subsampling);
      if (t.rows() <= span) continue;
      const auto starts = static_cast<std::uint64_t>(t.rows() - span);
      const std::uint64_t offset = rng.uniform_index(std::min(k, starts));
      for (std::uint64_t s = offset; s < starts; s += k)
        kept.emplace_back(&t, static_cast<Eigen::Index>(s));
    }
    if (span > 1 && kept.size() < 2)
      throw InvalidArgument("DacConfig: " + std::to_string(kept.size()) +
                            " expert pairs of states " + std::to_string(span) +
                            " steps apart (encoder_stride, discriminator_stride); a "
                            "discriminator needs at least 2 (a shorter stride)");
    const bool transitions = config.discriminator.transitions;
    const Eigen::Index e = d + extra_entries(config);  // D's embedding (an indicator stays 0)
    const double time_scale = 1.0 / static_cast<double>(longest_transitions(expert));
    Matrix out = Matrix::Zero(transitions ? 2 * e : e, static_cast<Eigen::Index>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j) {
      const auto& [t, s] = kept[j];
      const auto col = static_cast<Eigen::Index>(j);
      out.col(col).head(d) = t->row(s).transpose().template cast<Scalar>();
      if (transitions)
        out.col(col).segment(e, d) = t->row(s + span).transpose().template cast<Scalar>();
      if (config.time_in_embedding) {
        out(d, col) = static_cast<Scalar>(static_cast<double>(s) * time_scale);
        if (transitions)
          out(e + d, col) = static_cast<Scalar>(static_cast<double>(s + span) * time_scale);
      }
    }
    return out;
  }

  static Encoder make_encoder(const Env& env, Eigen::Index d, const DacConfig& config, Rng& rng) {
    check_support(config.encoder_support, d, env.observation_dim());
    return Encoder(encoder_config(config, env.observation_dim(), d), rng);
  }

  static void check_support(const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& support,
                            Eigen::Index d, Eigen::Index learner_dim) {
    if (support.size() && (support.rows() != d || support.cols() != learner_dim))
      throw InvalidArgument("DacConfig::encoder_support: is " + std::to_string(support.rows()) +
                            " x " + std::to_string(support.cols()) + ", expected " +
                            std::to_string(d) + " x " + std::to_string(learner_dim) +
                            " (embedding entries x learner state entries)");
  }

  static DiscriminatorConfig discriminator_config(Eigen::Index d, const DacConfig& config) {
    DiscriminatorConfig c = config.discriminator;
    c.embedding_dim = d;
    return c;
  }

  // D's input for a batch of learner transitions: [g(s); g(s')] or g(s), each with its time after
  // it when `time_in_embedding` (the batch's contexts: 1 x B, the time of s; s' is `steps` later)
  // and the absorbing indicator after that with `absorbing_terminals`, where a terminal
  // transition's s' is the absorbing state, and so are both states of the first `self_loops`
  // columns that are not terminal.
  void embed(const TransitionBatch<Scalar>& batch, Eigen::Index self_loops, Matrix& out,
             Eigen::Index steps = 1) {
    const Matrix& z = embed_states(batch.observations, batch.contexts, Scalar(0), z_, z_extended_);
    if (!config_.discriminator.transitions) {
      out = z;
    } else {
      const Matrix& z_next =
          embed_states(batch.next_observations, batch.contexts,
                       static_cast<Scalar>(static_cast<double>(steps) * expert_time_step_), z_next_,
                       z_next_extended_);
      if (change_scale_ != 1.0) {
        // Over the span of one expert step: g at t / T_L + 1 / T, interpolated along the learner's.
        Matrix& next = extra_entries(config_) > 0 ? z_next_extended_ : z_next_;
        const Eigen::Index d = encoder_.output_dim();
        const auto r = static_cast<Scalar>(change_scale_);
        next.topRows(d) = z_.topRows(d) + r * (next.topRows(d) - z_.topRows(d));
      }
      stack_transitions(z, z_next, out);
    }
    if (!config_.absorbing_terminals) return;
    const bool transitions = config_.discriminator.transitions;
    for (Eigen::Index j = 0; j < out.cols(); ++j)
      if (transitions && batch.not_terminal(0, j) == 0) absorb(out, j, false);
    for (Eigen::Index j = 0; j < out.cols() && self_loops > 0; ++j)
      if (!transitions || batch.not_terminal(0, j) != 0) absorb(out, j, true), --self_loops;
  }

  // Column j of D's learner inputs: its s' becomes the absorbing state, or, with `self_loop`,
  // the whole column becomes the absorbing self-loop (the absorbing state alone for a D on states).
  void absorb(Matrix& inputs, Eigen::Index j, bool self_loop) const {
    const Eigen::Index e = discriminator_.embedding_dim();
    const auto set = [&](Eigen::Index start) {
      inputs.col(j).segment(start, e).setZero();
      inputs(start + e - 1, j) = Scalar(1);
    };
    if (config_.discriminator.transitions) set(e);
    if (self_loop) set(0);
  }

  // With `absorbing_terminals`: zero g's loss gradient where D's inputs are the absorbing state
  // (its indicator is 1 there and 0 wherever g produced the entries).
  void drop_absorbed_gradient(Matrix& gradient) const {
    const Eigen::Index e = discriminator_.embedding_dim();
    for (Eigen::Index start = 0; start < learner_inputs_.rows(); start += e)
      for (Eigen::Index j = 0; j < learner_inputs_.cols(); ++j)
        if (learner_inputs_(start + e - 1, j) == Scalar(1))
          gradient.col(j).segment(start, e).setZero();
  }

  // g(states) into `z`, or, when D's embedding has entries after g's, [g(states); times + later;
  // indicator 0] (as far as they are kept) into `extended` (both workspaces keep their size, so no
  // allocation after the first batch).
  const Matrix& embed_states(const Eigen::Ref<const Matrix>& states, const Matrix& times,
                             Scalar later, Matrix& z, Matrix& extended) {
    encoder_.forward(states, z);
    if (extra_entries(config_) == 0) return z;
    extended.resize(z.rows() + extra_entries(config_), z.cols());
    extended.topRows(z.rows()) = z;
    if (config_.time_in_embedding) extended.row(z.rows()) = times.row(0).array() + later;
    if (config_.absorbing_terminals) extended.bottomRows(1).setZero();
    return extended;
  }

  void run_episode(const RunObserver& observer) {
    const auto explore = [this](const typename Env::Observation& observation, std::int64_t t) {
      return typename Env::Action(td3_.explore(policy_input(observation, t), rng_));
    };
    const auto store = [this](const typename Env::Observation& observation,
                              const typename Env::Action& action, const auto& s, std::int64_t t) {
      if (keeps_time()) {
        const Eigen::Matrix<double, 1, 1> time(static_cast<double>(t) * time_scale_);
        buffer_.add(observation, action, s.reward, s.observation, s.terminated, time);
      } else {
        buffer_.add(observation, action, s.reward, s.observation, s.terminated);
      }
    };
    const auto after_step = [this] {
      if (config_.schedule == UpdateSchedule::per_step && warm()) {
        discriminator_step();
        policy_step();
      }
    };
    const detail::EpisodeEnd episode =
        detail::run_episode(env_, rng_, env_steps_,
                            {config_.td3.random_steps, config_.max_episode_steps, detail::no_stop},
                            explore, store, after_step);
    ++episodes_;
    if (config_.schedule == UpdateSchedule::per_episode && warm()) {
      for (std::int64_t i = 0; i < episode.steps; ++i) discriminator_step();
      for (std::int64_t i = 0; i < episode.steps; ++i) policy_step();
    }
    if (config_.encoder_prune_step > 0 && !encoder_pruned_ &&
        env_steps_ >= config_.encoder_prune_step)
      prune_encoder();
    events_.at_episode_end(env_steps_, episode.episode_return, config_, observer,
                           [this] { record_evaluation(); });
  }

  // Each row of g keeps its encoder_prune_keep largest |W_ij| (+ the pool's, if one is set)
  // within its support (the first entry among equals), at their values.
  void prune_encoder() {
    const typename Encoder::WeightMatrix w = encoder_.weights();
    Matrix score = w.cwiseAbs();
    if (prune_pool_.size()) score += prune_pool_;
    const auto& allowed = encoder_.config().support;
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> kept =
        Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(w.rows(), w.cols(), false);
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      std::vector<Eigen::Index> order;
      for (Eigen::Index j = 0; j < w.cols(); ++j)
        if (!allowed.size() || allowed(i, j)) order.push_back(j);
      std::stable_sort(order.begin(), order.end(),
                       [&](Eigen::Index a, Eigen::Index b) { return score(i, a) > score(i, b); });
      const auto keep = std::min<std::size_t>(order.size(), config_.encoder_prune_keep);
      for (std::size_t k = 0; k < keep; ++k) kept(i, order[k]) = true;
    }
    encoder_.restrict_support(kept);
    encoder_pruned_ = true;
    if (config_.encoder_prune_unit_gain) set_unit_gain(kept);
  }

  // Each row's kept entry maps the learner's raw entry at gain 1, with the kept weight's sign (see
  // encoder_prune_unit_gain).
  void set_unit_gain(const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& kept) {
    const typename Encoder::WeightMatrix w = encoder_.weights();
    nn::Matrix<Scalar> unit = nn::Matrix<Scalar>::Zero(kept.rows(), kept.cols());
    for (Eigen::Index i = 0; i < kept.rows(); ++i)
      for (Eigen::Index j = 0; j < kept.cols(); ++j)
        if (kept(i, j))
          unit(i, j) =
              (w(i, j) < 0 ? Scalar(-1) : Scalar(1)) *
              (encoder_.standardizes_inputs() ? Scalar(1) / encoder_.input_inverse_scale()(j)
                                              : Scalar(1));
    try {
      encoder_.set_weights(unit);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("DacConfig::encoder_prune_unit_gain: at env step " +
                            std::to_string(env_steps_) + " the unit gain is outside g's range (" +
                            e.what() + "); a larger encoder_bound fits it");
    }
  }

  bool encoder_gain_fixed() const { return encoder_pruned_ && config_.encoder_prune_unit_gain; }

  bool warm() const { return env_steps_ >= config_.td3.random_steps; }

  void discriminator_step() {
    // Once, before the first update: the buffer then holds the warm-up's states.
    if (config_.standardize_encoder_inputs && encoder_.trainable() &&
        !encoder_.standardizes_inputs()) {
      if (config_.scale_encoder_inputs_by_step)
        encoder_.standardize_inputs_by_steps(buffer_.observations(), buffer_.next_observations());
      else
        encoder_.standardize_inputs(buffer_.observations());
      if (!config_.center_encoder_inputs)
        encoder_.set_input_standardization(nn::Vector<Scalar>::Zero(encoder_.input_dim()),
                                           encoder_.input_inverse_scale());
    }
    if (config_.encoder_recentering_every > 0 && encoder_.standardizes_inputs() &&
        discriminator_updates_ % config_.encoder_recentering_every == 0)
      recenter_encoder_inputs();
    const Eigen::Index stride = config_.discriminator_stride;
    Eigen::Index b = config_.discriminator_batch;
    if (stride > 1)
      b = sample_pairs(b, stride, 1.0, learner_batch_);  // s' is s_{t+k}
    else
      buffer_.sample(b, rng_, learner_batch_);
    if (b == 0) return;
    expert_batch_.resize(expert_.rows(), b);
    for (Eigen::Index j = 0; j < b; ++j)
      expert_batch_.col(j) = expert_.col(static_cast<Eigen::Index>(
          rng_.uniform_index(static_cast<std::uint64_t>(expert_.cols()))));
    // As many absorbing self-loops as terminal transitions (see absorbing_terminals).
    const auto terminals = config_.absorbing_terminals
                               ? static_cast<Eigen::Index>((learner_batch_.not_terminal.array() ==
                                                            Scalar(0)).count())
                               : Eigen::Index(0);
    embed(learner_batch_, terminals, learner_inputs_, stride);
    const DiscriminatorStats stats = discriminator_.update(expert_batch_, learner_inputs_, rng_);
    if (!std::isfinite(stats.loss))
      throw NumericalError("DacLearner: the discriminator loss is not finite (" +
                           std::to_string(stats.loss) + ") at env step " +
                           std::to_string(env_steps_) + "; training stopped");
    running_.discriminator_loss.add(stats.loss);
    running_.discriminator_accuracy.add(stats.accuracy);
    running_.expert_accuracy.add(stats.expert_accuracy);
    running_.learner_accuracy.add(stats.policy_accuracy);
    running_.gradient_penalty.add(stats.penalty);
    // On g(s) of this batch (in z_), which g's step below also prices.
    running_.encoder_dependence.add(correlation_log_det_price<Scalar>(z_, decorrelation_gradient_));
    if (encoder_discriminator_) encoder_discriminator_step();
    ++discriminator_updates_;
    if (config_.train_encoder && encoder_.trainable() &&
        env_steps_ >= config_.encoder_start_steps && !encoder_gain_fixed() &&
        discriminator_updates_ % config_.encoder_every == 0) {
      encoder_.zero_gradients();
      if (encoder_discriminator_) {
        if (encoder_batch_ready_)
          add_encoder_gradient(*encoder_discriminator_, encoder_inputs_, encoder_first_, false);
        if (config_.encoder_decorrelation > 0) {
          decorrelation_gradient_ *= static_cast<Scalar>(config_.encoder_decorrelation);
          encoder_.backward(learner_batch_.observations, decorrelation_gradient_);
        }
      } else {
        add_encoder_gradient(discriminator_, learner_inputs_, learner_batch_,
                             config_.encoder_decorrelation > 0);
      }
      if (config_.encoder_weight_decay > 0 || config_.encoder_weight_l1 > 0)
        encoder_.add_weight_penalty_gradient(static_cast<Scalar>(config_.encoder_weight_decay),
                                             static_cast<Scalar>(config_.encoder_weight_l1));
      if (!encoder_.gradients().allFinite())
        throw NumericalError("DacLearner: the encoder gradient is not finite at env step " +
                             std::to_string(env_steps_) + "; training stopped");
      encoder_adam_.step(encoder_.parameters(), encoder_.gradients());
      encoder_.clamp_to_logit_bound();
    }
  }

  // g's input shift <- the mean of the buffer's states (summed in double, column by column: the
  // buffer holds up to a million of them).
  void recenter_encoder_inputs() {
    const auto states = buffer_.observations();
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(states.rows());
    for (Eigen::Index j = 0; j < states.cols(); ++j) sum += states.col(j).template cast<double>();
    encoder_.set_input_standardization(
        (sum / static_cast<double>(states.cols())).template cast<Scalar>(),
        encoder_.input_inverse_scale());
  }

  // Adds to g's gradients those of its loss for fooling `d` on the learner `batch`, whose D inputs
  // `inputs` d saw in its last update; with `price`, plus the price on g's outputs over that batch.
  void add_encoder_gradient(Discriminator<Eigen::Dynamic, Scalar>& d, const Matrix& inputs,
                            const TransitionBatch<Scalar>& batch, bool price) {
    // g's loss gradient with respect to D's inputs [z; z'] (or z), each z of D's embedding size
    // (g's outputs, then the time when `time_in_embedding`).
    if (config_.encoder_loss == EncoderLoss::minimax) {
      encoder_gradient_ = -d.policy_input_gradient();
    } else {
      // On D after its step: the loss differs from D's, so its gradient needs a pass of its own.
      encoder_gradient_ = d.non_saturating_input_gradient(inputs);
    }
    const Eigen::Index n = encoder_.output_dim(), e = d.embedding_dim();
    if (config_.encoder_fits_change_only) keep_change_path(encoder_gradient_, e);
    if (config_.absorbing_terminals) drop_absorbed_gradient(encoder_gradient_);
    if (config_.discriminator.transitions && change_scale_ != 1.0) {
      // Through D's z' = (1 - r) g(s) + r g(s'), r = T_L / T (see embed).
      const auto r = static_cast<Scalar>(change_scale_);
      encoder_gradient_.topRows(n) += (Scalar(1) - r) * encoder_gradient_.middleRows(e, n);
      encoder_gradient_.middleRows(e, n) *= r;
    }
    if (price)
      encoder_gradient_.topRows(n) +=
          static_cast<Scalar>(config_.encoder_decorrelation) * decorrelation_gradient_;
    encoder_.backward(batch.observations, encoder_gradient_.topRows(n));
    if (config_.discriminator.transitions)
      encoder_.backward(batch.next_observations, encoder_gradient_.middleRows(e, n));
  }

  // Up to `count` learner pairs of states `span` steps apart in one episode that start inside the
  // first `window` of it, into `out`: each pair as one transition, the first's (s, a, r, t) with
  // the last's s' (whatever goes through s' then goes through the later state). They are drawn
  // from the buffer, which holds whole episodes, so about count / window draws give a batch (a
  // shorter one when fewer fall inside or an episode ends within the span). Returns how many.
  Eigen::Index sample_pairs(Eigen::Index count, Eigen::Index span, double window,
                            TransitionBatch<Scalar>& out) {
    const auto draws =
        static_cast<Eigen::Index>(std::ceil(1.25 * static_cast<double>(count) / window));
    // One episode: the later transition's time (t / T_L) is span - 1 steps after the first's.
    const auto gap = static_cast<Scalar>(static_cast<double>(span - 1) * time_scale_);
    const auto tolerance = static_cast<Scalar>(0.5 * time_scale_);
    const auto start = static_cast<Scalar>(window);
    const Eigen::Index kept = buffer_.sample_spans(
        count, std::min<Eigen::Index>(draws, buffer_.size()), span, rng_, out, pair_last_,
        [=](const Scalar* first, const Scalar* last) {
          return first[0] < start && std::abs(last[0] - first[0] - gap) < tolerance;
        });
    out.next_observations.swap(pair_last_.next_observations);
    return kept;
  }

  // One step of g's own D (encoder_time_window < 1 or encoder_stride > 1) on pairs of learner
  // states `encoder_stride` steps apart that start inside the window (no step below 2 pairs).
  void encoder_discriminator_step() {
    const Eigen::Index b = config_.discriminator_batch, span = config_.encoder_stride;
    const Eigen::Index k = sample_pairs(b, span, config_.encoder_time_window, encoder_first_);
    encoder_batch_ready_ = k >= 2;
    if (!encoder_batch_ready_) return;
    encoder_expert_batch_.resize(encoder_expert_.rows(), k);
    for (Eigen::Index i = 0; i < k; ++i)
      encoder_expert_batch_.col(i) = encoder_expert_.col(static_cast<Eigen::Index>(
          rng_.uniform_index(static_cast<std::uint64_t>(encoder_expert_.cols()))));
    embed(encoder_first_, 0, encoder_inputs_, span);
    const DiscriminatorStats stats =
        encoder_discriminator_->update(encoder_expert_batch_, encoder_inputs_, rng_);
    if (!std::isfinite(stats.loss))
      throw NumericalError("DacLearner: g's discriminator's loss is not finite (" +
                           std::to_string(stats.loss) + ") at env step " +
                           std::to_string(env_steps_) + "; training stopped");
  }

  // The expert's pairs that start inside `encoder_time_window` (their time entry, right after g's
  // d outputs in D's [z; t; z'; t']).
  void select_encoder_expert() {
    const auto window = static_cast<Scalar>(config_.encoder_time_window);
    const Eigen::Index t = encoder_.output_dim();
    const Matrix& pairs = expert_pairs();
    std::vector<Eigen::Index> kept;
    for (Eigen::Index j = 0; j < pairs.cols(); ++j)
      if (pairs(t, j) < window) kept.push_back(j);
    if (kept.size() < 2)
      throw InvalidArgument("DacConfig::encoder_time_window: " + std::to_string(kept.size()) +
                            " expert transitions lie within the first " +
                            std::to_string(config_.encoder_time_window) +
                            " of the episodes; g's discriminator needs at least 2");
    encoder_expert_.resize(pairs.rows(), std::ssize(kept));
    for (Eigen::Index i = 0; i < std::ssize(kept); ++i) encoder_expert_.col(i) = pairs.col(kept[i]);
  }

  void policy_step() {
    if (config_.discriminator_stride > 1) {
      // The reward on (s_t, s_{t+k}); TD3 then trains on the transition at t, its own s' back.
      if (sample_pairs(config_.td3.batch_size, config_.discriminator_stride, 1.0, policy_batch_) ==
          0)
        return;
      rewards(policy_batch_, reward_row_);
      policy_batch_.next_observations.swap(pair_last_.next_observations);
    } else {
      buffer_.sample(config_.td3.batch_size, rng_, policy_batch_);
      rewards(policy_batch_, reward_row_);
    }
    policy_batch_.rewards = reward_row_;
    td3_.apply_learning_rate_schedule(env_steps_);
    const Td3Losses losses =
        td3_.update(config_.time_in_policy ? with_time(policy_batch_) : policy_batch_, rng_);
    running_.critic_loss.add(losses.critic);
    const double mean = static_cast<double>(reward_row_.mean());
    running_.mean_reward.add(mean);
    running_.reward_spread.add(std::sqrt(
        (reward_row_.array().template cast<double>() - mean).square().mean()));
  }

  // The batch as the timed policy sees it: states [s; t / T] and [s'; (t + 1) / T], in a kept
  // workspace (same sizes every step, so no allocation).
  const TransitionBatch<Scalar>& with_time(const TransitionBatch<Scalar>& batch) {
    const Eigen::Index n = batch.observations.rows(), b = batch.observations.cols();
    auto& timed = timed_batch_;
    timed.observations.resize(n + 1, b);
    timed.next_observations.resize(n + 1, b);
    timed.observations.topRows(n) = batch.observations;
    timed.observations.row(n) = batch.contexts.row(0);
    timed.next_observations.topRows(n) = batch.next_observations;
    timed.next_observations.row(n) =
        batch.contexts.row(0).array() + static_cast<Scalar>(time_scale_);
    timed.actions = batch.actions;
    timed.rewards = batch.rewards;
    timed.not_terminal = batch.not_terminal;
    return timed;
  }

  void record_evaluation() {
    const Evaluation e = evaluate_policy();
    curve_.push_back({env_steps_, e.mean, e.standard_error});
    for (const auto& [running, statistic] : statistic_fields(*this)) *statistic = running->take();
  }

  DacConfig config_;
  Env env_, eval_env_;
  Rng rng_;
  Matrix expert_;
  Encoder encoder_;
  nn::Adam<Scalar> encoder_adam_;
  Discriminator<Eigen::Dynamic, Scalar> discriminator_;
  // g's own D (encoder_time_window < 1 or encoder_stride > 1).
  std::optional<Discriminator<Eigen::Dynamic, Scalar>> encoder_discriminator_;
  Matrix expert_strides_;  // the expert's pairs encoder_stride apart (with encoder_stride > 1)
  Matrix encoder_expert_;  // the pairs (expert_pairs()) that start inside encoder_time_window
  bool encoder_pruned_ = false;  // g's rows hold only their strongest entries (encoder_prune_step)
  Matrix prune_pool_;            // other starts' |W| the prune adds to g's (empty: none)
  bool encoder_batch_ready_ = false;  // g's D took its last step on a batch (encoder_inputs_)
  Td3<Scalar> td3_;
  ReplayBuffer<Scalar> buffer_;
  double time_scale_;  // 1 / T_L of the learner's time (time_in_embedding, time_in_policy)
  double expert_time_step_;  // 1 / T, one expert step in normalised time
  double change_scale_;      // T_L / T: a learner step as a share of the span of an expert step
  std::uint64_t env_steps_ = 0, discriminator_updates_ = 0, episodes_ = 0;
  detail::LearnerEvents events_;
  std::vector<EvaluationPoint> curve_;
  DacStatistics statistics_;
  struct {
    detail::RunningMean discriminator_loss, discriminator_accuracy, expert_accuracy,
        learner_accuracy, gradient_penalty, critic_loss, mean_reward, reward_spread,
        encoder_dependence;
  } running_;  // since the last evaluation
  // Each running mean with the statistic it is taken into (const for a const learner).
  template <class Self>
  static auto statistic_fields(Self& self) {
    auto& r = self.running_;
    auto& s = self.statistics_;
    return std::array{std::pair{&r.discriminator_loss, &s.discriminator_loss},
                      std::pair{&r.discriminator_accuracy, &s.discriminator_accuracy},
                      std::pair{&r.expert_accuracy, &s.expert_accuracy},
                      std::pair{&r.learner_accuracy, &s.learner_accuracy},
                      std::pair{&r.gradient_penalty, &s.gradient_penalty},
                      std::pair{&r.critic_loss, &s.critic_loss},
                      std::pair{&r.mean_reward, &s.mean_reward},
                      std::pair{&r.reward_spread, &s.reward_spread},
                      std::pair{&r.encoder_dependence, &s.encoder_dependence}};
  }
  // Workspace.
  TransitionBatch<Scalar> learner_batch_, policy_batch_, timed_batch_, encoder_first_, pair_last_;
  Matrix expert_batch_, learner_inputs_, z_, z_next_, z_extended_, z_next_extended_, reward_row_,
      encoder_gradient_, decorrelation_gradient_, absorbing_input_, absorbing_reward_,
      encoder_expert_batch_, encoder_inputs_;
};

}  // namespace udil
