#pragma once
/// @file
/// The adversarial learner's settings (D, g, the expert data) on the command lines of the UDIL
/// programs (udil-walker-imitate, udil-sweep-imitate, udil-toy-cross-domain): one set of option
/// names, bound to a `DacConfig` whose values --help shows as the defaults.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <udil/imitation/affine_encoder.hpp>
#include <udil/rl/dac_learner.hpp>

namespace udil::examples {

/// What the options set: `config` directly, except g's step size, schedule and bias, whose
/// defaults differ by learner in the paper (its table 3) and are resolved after parsing.
struct AdversarialOptions {
  DacConfig config;                      ///< Bound to the options; its values are the defaults.
  std::optional<double> encoder_lr;      ///< Unset: the program's default for the learner.
  std::optional<int> encoder_every;      ///< Unset: likewise.
  std::optional<bool> encoder_bias;      ///< Unset: likewise.

  /// `config` with g's three settings, each from its option or else the given default.
  DacConfig resolve(double default_lr, int default_every, bool default_bias) const {
    DacConfig c = config;
    c.encoder_learning_rate = encoder_lr.value_or(default_lr);
    c.encoder_every = encoder_every.value_or(default_every);
    c.encoder_bias = encoder_bias.value_or(default_bias);
    return c;
  }
  /// `config` with g's three settings from their options or else `config`'s own.
  DacConfig resolve() const {
    return resolve(config.encoder_learning_rate, config.encoder_every, config.encoder_bias);
  }
};

/// The --discriminator-input choice that `d`'s features and standardisation make.
inline std::string discriminator_input_name(const DiscriminatorConfig& d) {
  const std::string form = d.features == TransitionFeatures::difference ? "difference"
                           : d.features == TransitionFeatures::change   ? "change"
                                                                        : "stacked";
  if (!d.standardize_inputs) return form;
  return form == "stacked" ? "standardized" : "standardized-" + form;
}

/// Adds the options of `o` to `app`. `learner_defaults` says what g's step size, schedule and bias
/// default to when they are not given (e.g. "the paper's for the learner: ..."); empty: `o.config`'s
/// values.
inline void add_adversarial_options(CLI::App& app, AdversarialOptions& o,
                                    const std::string& learner_defaults = "") {
  DacConfig& c = o.config;
  const auto default_of = [&](const auto& value) {
    std::ostringstream s;
    s << std::boolalpha << value;
    return " (default: " + (learner_defaults.empty() ? s.str() : learner_defaults) + ")";
  };
  app.add_option("--encoder-lr", o.encoder_lr,
                 "Adam step size of g" + default_of(c.encoder_learning_rate))
      ->check(CLI::PositiveNumber);
  app.add_option("--encoder-epsilon", c.encoder_epsilon,
                 "Adam's epsilon for g; well above g's gradient, its step scales with the gradient "
                 "(momentum SGD with step lr / epsilon) instead of being about lr for every entry "
                 "(the paper: Adam's 1e-8)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--encoder-shared-second-moment", c.encoder_shared_second_moment,
               "g's Adam divides each entry's step by the root of the mean second moment over all "
               "of g instead of its own, so entries move in proportion to their gradients (the "
               "paper: per entry)");
  app.add_option("--encoder-weight-decay", c.encoder_weight_decay,
                 "c of c sum W_ij^2 on g's weights in g's loss: D cannot tell a slow learner under "
                 "a large g from a fast one under a small g; the price prefers the small g (the "
                 "paper: 0)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--encoder-l1", c.encoder_weight_l1,
                 "c of c sum |W_ij| on g's weights in g's loss: pulls every entry toward 0 "
                 "equally, so g keeps the entries D's gradient holds (the paper: 0)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--encoder-prune-step", c.encoder_prune_step,
                 "at the end of the episode reaching this many env steps, each row of g keeps only "
                 "its --encoder-prune-keep largest entries, the others held at 0 from then on "
                 "(0: never, the paper)")
      ->capture_default_str();
  app.add_option("--encoder-prune-keep", c.encoder_prune_keep,
                 "entries each row of g keeps when --encoder-prune-step prunes it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--encoder-prune-unit-gain", c.encoder_prune_unit_gain,
               "with --encoder-prune-step (keep 1): the pruned g maps each kept learner entry at "
               "gain 1 in its own units and learns no more (off: g keeps learning its scale)");
  app.add_option("--encoder-every", o.encoder_every,
                 "D steps per g step" + default_of(c.encoder_every))
      ->check(CLI::PositiveNumber);
  app.add_option("--encoder-bias", o.encoder_bias,
                 "learn a bias in g, true or false" + default_of(c.encoder_bias));
  app.add_option("--encoder-start", c.encoder_start_steps,
                 "env steps before g's first step; until then D and the policy learn with g at "
                 "its initialisation (the paper: 0)")
      ->capture_default_str();
  app.add_option("--encoder-bound", c.encoder_bound, "bound on |W_ij| and |b_i| of g (the paper: 5)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  const std::map<std::string, WeightRange> ranges{{"symmetric", WeightRange::symmetric},
                                                  {"nonnegative", WeightRange::nonnegative},
                                                  {"simplex", WeightRange::simplex}};
  app.add_option("--encoder-range", c.encoder_range,
                 "interval of g's entries: symmetric (-bound, bound) or nonnegative (0, bound), "
                 "which fixes every weight's sign (both fit the paper's 'sigmoid that scales the "
                 "weights'), or simplex: each row of W a scale in (0, bound) times shares that sum "
                 "to 1, so its entries compete")
      ->transform(CLI::CheckedTransformer(ranges))
      ->default_str(std::find_if(ranges.begin(), ranges.end(), [&](const auto& r) {
                      return r.second == c.encoder_range;
                    })->first);
  app.add_option("--encoder-initial-weight", c.encoder_initial_weight,
                 "where g's weights start, strictly inside --encoder-range (default: its centre, "
                 "0 or bound / 2; simplex: equal shares of a scale bound / 2)");
  app.add_option("--encoder-logit-bound", c.encoder_logit_bound,
                 "keep g's raw parameters theta within +- this (W = squash(theta)), so an entry "
                 "driven to an end of its range can come back (default: unbounded, the paper)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--standardize-encoder-inputs", c.standardize_encoder_inputs,
               "g acts on the learner's states standardised by the warm-up's mean and sd (the "
               "paper: raw states)");
  app.add_flag_callback(
      "--uncentered-encoder-inputs", [&c] { c.center_encoder_inputs = false; },
      "with --standardize-encoder-inputs: divide by the warm-up's sd only, keeping each entry's "
      "zero (a learner ahead of its start has a positive torso_x)");
  app.add_option("--encoder-recentering", c.encoder_recentering_every,
                 "with --standardize-encoder-inputs: every N D updates, centre g's inputs on the "
                 "mean of the replay buffer's states instead of the warm-up's (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--step-scaled-encoder-inputs", c.scale_encoder_inputs_by_step,
               "with --standardize-encoder-inputs: divide each entry by the sd of its change per "
               "step on the warm-up, not of its value (a steadily drifting torso_x then weighs as "
               "much per step as a jumping velocity)");
  app.add_option("--gradient-penalty", c.discriminator.gradient_penalty,
                 "WGAN-GP coefficient of D (DAC: 10)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--discriminator-hidden", c.discriminator.hidden,
                 "widths of D's hidden layers, e.g. 64 64 (DAC: 256 256)")
      ->expected(1, -1)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  DiscriminatorConfig& d = c.discriminator;
  app.add_option_function<std::string>(
         "--discriminator-input",
         [&d](const std::string& choice) {
           const std::string prefix = "standardized-";
           d.standardize_inputs = choice.rfind("standardized", 0) == 0;
           const std::string form = choice == "standardized" ? "stacked"
                                    : d.standardize_inputs   ? choice.substr(prefix.size())
                                                             : choice;
           d.features = form == "difference" ? TransitionFeatures::difference
                        : form == "change"   ? TransitionFeatures::change
                                             : TransitionFeatures::stacked;
         },
         "what D sees of a transition: stacked [z; z'] (DAC, the paper), difference [z; z' - z] "
         "or change z' - z alone (blind to where z is); standardized, standardized-difference "
         "and standardized-change standardise each feature by the expert's mean and sd")
      ->check(CLI::IsMember({"stacked", "difference", "change", "standardized",
                             "standardized-difference", "standardized-change"}))
      ->default_str(discriminator_input_name(d));
  const std::map<std::string, EncoderLoss> losses{{"minimax", EncoderLoss::minimax},
                                                  {"non-saturating", EncoderLoss::non_saturating}};
  app.add_option("--encoder-loss", c.encoder_loss,
                 "what g minimises: minimax (minus D's loss, the paper) or non-saturating "
                 "(softplus(-D) of the learner's samples; its gradient does not vanish where D is "
                 "sure)")
      ->transform(CLI::CheckedTransformer(losses))
      ->default_str(c.encoder_loss == EncoderLoss::minimax ? "minimax" : "non-saturating");
  app.add_flag("--encoder-fits-change-only", c.encoder_fits_change_only,
               "g fools D through the change z' - z alone (D and the reward still see the level "
               "z); needs --discriminator-input difference or standardized-difference");
  app.add_option("--decorrelation", c.encoder_decorrelation,
                 "weight of -log det of the correlation of g's outputs over each batch in g's "
                 "loss: keeps g's outputs from folding onto one direction (the paper: 0)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--encoder-time-window", c.encoder_time_window,
                 "g plays against a discriminator of its own that sees only transitions with "
                 "t / T below this share of the episode, before the task's objects move (D and "
                 "the reward see every time); needs --time-in-embedding (the paper: 1, g fools "
                 "D on every transition)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--encoder-stride", c.encoder_stride,
                 "g plays against a discriminator of its own on pairs of states this many steps "
                 "apart in one episode (D and the reward see single steps): a gait's periodic "
                 "angles cancel over a long stride, a torso's progress adds up; needs "
                 "--time-in-embedding (the paper: 1, single steps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--discriminator-stride", c.discriminator_stride,
                 "D compares pairs of states this many steps apart in one episode and rewards "
                 "each transition with its verdict on the pair that starts there: a gait's "
                 "jitter in z averages out over a long stride, its progress adds up; needs "
                 "--time-in-embedding (the paper: 1, single transitions)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--time-in-embedding,!--no-time-in-embedding", c.time_in_embedding,
               std::string("D sees each transition's time in its episode (t / T, T the "
                           "demonstrations' length) beside z, from the demonstration's row and the "
                           "learner's step count, never from g (default: ") +
                   (c.time_in_embedding ? "yes" : "no") + "; the paper: no)");
  app.add_flag("--time-in-policy", c.time_in_policy,
               "the policy and its critics see the time t / T after the state (with "
               "--time-in-embedding the reward depends on it; the paper: no)");
  app.add_option("--expert-subsampling", c.expert_subsampling,
                 "keep every k-th expert transition (DAC: 20; 1 keeps all)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

}  // namespace udil::examples
