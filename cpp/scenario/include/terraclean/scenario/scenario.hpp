#pragma once
/// The scenario model: territory, robot and objects of one cleaning task
/// (docs/formats.md, "Scenario"). Plain data; see validate.hpp for the rules
/// and json.hpp for the file format.

#include <string>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::scenario {

using geometry::Vec2;

/// A planar pose: position [m] and heading [rad, CCW from +x].
struct Pose {
  Vec2 position{0.0, 0.0};
  double heading = 0.0;
};

/// The robot's rectangular footprint, centred on its pose.
struct Footprint {
  double length = 0.15;  ///< Along the heading [m].
  double width = 0.13;   ///< Across the heading [m].
};

/// A differential-drive robot. Defaults describe a small Kegelring robot.
struct Robot {
  Pose pose;                       ///< Required in files.
  double maneuver_radius = 0.11;   ///< R_MR [m] (docs/model.md, Definition 1). Required in files.
  Footprint footprint;             ///< Body rectangle; its circumradius must be <= R_MR.
  double max_speed = 0.35;         ///< Wheel speed limit [m/s].
  double max_angular_speed = 4.0;  ///< Turn rate limit [rad/s].
  double max_acceleration = 1.5;   ///< Wheel acceleration limit [m/s^2].
  double wheel_base = 0.12;        ///< Distance between the wheels [m].
  double mass = 0.8;               ///< [kg].
  double marker_size = 0.06;       ///< Side of the ArUco marker on top [m].
  double marker_height = 0.0;      ///< Height of the marker above the floor: the robot's top [m]; 0 draws it on the floor.

  /// The footprint rectangle at the robot's pose.
  geometry::OrientedRect body() const;
  /// Radius of the circle circumscribing the footprint [m].
  double circumradius() const;
};

enum class ObjectShape { circle, box };

/// An object to push out (docs/model.md, "The task": O_i = (x_i, y_i, r_i)).
struct Object {
  std::string id;              ///< Unique within the scenario.
  Vec2 position{0.0, 0.0};     ///< Centre [m].
  double radius = 0.035;       ///< Circumscribed radius r_i [m]; the planner's view.
  ObjectShape shape = ObjectShape::circle;
  Vec2 size{0.0, 0.0};         ///< Box width and height [m]; unused for circles.
  double angle = 0.0;          ///< Box orientation [rad]; unused for circles.
  double mass = 0.05;          ///< [kg].

  /// The circumscribed circle.
  geometry::Disc disc() const { return {position, radius}; }
  /// The box rectangle (only meaningful for shape == box).
  geometry::OrientedRect box() const;
};

/// Physical constants for the simulator.
struct Physics {
  double floor_friction = 0.35;        ///< Coefficient of floor friction (Coulomb), >= 0.
  double object_friction = 0.5;        ///< Friction between bodies, >= 0.
  double time_step = 1.0 / 60.0;       ///< Simulation step [s].
};

/// One cleaning task.
struct Scenario {
  std::string name = "unnamed";
  geometry::ConvexRegion territory = geometry::ConvexRegion::circle({0.0, 0.0}, 0.5);  ///< Inner edge of the line.
  double line_width = 0.05;  ///< Width of the boundary line, drawn outwards [m].
  Robot robot;
  std::vector<Object> objects;
  Physics physics;
  double time_limit = 120.0;  ///< [s].
};

}  // namespace terraclean::scenario
