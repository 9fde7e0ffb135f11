#pragma once
/// @file
/// The SweepToTop arena: its dimensions, the two block layouts and the state every other part of
/// the sweep example (observation, rewards, experts, drawing) reads. Numbers follow X-Magical
/// v0.0.4 (see docs/sweep.md); coordinates have y up toward the goal and the origin at the centre.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>

namespace udil::sweep {

/// Fixed dimensions and physical constants of the arena (arena units; seconds; kg).
namespace arena {
inline constexpr double wall_inner = 1.1;  ///< Inner faces of the walls at x, y = +-1.1.
inline constexpr double wall_thickness =
    0.5;  ///< Thickness of the wall boxes (ours; any value works).
inline constexpr double wall_friction = 0.8;      ///< Wall friction coefficient (X-Magical).
inline constexpr double block_side = 0.21269446;  ///< sqrt(pi) * 0.12: block side (X-Magical).
inline constexpr double block_mass = 0.01;        ///< Block mass (X-Magical).
inline constexpr double block_friction = 0.5;     ///< Block friction coefficient (X-Magical).
inline constexpr double ground_max_force =
    1.5;  ///< Ground friction on a block: max force (X-Magical).
inline constexpr double ground_max_torque =
    0.1;                                    ///< Ground friction on a block: max torque (X-Magical).
inline constexpr double goal_x_min = -1.2;  ///< Goal zone, left edge.
inline constexpr double goal_x_max = 1.2;   ///< Goal zone, right edge.
inline constexpr double goal_y_min = 0.76;  ///< Goal zone, bottom edge.
inline constexpr double goal_y_max = 1.16;  ///< Goal zone, top edge.
inline constexpr double dense_goal_y = 1.0;   ///< Dense reward: target height of a block.
inline constexpr double dense_done_y = 0.88;  ///< Dense reward: a block above this counts as done.
inline constexpr double d_max =
    2.0 * std::numbers::sqrt2;                 ///< Distance normaliser of the observation.
inline constexpr double robot_start_x = 0.0;   ///< Robot start position, x.
inline constexpr double robot_start_y = -0.6;  ///< Robot start position, y (heading +y, angle 0).
inline constexpr int steps_per_second = 8;     ///< Environment steps per simulated second.
inline constexpr int substeps = 10;            ///< Physics sub-steps per environment step.
inline constexpr double substep_dt = 1.0 / (steps_per_second * substeps);  ///< 0.0125 s.
inline constexpr int velocity_iterations =
    10;  ///< Box2D velocity iterations (X-Magical: 10 solver iterations).
inline constexpr int position_iterations =
    3;  ///< Box2D position iterations (Box2D's default; ours).
inline constexpr double world_scale =
    10.0;  ///< Box2D length units per arena unit (keeps Box2D's 0.005 slop small).
inline constexpr std::array<double, 4> test_x_choices = {-0.8, -0.32, 0.16,
                                                         0.64};  ///< TestLayout block x values.
inline constexpr double test_y_min =
    -0.1;  ///< TestLayout: shared block y ~ U(test_y_min, test_y_max).
inline constexpr double test_y_max = 0.5;  ///< TestLayout: upper bound of the shared block y.
inline constexpr std::array<double, 3> demo_x = {-0.5, 0.0,
                                                 0.5};  ///< Demo layout block x values (y = 0).
}  // namespace arena

/// Where the blocks start.
enum class Layout {
  demo,  ///< Blocks at (-0.5, 0), (0, 0), (0.5, 0).
  test,  ///< Randomised: shared y ~ U(-0.1, 0.5), x drawn without replacement from 4 columns.
};

/// Which reward `step` returns.
enum class RewardKind {
  sparse,  ///< Fraction of the blocks fully inside the goal zone (X-Magical's default).
  dense,   ///< -(1/3) sum_i |y_i - 1| with blocks above 0.88 counting 0.
};

/// Layout name for command lines and messages ("demo" / "test").
inline std::string to_string(Layout layout) { return layout == Layout::demo ? "demo" : "test"; }

/// The layouts by their command-line names (for CLI::CheckedTransformer).
inline const std::map<std::string, Layout>& layout_names() {
  static const std::map<std::string, Layout> names{{"demo", Layout::demo}, {"test", Layout::test}};
  return names;
}

/// A rigid body's pose in arena units.
struct Pose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< Centre of the body.
  double angle = 0.0;  ///< Radians, counter-clockwise; 0 = heading +y.
};

/// Everything about the arena a policy, a reward or a drawing needs.
struct ArenaState {
  Pose robot;                  ///< The robot's base (heading = angle; forward = (-sin, cos)).
  std::array<Pose, 3> blocks;  ///< The three blocks.
  double finger_left = 0.0;    ///< Gripper: left finger joint angle, in [0, pi/8] (pi/8 = open).
  double finger_right = 0.0;   ///< Gripper: right finger joint angle, in [-pi/8, 0] (-pi/8 = open).
  Eigen::Vector2d robot_velocity = Eigen::Vector2d::Zero();  ///< Robot base velocity, units/s.
};

/// The robot's forward direction for a heading angle (angle 0 points +y).
inline Eigen::Vector2d heading_vector(double angle) { return {-std::sin(angle), std::cos(angle)}; }

/// The blocks' starting poses. The demo layout ignores `rng`.
inline std::array<Pose, 3> initial_blocks(Layout layout, Rng& rng) {
  std::array<Pose, 3> blocks{};
  if (layout == Layout::demo) {
    for (int i = 0; i < 3; ++i) blocks[i].position = {arena::demo_x[i], 0.0};
    return blocks;
  }
  const double y = rng.uniform(arena::test_y_min, arena::test_y_max);
  std::array<double, 4> pool = arena::test_x_choices;
  std::size_t left = pool.size();
  for (auto& block : blocks) {
    const auto k = static_cast<std::size_t>(rng.uniform_index(left));
    block.position = {pool[k], y};
    pool[k] = pool[--left];  // remove the drawn column
  }
  return blocks;
}

/// True when the block's bounding box lies entirely inside the goal zone.
inline bool block_in_goal(const Pose& block) {
  const double half =
      0.5 * arena::block_side * (std::abs(std::cos(block.angle)) + std::abs(std::sin(block.angle)));
  const Eigen::Vector2d& p = block.position;
  return p.x() - half >= arena::goal_x_min && p.x() + half <= arena::goal_x_max &&
         p.y() - half >= arena::goal_y_min && p.y() + half <= arena::goal_y_max;
}

/// Number of blocks fully inside the goal zone.
inline int blocks_in_goal(const ArenaState& state) {
  int n = 0;
  for (const auto& b : state.blocks) n += block_in_goal(b) ? 1 : 0;
  return n;
}

/// The sparse reward and the episode score: the fraction of blocks inside the goal zone.
inline double sparse_reward(const ArenaState& state) { return blocks_in_goal(state) / 3.0; }

/// The dense reward: -(1/3) sum_i d_i, d_i = |y_i - 1| and 0 once y_i > 0.88.
inline double dense_reward(const ArenaState& state) {
  double sum = 0.0;
  for (const auto& b : state.blocks) {
    const double y = b.position.y();
    sum += y > arena::dense_done_y ? 0.0 : std::abs(y - arena::dense_goal_y);
  }
  return -sum / 3.0;
}

/// The reward of the chosen kind.
inline double reward(const ArenaState& state, RewardKind kind) {
  return kind == RewardKind::sparse ? sparse_reward(state) : dense_reward(state);
}

}  // namespace udil::sweep
