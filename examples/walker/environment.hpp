#pragma once
/// @file
/// `PlanarEnvironment<Body>`: a Box2D planar walker (hopper, walker or cheetah) as a
/// `udil::Environment` with a fixed horizon (nothing ends an episode early) and the task metric
/// "distance the torso travelled in +x".

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>

#include "walker/bodies.hpp"
#include "walker/observation.hpp"
#include "walker/rewards.hpp"

namespace udil::walker {

namespace detail {

// MuJoCo gives a contact the larger of its two geoms' frictions (Box2D: their geometric mean), so a
// link with its own friction (the hopper's foot, 2.0) grips with it whatever the ground's. Set once
// when a contact begins; it holds for the contact's life. Stateless, so one instance serves every
// world.
class LargerFriction final : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    contact->SetFriction(
        std::max(contact->GetFixtureA()->GetFriction(), contact->GetFixtureB()->GetFriction()));
  }
};

inline LargerFriction& larger_friction() {
  static LargerFriction listener;
  return listener;
}

}  // namespace detail

/// A link's placement in the world: the position of its anchor (body origin) and its angle.
struct LinkPose {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< World position of the link's anchor, m.
  double angle = 0.0;                                ///< Rotation from the nominal pose, rad, CCW.
};

/// The world poses of all links for a torso pose (x, height, angle at the torso anchor) and joint
/// angles `q` (relative to the nominal pose): the forward kinematics of the link tree.
inline std::vector<LinkPose> forward_kinematics(const BodySpec& spec, double x, double height,
                                                double angle,
                                                const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != spec.joint_count())
    throw InvalidArgument("walker::forward_kinematics: " + std::to_string(q.size()) +
                          " joint angles given for body '" + spec.name + "' with " +
                          std::to_string(spec.joint_count()) + " joints");
  std::vector<LinkPose> poses(spec.links.size());
  poses[0] = {{x, height}, angle};
  for (std::size_t i = 1; i < spec.links.size(); ++i) {
    const LinkSpec& l = spec.links[i];
    const LinkPose& p = poses[static_cast<std::size_t>(l.parent)];
    const Eigen::Vector2d offset = l.anchor - spec.links[static_cast<std::size_t>(l.parent)].anchor;
    poses[i] = {p.origin + Eigen::Rotation2Dd(p.angle) * offset,
                p.angle + q(static_cast<Eigen::Index>(i) - 1)};
  }
  return poses;
}

/// The world end points of a link's capsule in a pose.
inline std::pair<Eigen::Vector2d, Eigen::Vector2d> capsule_in_world(const LinkSpec& link,
                                                                    const LinkPose& pose,
                                                                    const Capsule& c) {
  const Eigen::Rotation2Dd rot(pose.angle);
  return {pose.origin + rot * (c.a - link.anchor), pose.origin + rot * (c.b - link.anchor)};
}

/// The planar walker environment for body `B` (Hopper, Walker2d or Cheetah).
template <Body B>
class PlanarEnvironment {
 public:
  /// Actuated joints (= action dimension).
  static constexpr int joint_count = B::joint_count;
  /// torso x, height, angle and the joint angles, then their velocities.
  static constexpr int observation_size = 2 * (3 + joint_count);
  /// The observation (layout: ObservationLayout).
  using Observation = Eigen::Matrix<double, observation_size, 1>;
  /// Torques scaled to [-1, 1] per joint (values outside are clipped).
  using Action = Eigen::Matrix<double, joint_count, 1>;

  /// An environment for `spec` (default: the body's classic numbers). Throws InvalidArgument
  /// when the spec is inconsistent or its joint count differs from `B::joint_count`.
  explicit PlanarEnvironment(BodySpec spec = B::spec()) : spec_(std::move(spec)) {
    spec_.validate();
    if (spec_.joint_count() != joint_count)
      throw InvalidArgument("walker::PlanarEnvironment: spec '" + spec_.name + "' has " +
                            std::to_string(spec_.joint_count()) + " joints, the body type " +
                            std::to_string(joint_count));
  }

  PlanarEnvironment(PlanarEnvironment&&) noexcept = default;
  PlanarEnvironment& operator=(PlanarEnvironment&&) noexcept = default;

  /// The observation's length.
  Eigen::Index observation_dim() const { return observation_size; }
  /// The action's length.
  Eigen::Index action_dim() const { return joint_count; }
  /// The body and simulation settings.
  const BodySpec& spec() const { return spec_; }
  /// Where each quantity sits in the observation.
  ObservationLayout layout() const { return {joint_count}; }

