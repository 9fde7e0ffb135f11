#pragma once
/// @file
/// A replay buffer of raw learner transitions (s, a, r_env, s', terminated), one column per
/// transition in the networks' scalar type, so a minibatch is a gather of contiguous columns.
/// Rewards for imitation are never stored: learners recompute them from the current discriminator
/// for every minibatch. A buffer may also keep a context per transition that is not part of the
/// state (e.g. its time in the episode), which a learner's reward can read.

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/checkpoint.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>

namespace udil {

/// A minibatch of transitions; every matrix has one column per sample.
template <class Scalar>
struct TransitionBatch {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix observations;       ///< observation_dim x B.
  Matrix actions;            ///< action_dim x B.
  Matrix rewards;            ///< 1 x B: the environment's reward.
  Matrix next_observations;  ///< observation_dim x B.
  Matrix not_terminal;       ///< 1 x B: 0 where the episode terminated (no bootstrap), else 1.
  Matrix contexts;           ///< context_dim x B (0 x B for a buffer without contexts).

  /// Throws InvalidArgument naming `who` unless every matrix but `contexts` has B columns and the
  /// observations and actions have `observation_dim` and `action_dim` rows.
  void check_shapes(Eigen::Index observation_dim, Eigen::Index action_dim,
                    const std::string& who) const {
    const Eigen::Index b = observations.cols();
    if (observations.rows() != observation_dim || actions.rows() != action_dim ||
        next_observations.rows() != observation_dim || actions.cols() != b || rewards.cols() != b ||
        next_observations.cols() != b || not_terminal.cols() != b)
      throw InvalidArgument(who + ": batch shapes do not match the agent (observation_dim " +
                            std::to_string(observation_dim) + ", action_dim " +
                            std::to_string(action_dim) + ")");
  }
};

/// A fixed-capacity ring buffer of transitions; the oldest are overwritten once it is full.
template <class Scalar = float>
class ReplayBuffer {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// An empty buffer for `capacity` transitions of the given dimensions, each with a context of
  /// `context_dim` values (0: none).
  ReplayBuffer(Eigen::Index observation_dim, Eigen::Index action_dim, Eigen::Index capacity,
               Eigen::Index context_dim = 0)
      : observation_dim_(observation_dim), action_dim_(action_dim), context_dim_(context_dim) {
    if (observation_dim <= 0 || action_dim <= 0 || capacity <= 0 || context_dim < 0)
      throw InvalidArgument(
          "ReplayBuffer: observation_dim, action_dim and capacity must be positive and "
          "context_dim non-negative (got " +
          std::to_string(observation_dim) + ", " + std::to_string(action_dim) + ", " +
          std::to_string(capacity) + ", " + std::to_string(context_dim) + ")");
    storage_.resize(2 * observation_dim + action_dim + 2 + context_dim, capacity);
  }

  /// Append one transition. `terminated` is true only for a real terminal state, never for a
  /// time-limit end. Only for a buffer without contexts.
  template <class O, class A, class N>
  void add(const Eigen::MatrixBase<O>& observation, const Eigen::MatrixBase<A>& action,
           double reward, const Eigen::MatrixBase<N>& next_observation, bool terminated) {
    if (context_dim_ != 0)
      throw InvalidArgument("ReplayBuffer::add: this buffer keeps a context of " +
                            std::to_string(context_dim_) + " values per transition; pass it");
    put(observation, action, reward, next_observation, terminated);
  }

  /// Append one transition with its context (`context_dim` values).
  template <class O, class A, class N, class C>
  void add(const Eigen::MatrixBase<O>& observation, const Eigen::MatrixBase<A>& action,
           double reward, const Eigen::MatrixBase<N>& next_observation, bool terminated,
           const Eigen::MatrixBase<C>& context) {
    if (context.size() != context_dim_)
      throw InvalidArgument("ReplayBuffer::add: expected a context of " +
                            std::to_string(context_dim_) + " values, got " +
                            std::to_string(context.size()));
    check_sizes(observation.size(), action.size(), next_observation.size());
    storage_.col(cursor_).segment(context_row(), context_dim_) = context.template cast<Scalar>();
    put(observation, action, reward, next_observation, terminated);
  }

  /// Draw `batch_size` transitions uniformly with replacement into `out` (resized as needed).
  void sample(Eigen::Index batch_size, Rng& rng, TransitionBatch<Scalar>& out) const {
    if (size_ == 0) throw InvalidArgument("ReplayBuffer::sample: the buffer is empty");
    resize(out, batch_size);
    for (Eigen::Index j = 0; j < batch_size; ++j) copy(draw(rng), j, out);
  }

