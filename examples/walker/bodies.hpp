#pragma once
/// @file
/// The planar walker bodies (hopper, walker, cheetah) as data: capsule links in a tree, one
/// actuated revolute joint per non-root link. Numbers follow the classic MuJoCo models (Gym's
/// hopper.xml, walker2d.xml, half_cheetah.xml); docs/walker.md lists every number and where the
/// Box2D re-creation deviates. Coordinates: x forward, y up, metres; angles CCW-positive radians
/// (MuJoCo's hinge about +y turns clockwise in this view, so its angles are negated here).

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>

namespace udil::walker {

/// A capsule: the segment from `a` to `b` swept by a disc of `radius` (world coordinates of the
/// nominal pose, metres).
struct Capsule {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< First end point, m.
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< Second end point, m.
  double radius = 0.05;                         ///< Radius, m.
};

/// One rigid link. Link 0 is the torso (no joint); every other link hangs from `parent` by an
/// actuated revolute joint at `anchor`.
struct LinkSpec {
  std::string name;               ///< Name used in observation layouts and docs.
  int parent = -1;                ///< Index of the parent link (-1 for the torso only).
  std::vector<Capsule> capsules;  ///< The link's shapes in the nominal pose.
  double mass = 1.0;              ///< Mass, kg (MuJoCo: capsule volume x density 1000).
  /// Joint position in the nominal pose, m; for the torso, the point whose x and height are
  /// observed. Each link's Box2D body origin sits at its anchor.
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  double lower = 0.0;    ///< Joint lower limit, rad (relative to the nominal pose).
  double upper = 0.0;    ///< Joint upper limit, rad.
  double gear = 1.0;     ///< Torque at action 1, N m.
  double damping = 0.0;  ///< Viscous joint damping, N m s / rad (MuJoCo `damping`).
  double stiffness =
      0.0;  ///< Joint spring towards the nominal angle, N m / rad (MuJoCo `stiffness`).
  double armature =
      0.0;  ///< Extra rotational inertia added to this link, kg m^2 (MuJoCo `armature`).
  /// Coulomb friction of this link's contacts with the ground (MuJoCo geom friction); unset: the
  /// body's `BodySpec::friction`.
  std::optional<double> friction;
};

/// What upright means for the healthy bonus (hopper and walker).
struct HealthyRange {
  double min_height = 0.0;  ///< Lowest torso-centre height that still counts as upright, m.
  double max_height = 1e9;  ///< Highest torso-centre height that counts as upright, m.
  double max_angle = 1e9;   ///< Largest |torso angle| that counts as upright, rad.
};

/// A complete body plus its simulation settings.
struct BodySpec {
  std::string name;             ///< "hopper", "walker" or "cheetah".
  std::vector<LinkSpec> links;  ///< Torso first, then children after their parents.
  /// Coulomb friction of the ground and of every link without its own (MuJoCo geom friction). A
  /// contact takes the larger of the two, as MuJoCo does.
  double friction = 0.9;
  double control_step = 0.008;   ///< Seconds of simulated time per env step.
  int substeps = 4;              ///< Box2D steps per env step (each control_step / substeps long).
  int velocity_iterations = 10;  ///< Box2D velocity solver iterations per step.
  int position_iterations = 5;   ///< Box2D position solver iterations per step.
  double control_cost = 1e-3;    ///< Weight of |a|^2 in the expert reward (issue 6).
  double healthy_bonus = 1.0;    ///< Reward per step while upright (0 for the cheetah).
  HealthyRange healthy;          ///< The upright test of the healthy bonus.
  double reset_position_noise = 5e-3;  ///< Half-width of the uniform noise on initial positions.
  double reset_velocity_noise = 5e-3;  ///< Scale of the initial velocity noise.
  bool normal_velocity_noise = false;  ///< Velocity noise normal (cheetah, as Gym) or uniform.
  int horizon = 1000;                  ///< Env steps per episode; nothing ends one earlier.