  /// Start an episode: rebuild the world in the nominal pose perturbed by seeded noise (as Gym's
  /// reset noise) and return the first observation.
  Observation reset(std::uint64_t seed) {
    Rng rng(seed);
    const double pn = spec_.reset_position_noise, vn = spec_.reset_velocity_noise;
    Eigen::Matrix<double, 3 + joint_count, 1> q0, v0;
    for (Eigen::Index i = 0; i < q0.size(); ++i) q0(i) = rng.uniform(-pn, pn);
    for (Eigen::Index i = 0; i < v0.size(); ++i)
      v0(i) = spec_.normal_velocity_noise ? vn * rng.normal() : rng.uniform(-vn, vn);
    build_world(q0, v0);
    steps_ = 0;
    start_x_ = torso()->GetPosition().x;
    return observation();
  }

  /// Apply `action` (clipped to [-1, 1]) for one control step. Throws InvalidArgument on a
  /// non-finite action, before `reset` or after the horizon.
  Step<Observation> step(const Action& action) {
    if (!world_) throw InvalidArgument("walker::PlanarEnvironment::step: call reset() first");
    if (steps_ >= spec_.horizon)
      throw InvalidArgument("walker::PlanarEnvironment::step: the episode of " +
                            std::to_string(spec_.horizon) + " steps is over; call reset()");
    if (!action.allFinite())
      throw InvalidArgument("walker::PlanarEnvironment::step: the action has a non-finite entry");
    const Action a = action.cwiseMax(-1.0).cwiseMin(1.0);
    const double x_before = torso()->GetPosition().x;
    const float dt = static_cast<float>(spec_.control_step / spec_.substeps);
    for (int s = 0; s < spec_.substeps; ++s) {
      for (int j = 0; j < joint_count; ++j) {
        const LinkSpec& l = spec_.links[static_cast<std::size_t>(j) + 1];
        b2RevoluteJoint* joint = joints_[static_cast<std::size_t>(j)];
        const double tau = l.gear * a(j) - l.damping * joint->GetJointSpeed() -
                           l.stiffness * joint->GetJointAngle();
        joint->GetBodyB()->ApplyTorque(static_cast<float>(tau), true);
        joint->GetBodyA()->ApplyTorque(static_cast<float>(-tau), true);
      }
      world_->Step(dt, spec_.velocity_iterations, spec_.position_iterations);
    }
    ++steps_;
    Step<Observation> out;
    out.observation = observation();
    last_reward_ = expert_reward(spec_, x_before, torso()->GetPosition().x, a,
                                 out.observation(ObservationLayout::torso_height),
                                 out.observation(ObservationLayout::torso_angle));
    out.reward = last_reward_.total();
    out.terminated = false;
    out.truncated = steps_ >= spec_.horizon;
    return out;
  }

  /// Distance the torso travelled in +x since `reset`, m (the learners' task metric).
  double task_metric() const { return world_ ? torso()->GetPosition().x - start_x_ : 0.0; }

  /// Steps taken in the current episode.
  int steps_taken() const noexcept { return steps_; }

  /// The reward terms of the last step.
  const RewardTerms& last_reward_terms() const { return last_reward_; }