  /// Draw `draws` transitions i uniformly with replacement and keep, in order, up to `batch_size`
  /// of them with the transition j stored `span - 1` after i, where one was (j = i for span 1) and
  /// `keep(const Scalar* context_i, const Scalar* context_j)` accepts the pair: i into `first`, j
  /// into `last`, copying no other. Within one episode, first's s and last's s' are `span` steps
  /// apart; whether i and j belong to one is for `keep` to tell from their contexts (e.g. their
  /// times). Returns how many were kept (each batch holds that many columns). Always draws `draws`
  /// times, so the random stream does not depend on what is kept.
  template <class Keep>
  Eigen::Index sample_spans(Eigen::Index batch_size, Eigen::Index draws, Eigen::Index span,
                            Rng& rng, TransitionBatch<Scalar>& first, TransitionBatch<Scalar>& last,
                            Keep keep) const {
    if (size_ == 0) throw InvalidArgument("ReplayBuffer::sample_spans: the buffer is empty");
    if (span < 1)
      throw InvalidArgument("ReplayBuffer::sample_spans: span must be >= 1, got " +
                            std::to_string(span));
    resize(first, batch_size);
    resize(last, batch_size);
    Eigen::Index kept = 0;
    for (Eigen::Index d = 0; d < draws; ++d) {
      const Eigen::Index i = draw(rng);
      // Transitions stored after i: the newest is at cursor_ - 1 (size_ - 1 before wrap-around).
      const Eigen::Index later = (cursor_ - 1 - i + capacity()) % capacity();
      if (kept == batch_size || later < span - 1) continue;
      const Eigen::Index j = (i + span - 1) % capacity();
      if (!keep(context(i), context(j))) continue;
      copy(i, kept, first);
      copy(j, kept++, last);
    }
    resize(first, kept);
    resize(last, kept);
    return kept;
  }

  /// Number of stored transitions.
  Eigen::Index size() const { return size_; }
  /// Maximum number of stored transitions.
  Eigen::Index capacity() const { return storage_.cols(); }
  /// Observation size.
  Eigen::Index observation_dim() const { return observation_dim_; }
  /// Action size.
  Eigen::Index action_dim() const { return action_dim_; }
  /// Context size (0: none).
  Eigen::Index context_dim() const { return context_dim_; }

  /// All stored observations, observation_dim x size (oldest first only before wrap-around).
  auto observations() const { return storage_.topLeftCorner(observation_dim_, size_); }
  /// All stored next observations, observation_dim x size.
  auto next_observations() const {
    return storage_.block(next_observation_row(), 0, observation_dim_, size_);
  }
  /// All stored contexts, context_dim x size.
  auto contexts() const { return storage_.block(context_row(), 0, context_dim_, size_); }

  /// Save the contents under `prefix` in a checkpoint.
  void save(Checkpoint& c, const std::string& prefix) const {
    c.put(prefix + "observations", observations());
    c.put(prefix + "actions", storage_.block(action_row(), 0, action_dim_, size_));
    c.put(prefix + "rewards", storage_.block(reward_row(), 0, 1, size_));
    c.put(prefix + "next_observations", next_observations());
    c.put(prefix + "not_terminal", storage_.block(not_terminal_row(), 0, 1, size_));
    if (context_dim_ > 0) c.put(prefix + "contexts", contexts());
    c.put_integers(prefix + "cursor_size_capacity",
                   {static_cast<std::uint64_t>(cursor_), static_cast<std::uint64_t>(size_),
                    static_cast<std::uint64_t>(capacity())});
  }

  /// Restore the contents saved under `prefix`; dimensions and capacity must match this buffer.
  void load(const Checkpoint& c, const std::string& prefix) {
    const auto meta = c.integers(prefix + "cursor_size_capacity");
    if (meta.size() != 3 || meta[2] != static_cast<std::uint64_t>(capacity()) ||
        meta[1] > meta[2] || meta[0] >= meta[2])
      throw InvalidArgument("ReplayBuffer::load: the checkpoint's buffer (capacity " +
                            std::to_string(meta.size() == 3 ? meta[2] : 0) +
                            ") does not fit this buffer (capacity " + std::to_string(capacity()) +
                            ")");
    const auto n = static_cast<Eigen::Index>(meta[1]);
    c.get(prefix + "observations", storage_.block(0, 0, observation_dim_, n));
    c.get(prefix + "actions", storage_.block(action_row(), 0, action_dim_, n));
    c.get(prefix + "rewards", storage_.block(reward_row(), 0, 1, n));
    c.get(prefix + "next_observations",
          storage_.block(next_observation_row(), 0, observation_dim_, n));
    c.get(prefix + "not_terminal", storage_.block(not_terminal_row(), 0, 1, n));
    if (context_dim_ > 0)
      c.get(prefix + "contexts", storage_.block(context_row(), 0, context_dim_, n));
    cursor_ = static_cast<Eigen::Index>(meta[0]);
    size_ = n;
  }

