#pragma once
/// Gains and limits of the motion controllers, with their units. The
/// defaults suit the Kegelring robot of the scenario defaults.

namespace terraclean::control {

struct ControllerConfig {
  // Path following (pure pursuit).
  double lookahead = 0.08;            ///< Look-ahead distance along the path [m].
  double cruise_speed = 0.32;         ///< Forward speed on the path [m/s], capped by the robot's max_speed.
  double slow_down_distance = 0.12;   ///< Speed falls linearly to `approach_speed` over this distance to the goal [m].
  double approach_speed = 0.04;       ///< Speed near the goal [m/s].
  double goal_tolerance = 0.01;       ///< A path is done within this distance of its end [m].
  double turn_in_place_angle = 0.8;   ///< Turn in place first when the look-ahead point is further off the heading [rad].
  // Positioning.
  double heading_tolerance = 0.03;    ///< Positioning is done within this heading error [rad].
  double heading_gain = 4.0;          ///< Turn rate per radian of heading error [1/s].
  // Pushing.
  double push_speed = 0.2;            ///< Forward speed while pushing [m/s].
  double push_heading_gain = 3.0;     ///< Turn rate per radian of error towards the steering point [1/s].
  double push_axis_gain = 8.0;        ///< Steering per metre of lateral offset from the corridor axis [rad/m].
  double lateral_limit = 0.035;       ///< The object is lost when its centre strays this far from the bumper's centre line [m].
  double contact_limit = 0.03;        ///< The object is lost when it is this far ahead of the bumper [m].
  double back_off_distance = 0.06;    ///< How far to reverse after a push or a lost object [m].
  double back_off_speed = 0.12;       ///< [m/s].
  double stop_deceleration = 0.6;     ///< A relocation's braking towards its end [m/s^2]; below the floor's grip on an object, so that the robot's bumper stays on it.
};

}  // namespace terraclean::control