  /// The current observation. Throws InvalidArgument before `reset`.
  Observation observation() const {
    if (!world_)
      throw InvalidArgument("walker::PlanarEnvironment::observation: call reset() first");
    Observation o;
    const ObservationLayout lay = layout();
    const b2Body* t = torso();
    o(ObservationLayout::torso_x) = t->GetPosition().x;
    o(ObservationLayout::torso_height) = t->GetPosition().y;
    o(ObservationLayout::torso_angle) = t->GetAngle();
    // Velocity of the torso anchor (the body origin), not of its centre of mass.
    const b2Vec2 v = t->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f));
    o(lay.velocity(ObservationLayout::torso_x)) = v.x;
    o(lay.velocity(ObservationLayout::torso_height)) = v.y;
    o(lay.velocity(ObservationLayout::torso_angle)) = t->GetAngularVelocity();
    for (int j = 0; j < joint_count; ++j) {
      o(lay.joint_angle(j)) = joints_[static_cast<std::size_t>(j)]->GetJointAngle();
      o(lay.velocity(lay.joint_angle(j))) = joints_[static_cast<std::size_t>(j)]->GetJointSpeed();
    }
    return o;
  }

  /// The current world poses of all links (for drawing). Throws InvalidArgument before `reset`.
  std::vector<LinkPose> link_poses() const {
    if (!world_) throw InvalidArgument("walker::PlanarEnvironment::link_poses: call reset() first");
    std::vector<LinkPose> poses;
    for (const b2Body* b : bodies_)
      poses.push_back({{b->GetPosition().x, b->GetPosition().y}, b->GetAngle()});
    return poses;
  }

  /// The lowest point of the body above the ground, m (for tests: the body never sinks).
  double lowest_point() const {
    double low = 1e300;
    const std::vector<LinkPose> poses = link_poses();
    for (std::size_t i = 0; i < spec_.links.size(); ++i)
      for (const Capsule& c : spec_.links[i].capsules) {
        const auto [a, b] = capsule_in_world(spec_.links[i], poses[i], c);
        low = std::min({low, a.y() - c.radius, b.y() - c.radius});
      }
    return low;
  }

  /// The link index and friction of every contact touching the ground now (for tests and gait
  /// analysis). Throws InvalidArgument before `reset`.
  std::vector<std::pair<int, double>> ground_contacts() const {
    if (!world_)
      throw InvalidArgument("walker::PlanarEnvironment::ground_contacts: call reset() first");
    std::vector<std::pair<int, double>> out;
    for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
      if (!c->IsTouching()) continue;
      for (const b2Fixture* f : {c->GetFixtureA(), c->GetFixtureB()}) {
        const auto it = std::find(bodies_.begin(), bodies_.end(), f->GetBody());
        if (it != bodies_.end())
          out.emplace_back(static_cast<int>(it - bodies_.begin()), c->GetFriction());
      }
    }
    return out;
  }

  /// Ground extent, m: flat from ground_begin to ground_end (far beyond what 1000 steps reach).
  static constexpr double ground_begin = -200.0;
  /// See ground_begin.
  static constexpr double ground_end = 3000.0;

 private:
  const b2Body* torso() const { return bodies_.front(); }

  void build_world(const Eigen::Matrix<double, 3 + joint_count, 1>& dq,
                   const Eigen::Matrix<double, 3 + joint_count, 1>& dv) {
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, -9.81f));
    world_->SetAllowSleeping(false);
    world_->SetContactListener(&detail::larger_friction());
    bodies_.clear();
    joints_.clear();

    // Ground: a chain along y = 0 (no ghost collisions at the 10 m vertices). Box2D 2.4 chains
    // are one-sided, colliding on the right of their direction: so the vertices run right to left.
    b2BodyDef ground_def;
    b2Body* ground = world_->CreateBody(&ground_def);
    std::vector<b2Vec2> vertices;
    for (double x = ground_end; x >= ground_begin; x -= 10.0)
      vertices.emplace_back(static_cast<float>(x), 0.0f);
    b2ChainShape chain;
    chain.CreateChain(vertices.data(), static_cast<int32>(vertices.size()),
                      b2Vec2(static_cast<float>(ground_end) + 10.0f, 0.0f),
                      b2Vec2(static_cast<float>(ground_begin) - 10.0f, 0.0f));
    b2FixtureDef ground_fixture;
    ground_fixture.shape = &chain;
    ground_fixture.friction = static_cast<float>(spec_.friction);
    ground->CreateFixture(&ground_fixture);

    const Eigen::VectorXd q = dq.template tail<joint_count>();
    const Eigen::Vector2d torso_anchor = spec_.links[0].anchor;
    const std::vector<LinkPose> poses =
        forward_kinematics(spec_, torso_anchor.x() + dq(0), torso_anchor.y() + dq(1), dq(2), q);
    for (std::size_t i = 0; i < spec_.links.size(); ++i)
      bodies_.push_back(make_link(spec_.links[i], poses[i]));

    // Initial velocities: torso anchor velocity and rate, then each joint rate on top of its
    // parent's motion (rigid-body velocity of the anchor point).
    b2Body* t = bodies_[0];
    const b2Vec2 anchor_velocity(static_cast<float>(dv(0)), static_cast<float>(dv(1)));
    t->SetAngularVelocity(static_cast<float>(dv(2)));
    const b2Vec2 arm = t->GetWorldCenter() - t->GetPosition();
    t->SetLinearVelocity(anchor_velocity + b2Cross(static_cast<float>(dv(2)), arm));
    for (std::size_t i = 1; i < spec_.links.size(); ++i) {
      b2Body* parent = bodies_[static_cast<std::size_t>(spec_.links[i].parent)];
      b2Body* child = bodies_[i];
      const float w =
          parent->GetAngularVelocity() + static_cast<float>(dv(static_cast<Eigen::Index>(i) + 2));
      const b2Vec2 v_anchor = parent->GetLinearVelocityFromWorldPoint(child->GetPosition());
      child->SetAngularVelocity(w);
      child->SetLinearVelocity(v_anchor +
                               b2Cross(w, child->GetWorldCenter() - child->GetPosition()));

      b2RevoluteJointDef jd;
      jd.bodyA = parent;
      jd.bodyB = child;
      const Eigen::Vector2d local =
          spec_.links[i].anchor -
          spec_.links[static_cast<std::size_t>(spec_.links[i].parent)].anchor;
      jd.localAnchorA.Set(static_cast<float>(local.x()), static_cast<float>(local.y()));
      jd.localAnchorB.SetZero();
      jd.referenceAngle = 0.0f;
      jd.enableLimit = true;
      jd.lowerAngle = static_cast<float>(spec_.links[i].lower);
      jd.upperAngle = static_cast<float>(spec_.links[i].upper);
      jd.collideConnected = false;
      joints_.push_back(static_cast<b2RevoluteJoint*>(world_->CreateJoint(&jd)));
    }
  }

  // One Box2D body per link: each capsule is a box plus two end discs. The mass is set to the
  // classic model's (3-D) mass; the 2-D shape only decides its distribution.
  b2Body* make_link(const LinkSpec& link, const LinkPose& pose) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(pose.origin.x()), static_cast<float>(pose.origin.y()));
    def.angle = static_cast<float>(pose.angle);
    b2Body* body = world_->CreateBody(&def);
    b2FixtureDef fd;
    fd.density = 1.0f;
    fd.friction = static_cast<float>(link.friction.value_or(spec_.friction));
    fd.filter.groupIndex = -1;  // body parts never collide with each other, only with the ground
    for (const Capsule& c : link.capsules) {
      const Eigen::Vector2d a = c.a - link.anchor, b = c.b - link.anchor;
      const Eigen::Vector2d mid = 0.5 * (a + b), d = b - a;
      const auto r = static_cast<float>(c.radius);
      b2PolygonShape box;
      box.SetAsBox(static_cast<float>(0.5 * d.norm()), r,
                   b2Vec2(static_cast<float>(mid.x()), static_cast<float>(mid.y())),
                   static_cast<float>(std::atan2(d.y(), d.x())));
      fd.shape = &box;
      body->CreateFixture(&fd);
      for (const Eigen::Vector2d& e : {a, b}) {
        b2CircleShape disc;
        disc.m_radius = r;
        disc.m_p.Set(static_cast<float>(e.x()), static_cast<float>(e.y()));
        fd.shape = &disc;
        body->CreateFixture(&fd);
      }
    }
    b2MassData md;
    body->GetMassData(&md);
    const float k = static_cast<float>(link.mass) / md.mass;
    md.mass *= k;
    md.I = md.I * k + static_cast<float>(link.armature);
    body->SetMassData(&md);
    return body;
  }

  BodySpec spec_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;           // owned by world_; index = link index
  std::vector<b2RevoluteJoint*> joints_;  // owned by world_; joint j moves link j + 1
  int steps_ = 0;
  double start_x_ = 0.0;
  RewardTerms last_reward_;
};

/// The hopper environment (12-d observation, 3-d action, control step 0.008 s).
using HopperEnvironment = PlanarEnvironment<Hopper>;
/// The walker environment (18-d observation, 6-d action, control step 0.008 s).
using Walker2dEnvironment = PlanarEnvironment<Walker2d>;
/// The cheetah environment (18-d observation, 6-d action, control step 0.05 s).
using CheetahEnvironment = PlanarEnvironment<Cheetah>;

static_assert(check_environment<HopperEnvironment>());
static_assert(check_environment<Walker2dEnvironment>());
static_assert(check_environment<CheetahEnvironment>());
static_assert(EnvironmentWithMetric<HopperEnvironment> &&
              EnvironmentWithMetric<Walker2dEnvironment> &&
              EnvironmentWithMetric<CheetahEnvironment>);

}  // namespace udil::walker
