#pragma once
/// @file
/// `SweepEnvironment<Body>`: the SweepToTop task on Box2D 2.4 for one of the four bodies
/// (bodies.hpp). Satisfies `udil::Environment` and `udil::EnvironmentWithMetric` (task_metric =
/// score).

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>

#include "sweep/arena.hpp"
#include "sweep/bodies.hpp"
#include "sweep/observation.hpp"

namespace udil::sweep {

/// How an episode is set up.
struct SweepConfig {
  Layout layout = Layout::test;            ///< Block layout (TestLayout: randomised by the seed).
  RewardKind reward = RewardKind::sparse;  ///< Reward returned by step (X-Magical default: sparse).
};

namespace detail {

/// Box2D mixes friction as sqrt(a b); X-Magical's engine multiplies the coefficients. Setting the
/// product when a contact begins reproduces its pairs (robot-block 0.25, finger-block 2.5, ...).
class ProductFriction final : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    contact->SetFriction(contact->GetFixtureA()->GetFriction() *
                         contact->GetFixtureB()->GetFriction());
  }
};

inline b2Vec2 to_b2(double x, double y) {
  return {static_cast<float>(x * arena::world_scale), static_cast<float>(y * arena::world_scale)};
}
inline Eigen::Vector2d from_b2(const b2Vec2& v) {
  return {static_cast<double>(v.x) / arena::world_scale,
          static_cast<double>(v.y) / arena::world_scale};
}
// Forces scale with length (same masses), torques and inertias with length squared.
inline float force_b2(double f) { return static_cast<float>(f * arena::world_scale); }
inline float torque_b2(double t) {
  return static_cast<float>(t * arena::world_scale * arena::world_scale);
}
inline float length_b2(double l) { return static_cast<float>(l * arena::world_scale); }

}  // namespace detail

/// The sweep arena with robot `Body` (Gripper, Shortstick, Mediumstick or Longstick).
template <class Body>
class SweepEnvironment {
 public:
  using Observation =
      Eigen::Matrix<double, Body::observation_dim, 1>;        ///< 16 (sticks) or 17 (Gripper).
  using Action = Eigen::Matrix<double, Body::action_dim, 1>;  ///< In [-1, 1]^n (clipped).
  static constexpr int horizon = Body::horizon;               ///< Time limit, env steps.

  /// An arena with the given layout and reward; call reset before step.
  explicit SweepEnvironment(SweepConfig config = {}) : config_(config) { build(0); }
  SweepEnvironment(const SweepEnvironment&) = delete;
  SweepEnvironment& operator=(const SweepEnvironment&) = delete;
  SweepEnvironment(SweepEnvironment&&) = default;
  SweepEnvironment& operator=(SweepEnvironment&&) = default;

  /// Observation size.
  Eigen::Index observation_dim() const noexcept { return Body::observation_dim; }
  /// Action size.
  Eigen::Index action_dim() const noexcept { return Body::action_dim; }
  /// The configuration.
  const SweepConfig& config() const noexcept { return config_; }

  /// Starts an episode: a fresh world, blocks placed by the layout from `seed`.
  Observation reset(std::uint64_t seed) {
    build(seed);
    return observation();
  }

  /// Applies `action` for one env step (10 physics sub-steps). Throws InvalidArgument on a
  /// non-finite action or a step after the time limit.
  Step<Observation> step(const Action& action) {
    if (!action.allFinite())
      throw InvalidArgument("SweepEnvironment::step: the action contains NaN or infinity");
    if (steps_ >= horizon)
      throw InvalidArgument("SweepEnvironment::step: the episode ended after " +
                            std::to_string(horizon) + " steps; call reset");
    const Action a = action.cwiseMax(-1.0).cwiseMin(1.0);
    const double speed = std::clamp(a(0), -drive::max_speed, drive::max_speed);
    const double turn_rate =
        std::clamp(drive::turn_gain * a(1), -drive::max_turn_rate, drive::max_turn_rate);
    double finger_target = 0.0;
    if constexpr (Body::has_fingers)
      finger_target = std::clamp(Body::finger_range - a(2), 0.0, Body::finger_range);
    const float speed_b2 = detail::length_b2(speed);
    for (int k = 0; k < arena::substeps; ++k) {
      // The servo's target follows the current heading, so the drive never pushes sideways.
      const float angle = robot_->GetAngle();
      control_->SetLinearVelocity({-std::sin(angle) * speed_b2, std::cos(angle) * speed_b2});
      control_->SetAngularVelocity(static_cast<float>(turn_rate));
      if constexpr (Body::has_fingers) {
        finger_joint_[0]->SetMotorSpeed(
            finger_speed(finger_target - finger_joint_[0]->GetJointAngle()));
        finger_joint_[1]->SetMotorSpeed(
            finger_speed(-finger_target - finger_joint_[1]->GetJointAngle()));
      }
      world_->Step(static_cast<float>(arena::substep_dt), arena::velocity_iterations,
                   arena::position_iterations);
    }
    ++steps_;
    const ArenaState s = state();
    return {observation(s), reward(s, config_.reward), false, steps_ >= horizon};
  }

