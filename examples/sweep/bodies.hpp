#pragma once
/// @file
/// The four robot bodies of the sweep arena. Each is a small type of compile-time facts used as
/// the template argument of `SweepEnvironment<Body>`: action and observation sizes, episode length,
/// shape. Numbers from X-Magical v0.0.4 (docs/sweep.md).

#include <udil/core/errors.hpp>

#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace udil::sweep {

/// Drive constants shared by all bodies (arena units, seconds, kg).
namespace drive {
inline constexpr double body_mass = 1.0;      ///< Mass of the robot base (X-Magical).
inline constexpr double body_friction = 0.5;  ///< Friction of the robot base (X-Magical).
inline constexpr double max_speed = 0.8;  ///< a0 is clipped to +-0.8 units/s (0.1 per env step).
inline constexpr double max_turn_rate =
    2.5;  ///< Turn-rate saturation, rad/s (X-Magical, in effect).
inline constexpr double turn_gain =
    8.0;  ///< a1 is a relative target angle reached in one env step (1/8 s), 1/s.
inline constexpr double servo_max_force = 5.0;   ///< Velocity servo force limit (X-Magical).
inline constexpr double servo_max_torque = 1.0;  ///< Turn servo torque limit (X-Magical).
}  // namespace drive

/// The circular robot with two actuated fingers. Actions (forward, turn, grip).
struct Gripper {
  static constexpr std::string_view name = "gripper";  ///< Name used by the program and files.
  static constexpr int action_dim = 3;                 ///< a0 forward, a1 turn, a2 finger closing.
  static constexpr int observation_dim = 17;           ///< 16 shared + the finger opening.
  static constexpr int horizon = 100;                  ///< Time limit (X-Magical).
  static constexpr bool has_fingers = true;            ///< Fingers are simulated and observed.
  static constexpr double radius = 0.2;                ///< Base radius (X-Magical).
  static constexpr double finger_mass = 1.0 / 8.0;     ///< Mass of each finger (X-Magical).
  static constexpr double finger_friction = 5.0;       ///< Finger friction coefficient (X-Magical).
  static constexpr double finger_width = 0.05;         ///< Width of both finger segments.
  static constexpr double upper_arm_length = 0.22;     ///< Upper arm length (X-Magical).
  static constexpr double forearm_length = 0.14;       ///< Forearm length (X-Magical).
  static constexpr double forearm_tilt = std::numbers::pi / 8;  ///< Forearm tilted inward by pi/8.
  static constexpr double root_x = 0.09;  ///< Finger roots at (+-0.09, 0.02), body frame.
  static constexpr double root_y = 0.02;  ///< See root_x.
  static constexpr double finger_range =
      std::numbers::pi / 8;                         ///< Joint range [0, pi/8] / [-pi/8, 0].
  static constexpr double finger_max_torque = 4.0;  ///< Finger motor torque limit (X-Magical).
  static constexpr double finger_gain = 10.0;       ///< Finger rate = clip(10 * error, +-1) rad/s.
  static constexpr double finger_max_rate = 1.0;    ///< See finger_gain.
};

/// A stick robot: one rectangle `width` across the direction of travel, 0.1 deep.
template <int WidthCentiUnits, int Horizon>
struct Stick {
  static constexpr int action_dim = 2;                      ///< a0 forward, a1 turn.
  static constexpr int observation_dim = 16;                ///< See observation.hpp.
  static constexpr int horizon = Horizon;                   ///< Time limit (X-Magical).
  static constexpr bool has_fingers = false;                ///< No fingers.
  static constexpr double width = WidthCentiUnits / 100.0;  ///< Extent along the body's x axis.
  static constexpr double depth = 0.1;  ///< Extent along the heading (X-Magical).
};

/// 0.3 x 0.1 stick, 100 steps.
struct Shortstick : Stick<30, 100> {
  static constexpr std::string_view name = "shortstick";  ///< Name used by the program and files.
};
/// 0.6 x 0.1 stick, 100 steps.
struct Mediumstick : Stick<60, 100> {
  static constexpr std::string_view name = "mediumstick";  ///< Name used by the program and files.
};
/// 1.6 x 0.1 stick, 50 steps.
struct Longstick : Stick<160, 50> {
  static constexpr std::string_view name = "longstick";  ///< Name used by the program and files.
};

/// The bodies' names, as the programs take them.
inline const std::vector<std::string> body_names{"gripper", "shortstick", "mediumstick",
                                                 "longstick"};

/// The one place a body's name becomes its type: returns `f.template operator()<B>()` for the
/// body B called `name`; an unknown name is an InvalidArgument listing the known ones.
template <class F>
decltype(auto) with_body(const std::string& name, F&& f) {
  if (name == Gripper::name) return f.template operator()<Gripper>();
  if (name == Shortstick::name) return f.template operator()<Shortstick>();
  if (name == Mediumstick::name) return f.template operator()<Mediumstick>();
  if (name == Longstick::name) return f.template operator()<Longstick>();
  throw InvalidArgument("unknown body '" + name +
                        "' (gripper, shortstick, mediumstick or longstick)");
}

}  // namespace udil::sweep