 private:
  const Scalar* context(Eigen::Index i) const {
    return storage_.data() + i * storage_.rows() + context_row();
  }

  Eigen::Index draw(Rng& rng) const {
    return static_cast<Eigen::Index>(rng.uniform_index(static_cast<std::uint64_t>(size_)));
  }

  void resize(TransitionBatch<Scalar>& out, Eigen::Index batch_size) const {
    out.observations.conservativeResize(observation_dim(), batch_size);
    out.actions.conservativeResize(action_dim(), batch_size);
    out.rewards.conservativeResize(1, batch_size);
    out.next_observations.conservativeResize(observation_dim(), batch_size);
    out.not_terminal.conservativeResize(1, batch_size);
    out.contexts.conservativeResize(context_dim_, batch_size);
  }

  // Stored transition i into column j of `out`. One transition is one contiguous column here (a
  // few cache lines, where separate matrices per field would touch five scattered places).
  void copy(Eigen::Index i, Eigen::Index j, TransitionBatch<Scalar>& out) const {
    const Eigen::Index o = observation_dim_, a = action_dim_;
    const Scalar* column = storage_.data() + i * storage_.rows();
    std::copy_n(column, o, out.observations.data() + j * o);
    std::copy_n(column + action_row(), a, out.actions.data() + j * a);
    out.rewards(0, j) = column[reward_row()];
    std::copy_n(column + next_observation_row(), o, out.next_observations.data() + j * o);
    out.not_terminal(0, j) = column[not_terminal_row()];
    if (context_dim_ > 0)
      std::copy_n(column + context_row(), context_dim_, out.contexts.data() + j * context_dim_);
  }

  template <class O, class A, class N>
  void put(const Eigen::MatrixBase<O>& observation, const Eigen::MatrixBase<A>& action,
           double reward, const Eigen::MatrixBase<N>& next_observation, bool terminated) {
    check_sizes(observation.size(), action.size(), next_observation.size());
    storage_.col(cursor_).segment(0, observation_dim_) = observation.template cast<Scalar>();
    storage_.col(cursor_).segment(action_row(), action_dim_) = action.template cast<Scalar>();
    storage_(reward_row(), cursor_) = static_cast<Scalar>(reward);
    storage_.col(cursor_).segment(next_observation_row(), observation_dim_) =
        next_observation.template cast<Scalar>();
    storage_(not_terminal_row(), cursor_) = terminated ? Scalar(0) : Scalar(1);
    cursor_ = (cursor_ + 1) % capacity();
    if (size_ < capacity()) ++size_;
  }

  void check_sizes(Eigen::Index observation, Eigen::Index action,
                   Eigen::Index next_observation) const {
    if (observation != observation_dim() || next_observation != observation_dim() ||
        action != action_dim())
      throw InvalidArgument("ReplayBuffer::add: expected observation size " +
                            std::to_string(observation_dim()) + " and action size " +
                            std::to_string(action_dim()) + ", got " + std::to_string(observation) +
                            ", " + std::to_string(action) + ", " +
                            std::to_string(next_observation));
  }

  // Rows of a transition's column: s, a, r, s', not_terminal, context.
  Eigen::Index action_row() const { return observation_dim_; }
  Eigen::Index reward_row() const { return observation_dim_ + action_dim_; }
  Eigen::Index next_observation_row() const { return observation_dim_ + action_dim_ + 1; }
  Eigen::Index not_terminal_row() const { return 2 * observation_dim_ + action_dim_ + 1; }
  Eigen::Index context_row() const { return 2 * observation_dim_ + action_dim_ + 2; }

  Eigen::Index observation_dim_, action_dim_, context_dim_;
  Matrix storage_;
  Eigen::Index cursor_ = 0;
  Eigen::Index size_ = 0;
};

}  // namespace udil