  /// The score of the current state: the fraction of blocks inside the goal zone (at the end of an
  /// episode: the episode's score).
  double task_metric() const { return sparse_reward(state()); }

  /// Env steps taken since the last reset.
  int steps_taken() const noexcept { return steps_; }

  /// The current arena state (poses in arena units).
  ArenaState state() const {
    ArenaState s;
    s.robot = pose(robot_);
    s.robot_velocity = detail::from_b2(robot_->GetLinearVelocity());
    for (int i = 0; i < 3; ++i) s.blocks[i] = pose(blocks_[i]);
    if constexpr (Body::has_fingers) {
      s.finger_left = finger_joint_[0]->GetJointAngle();
      s.finger_right = finger_joint_[1]->GetJointAngle();
    }
    return s;
  }

  /// The observation of the current state.
  Observation observation() const { return observation(state()); }

  /// The observation of any arena state.
  static Observation observation(const ArenaState& s) {
    Observation o;
    write_observation(s, Body::has_fingers, o);
    return o;
  }

 private:
  static Pose pose(const b2Body* body) {
    return {detail::from_b2(body->GetPosition()), static_cast<double>(body->GetAngle())};
  }

  static float finger_speed(double error) {
    return static_cast<float>(
        std::clamp(Body::finger_gain * error, -Body::finger_max_rate, Body::finger_max_rate));
  }

  void build(std::uint64_t seed) {
    // A fresh world per episode: no contact cache or warm-start state leaks between episodes,
    // which keeps `reset(seed)` bit-for-bit reproducible.
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    world_->SetContactListener(listener_.get());
    steps_ = 0;

    b2BodyDef ground_def;
    ground_ = world_->CreateBody(&ground_def);
    const double half_span = arena::wall_inner + arena::wall_thickness;
    const double mid = arena::wall_inner + 0.5 * arena::wall_thickness;
    const std::array<std::array<double, 4>, 4> walls = {{
        {0.0, mid, half_span, 0.5 * arena::wall_thickness},
        {0.0, -mid, half_span, 0.5 * arena::wall_thickness},
        {mid, 0.0, 0.5 * arena::wall_thickness, half_span},
        {-mid, 0.0, 0.5 * arena::wall_thickness, half_span},
    }};
    for (const auto& w : walls) {
      b2PolygonShape box;
      box.SetAsBox(detail::length_b2(w[2]), detail::length_b2(w[3]), detail::to_b2(w[0], w[1]),
                   0.0f);
      b2FixtureDef fixture;
      fixture.shape = &box;
      fixture.friction = static_cast<float>(arena::wall_friction);
      ground_->CreateFixture(&fixture);
    }

    Rng rng(seed);
    const std::array<Pose, 3> start = initial_blocks(config_.layout, rng);
    const float block_half = detail::length_b2(0.5 * arena::block_side);
    for (int i = 0; i < 3; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position = detail::to_b2(start[i].position.x(), start[i].position.y());
      def.angle = static_cast<float>(start[i].angle);
      blocks_[i] = world_->CreateBody(&def);
      b2PolygonShape box;
      box.SetAsBox(block_half, block_half);
      b2FixtureDef fixture;
      fixture.shape = &box;
      fixture.density = static_cast<float>(arena::block_mass / (4.0 * block_half * block_half));
      fixture.friction = static_cast<float>(arena::block_friction);
      blocks_[i]->CreateFixture(&fixture);
      b2FrictionJointDef ground_friction;
      ground_friction.Initialize(ground_, blocks_[i], blocks_[i]->GetPosition());
      ground_friction.maxForce = detail::force_b2(arena::ground_max_force);
      ground_friction.maxTorque = detail::torque_b2(arena::ground_max_torque);
      ground_friction.collideConnected = true;  // the ground body also holds the walls
      world_->CreateJoint(&ground_friction);
    }
    build_robot();
  }

  void build_robot() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = detail::to_b2(arena::robot_start_x, arena::robot_start_y);
    // The robot is driven every sub-step; a sleeping robot would ignore its servo.
    def.allowSleep = false;
    robot_ = world_->CreateBody(&def);
    b2FixtureDef fixture;
    fixture.friction = static_cast<float>(drive::body_friction);
    fixture.filter.groupIndex = -1;  // robot parts never collide with each other
    if constexpr (Body::has_fingers) {
      b2CircleShape circle;
      circle.m_radius = detail::length_b2(Body::radius);
      fixture.shape = &circle;
      const double area = std::numbers::pi * circle.m_radius * circle.m_radius;
      fixture.density = static_cast<float>(drive::body_mass / area);
      robot_->CreateFixture(&fixture);
      build_fingers();
    } else {
      b2PolygonShape box;
      box.SetAsBox(detail::length_b2(0.5 * Body::width), detail::length_b2(0.5 * Body::depth));
      fixture.shape = &box;
      const double area = detail::length_b2(Body::width) * detail::length_b2(Body::depth);
      fixture.density = static_cast<float>(drive::body_mass / area);
      robot_->CreateFixture(&fixture);
    }