  /// Number of actuated joints (links minus the torso).
  int joint_count() const { return static_cast<int>(links.size()) - 1; }

  /// Throws InvalidArgument naming the first inconsistent field.
  void validate() const {
    const auto fail = [&](const std::string& what) {
      throw InvalidArgument("walker::BodySpec '" + name + "': " + what);
    };
    if (links.empty() || links[0].parent != -1) fail("link 0 must be the torso with parent -1");
    for (std::size_t i = 1; i < links.size(); ++i) {
      const LinkSpec& l = links[i];
      if (l.parent < 0 || l.parent >= static_cast<int>(i))
        fail("link '" + l.name + "' must have a parent listed before it");
      if (!(l.lower <= 0.0 && 0.0 <= l.upper))
        fail("link '" + l.name + "': the joint range must contain the nominal angle 0");
      if (!(l.gear > 0.0) || l.damping < 0.0 || l.stiffness < 0.0 || l.armature < 0.0)
        fail("link '" + l.name + "': gear must be positive, damping/stiffness/armature >= 0");
    }
    for (const LinkSpec& l : links) {
      if (l.capsules.empty()) fail("link '" + l.name + "' has no capsule");
      if (!(l.mass > 0.0)) fail("link '" + l.name + "': mass must be positive");
      for (const Capsule& c : l.capsules)
        if (!(c.radius > 0.0)) fail("link '" + l.name + "': capsule radius must be positive");
    }
    if (!(control_step > 0.0) || substeps < 1) fail("control_step > 0 and substeps >= 1 required");
    if (velocity_iterations < 1 || position_iterations < 1) fail("solver iterations must be >= 1");
    if (!(friction >= 0.0) || control_cost < 0.0) fail("friction and control_cost must be >= 0");
    for (const LinkSpec& l : links)
      if (l.friction && !(*l.friction >= 0.0)) fail("link '" + l.name + "': friction must be >= 0");
    if (horizon < 1) fail("horizon must be >= 1");
  }
};

namespace detail {

/// Mass of a 3-D capsule of density 1000 kg/m^3 (how MuJoCo derives the classic models' masses).
inline double capsule_mass(double length, double radius) {
  constexpr double density = 1000.0;
  return density * std::numbers::pi * radius * radius * (length + 4.0 / 3.0 * radius);
}

/// The total 3-D mass of a link's capsules.
inline double link_mass(const std::vector<Capsule>& capsules) {
  double m = 0.0;
  for (const Capsule& c : capsules) m += capsule_mass((c.b - c.a).norm(), c.radius);
  return m;
}

/// A MuJoCo capsule given by centre, half-length and an `axisangle="0 1 0 angle"` rotation of its
/// z axis (x-z plane), translated by `origin`.
inline Capsule mujoco_capsule(const Eigen::Vector2d& origin, const Eigen::Vector2d& centre,
                              double angle, double half_length, double radius) {
  const Eigen::Vector2d axis(std::sin(angle), std::cos(angle));
  const Eigen::Vector2d c = origin + centre;
  return {c - half_length * axis, c + half_length * axis, radius};
}

inline LinkSpec make_link(std::string name, int parent, std::vector<Capsule> capsules,
                          Eigen::Vector2d anchor, double lower, double upper, double gear,
                          double damping, double stiffness, double armature) {
  LinkSpec l;
  l.name = std::move(name);
  l.parent = parent;
  l.mass = link_mass(capsules);
  l.capsules = std::move(capsules);
  l.anchor = anchor;
  l.lower = lower;
  l.upper = upper;
  l.gear = gear;
  l.damping = damping;
  l.stiffness = stiffness;
  l.armature = armature;
  return l;
}

inline double degrees(double d) { return d * std::numbers::pi / 180.0; }

/// One hopper-style leg (thigh, leg, foot) under the torso; `foot_back`/`foot_front` are the
/// foot capsule's x extent.
inline void add_leg(BodySpec& spec, const std::string& side, double foot_back, double foot_front,
                    double gear, double damping, double armature) {
  // MuJoCo ranges: thigh and knee [-150, 0] deg, ankle [-45, 45] deg about +y; negated here.
  const int torso = 0;
  const int thigh = static_cast<int>(spec.links.size());
  spec.links.push_back(make_link("thigh" + side, torso, {{{0.0, 1.05}, {0.0, 0.6}, 0.05}},
                                 {0.0, 1.05}, 0.0, degrees(150), gear, damping, 0.0, armature));
  spec.links.push_back(make_link("leg" + side, thigh, {{{0.0, 0.6}, {0.0, 0.1}, 0.04}}, {0.0, 0.6},
                                 0.0, degrees(150), gear, damping, 0.0, armature));
  spec.links.push_back(make_link("foot" + side, thigh + 1,
                                 {{{foot_back, 0.1}, {foot_front, 0.1}, 0.06}}, {0.0, 0.1},
                                 degrees(-45), degrees(45), gear, damping, 0.0, armature));
}

inline LinkSpec upright_torso() {
  return make_link("torso", -1, {{{0.0, 1.45}, {0.0, 1.05}, 0.05}}, {0.0, 1.25}, 0.0, 0.0, 1.0, 0.0,
                   0.0, 0.0);
}

}  // namespace detail

/// The paper's settings of g when a body learns (its appendix): Adam's step, D steps per g step
/// and whether g has a bias.
struct PaperEncoderSettings {
  double learning_rate = 1e-3;
  int discriminator_steps_per_step = 100;
  bool bias = false;
};

/// The hopper: torso, thigh, leg, foot; 3 actuated joints (hip, knee, ankle).
struct Hopper {
  static constexpr int joint_count = 3;  ///< Actuated joints.
  static constexpr PaperEncoderSettings paper_encoder{};  ///< The paper's g as a learner.
  /// The hopper's body and settings (Gym hopper.xml numbers; gear and armature see docs/walker.md).
  static BodySpec spec() {
    BodySpec s;
    s.name = "hopper";
    s.links.push_back(detail::upright_torso());
    detail::add_leg(s, "", -0.13, 0.26, /*gear=*/200.0, /*damping=*/1.0, /*armature=*/1.0);
    s.friction = 0.9;
    s.links.back().friction = 2.0;  // hopper.xml's foot_geom
    s.control_step = 0.008;
    s.substeps = 4;
    s.control_cost = 1e-3;
    s.healthy_bonus = 1.0;
    s.healthy = {.min_height = 0.7, .max_height = 1e9, .max_angle = 0.2};
    return s;
  }
};

/// The walker: the hopper's torso with two legs (feet 0.2 long); 6 actuated joints.
struct Walker2d {
  static constexpr int joint_count = 6;  ///< Actuated joints.
  static constexpr PaperEncoderSettings paper_encoder{.learning_rate = 1e-4,
                                                      .discriminator_steps_per_step = 10};
  /// The walker's body and settings (Gym walker2d.xml numbers).
  static BodySpec spec() {
    BodySpec s;
    s.name = "walker";
    s.links.push_back(detail::upright_torso());
    detail::add_leg(s, "_right", 0.0, 0.2, /*gear=*/100.0, /*damping=*/0.1, /*armature=*/0.01);
    detail::add_leg(s, "_left", 0.0, 0.2, /*gear=*/100.0, /*damping=*/0.1, /*armature=*/0.01);
    s.friction = 0.9;
    s.control_step = 0.008;
    s.substeps = 4;
    s.control_cost = 1e-3;
    s.healthy_bonus = 1.0;
    s.healthy = {.min_height = 0.8, .max_height = 2.0, .max_angle = 1.0};
    return s;
  }
};

/// The cheetah: a horizontal torso (with head) and a back and a front leg; 6 actuated joints.
struct Cheetah {
  static constexpr int joint_count = 6;  ///< Actuated joints.
  static constexpr PaperEncoderSettings paper_encoder{.bias = true};
  /// The cheetah's body and settings (Gym half_cheetah.xml numbers, torso at height 0.7).
  static BodySpec spec() {
    using detail::make_link;
    using detail::mujoco_capsule;
    using V = Eigen::Vector2d;
    constexpr double r = 0.046;
    BodySpec s;
    s.name = "cheetah";
    const V torso(0.0, 0.7);
    s.links.push_back(make_link("torso", -1,
                                {{torso + V(-0.5, 0.0), torso + V(0.5, 0.0), r},
                                 mujoco_capsule(torso, V(0.6, 0.1), 0.87, 0.15, r)},
                                torso, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0));
    // Body origins (joint anchors) and geoms as in half_cheetah.xml; ranges negated and swapped.
    const V bthigh = torso + V(-0.5, 0.0), bshin = bthigh + V(0.16, -0.25),
            bfoot = bshin + V(-0.28, -0.14);
    const V fthigh = torso + V(0.5, 0.0), fshin = fthigh + V(-0.14, -0.24),
            ffoot = fshin + V(0.13, -0.18);
    constexpr double arm = 0.1;
    s.links.push_back(make_link("bthigh", 0,
                                {mujoco_capsule(bthigh, V(0.1, -0.13), -3.8, 0.145, r)}, bthigh,
                                -1.05, 0.52, 120.0, 6.0, 240.0, arm));
    s.links.push_back(make_link("bshin", 1,
                                {mujoco_capsule(bshin, V(-0.14, -0.07), -2.03, 0.15, r)}, bshin,
                                -0.785, 0.785, 90.0, 4.5, 180.0, arm));
    s.links.push_back(make_link("bfoot", 2,
                                {mujoco_capsule(bfoot, V(0.03, -0.097), -0.27, 0.094, r)}, bfoot,
                                -0.785, 0.4, 60.0, 3.0, 120.0, arm));
    s.links.push_back(make_link("fthigh", 0,
                                {mujoco_capsule(fthigh, V(-0.07, -0.12), 0.52, 0.133, r)}, fthigh,
                                -0.7, 1.0, 120.0, 4.5, 180.0, arm));
    s.links.push_back(make_link("fshin", 4,
                                {mujoco_capsule(fshin, V(0.065, -0.09), -0.6, 0.106, r)}, fshin,
                                -0.87, 1.2, 60.0, 3.0, 120.0, arm));
    s.links.push_back(make_link("ffoot", 5, {mujoco_capsule(ffoot, V(0.045, -0.07), -0.6, 0.07, r)},
                                ffoot, -0.5, 0.5, 30.0, 1.5, 60.0, arm));
    s.friction = 0.4;
    s.control_step = 0.05;
    s.substeps = 10;
    s.control_cost = 0.1;
    s.healthy_bonus = 0.0;
    s.reset_position_noise = 0.1;
    s.reset_velocity_noise = 0.1;
    s.normal_velocity_noise = true;
    return s;
  }
};

/// A body type: a compile-time joint count and a `spec()` with that many joints.
template <class B>
concept Body = requires {
  { B::joint_count } -> std::convertible_to<int>;
  { B::spec() } -> std::same_as<BodySpec>;
};

/// The walker bodies' names, as the programs take them.
inline const std::vector<std::string> body_names{"hopper", "walker", "cheetah"};

/// The one place a walker body's name becomes its type: returns `f.template operator()<B>()` for
/// the body B called `name`; an unknown name is an InvalidArgument listing the known ones.
template <class F>
decltype(auto) with_body(const std::string& name, F&& f) {
  if (name == "hopper") return f.template operator()<Hopper>();
  if (name == "walker") return f.template operator()<Walker2d>();
  if (name == "cheetah") return f.template operator()<Cheetah>();
  throw InvalidArgument("unknown walker body '" + name + "' (hopper, walker or cheetah)");
}

}  // namespace udil::walker