    // Velocity servo: a friction joint to a kinematic control body whose velocity is the target.
    // It drives the relative velocity to zero within the force/torque limits, which also stops
    // sideways sliding (the target has no sideways part).
    b2BodyDef control_def;
    control_def.type = b2_kinematicBody;
    control_def.position = robot_->GetPosition();
    control_ = world_->CreateBody(&control_def);
    b2FrictionJointDef servo;
    servo.bodyA = control_;
    servo.bodyB = robot_;
    servo.localAnchorA.SetZero();
    servo.localAnchorB.SetZero();
    servo.maxForce = detail::force_b2(drive::servo_max_force);
    servo.maxTorque = detail::torque_b2(drive::servo_max_torque);
    world_->CreateJoint(&servo);
  }

  void build_fingers() requires Body::has_fingers {
    const float w = detail::length_b2(0.5 * Body::finger_width);
    const float upper = detail::length_b2(Body::upper_arm_length);
    const float fore = detail::length_b2(Body::forearm_length);
    const double tilt = Body::forearm_tilt;
    const float finger_area = 2.0f * w * (upper + fore);
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;            // left finger root at x = -0.09
      const double open_angle = -sign * Body::finger_range;  // left opens to +pi/8, right to -pi/8
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.allowSleep = false;
      def.position = robot_->GetWorldPoint(detail::to_b2(sign * Body::root_x, Body::root_y));
      def.angle = static_cast<float>(open_angle);
      b2Body* finger = world_->CreateBody(&def);
      b2FixtureDef fixture;
      fixture.friction = static_cast<float>(Body::finger_friction);
      fixture.density = static_cast<float>(Body::finger_mass / finger_area);
      fixture.filter.groupIndex = -1;
      b2PolygonShape arm;
      arm.SetAsBox(w, 0.5f * upper, {0.0f, 0.5f * upper}, 0.0f);
      fixture.shape = &arm;
      finger->CreateFixture(&fixture);
      // The forearm starts at the upper arm's tip and leans toward the body's centre line.
      const float dx = static_cast<float>(-sign * std::sin(tilt)),
                  dy = static_cast<float>(std::cos(tilt));
      b2PolygonShape forearm;
      forearm.SetAsBox(w, 0.5f * fore, {0.5f * fore * dx, upper + 0.5f * fore * dy},
                       static_cast<float>(sign * tilt));
      fixture.shape = &forearm;
      finger->CreateFixture(&fixture);

      b2RevoluteJointDef joint;
      joint.Initialize(robot_, finger, def.position);
      joint.referenceAngle = 0.0f;  // joint angle = finger angle - body angle
      joint.enableLimit = true;
      joint.lowerAngle = static_cast<float>(side == 0 ? 0.0 : -Body::finger_range);
      joint.upperAngle = static_cast<float>(side == 0 ? Body::finger_range : 0.0);
      joint.enableMotor = true;
      joint.maxMotorTorque = detail::torque_b2(Body::finger_max_torque);
      finger_joint_[side] = static_cast<b2RevoluteJoint*>(world_->CreateJoint(&joint));
      fingers_[side] = finger;
    }
  }

  SweepConfig config_;
  std::unique_ptr<detail::ProductFriction> listener_ = std::make_unique<detail::ProductFriction>();
  std::unique_ptr<b2World> world_;
  b2Body* ground_ = nullptr;
  b2Body* robot_ = nullptr;
  b2Body* control_ = nullptr;
  std::array<b2Body*, 3> blocks_{};
  std::array<b2Body*, 2> fingers_{};
  std::array<b2RevoluteJoint*, 2> finger_joint_{};
  int steps_ = 0;
};

/// The Gripper arena.
using GripperEnvironment = SweepEnvironment<Gripper>;
/// The Shortstick arena.
using ShortstickEnvironment = SweepEnvironment<Shortstick>;
/// The Mediumstick arena.
using MediumstickEnvironment = SweepEnvironment<Mediumstick>;
/// The Longstick arena.
using LongstickEnvironment = SweepEnvironment<Longstick>;

static_assert(check_environment<GripperEnvironment>());
static_assert(check_environment<ShortstickEnvironment>());
static_assert(check_environment<MediumstickEnvironment>());
static_assert(check_environment<LongstickEnvironment>());
static_assert(EnvironmentWithMetric<GripperEnvironment> &&
              EnvironmentWithMetric<ShortstickEnvironment> &&
              EnvironmentWithMetric<MediumstickEnvironment> &&
              EnvironmentWithMetric<LongstickEnvironment>);

}  // namespace udil::sweep
