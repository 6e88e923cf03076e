#pragma once
/// How long a push takes the robot, estimated from its speeds: the cost the
/// extended planner minimises. Drive the path at cruise speed and slow down
/// at its end, turn in place where the path bends and to the push heading,
/// push at push speed, back off. The defaults match the motion controllers'
/// defaults on the Kegelring robot; the estimate only has to rank pushes
/// the way the clock would.

#include <span>

#include "terraclean/geometry/types.hpp"
#include "terraclean/planning/plan.hpp"

namespace terraclean::planning {

struct PushTimeModel {
  double drive_speed = 0.32;   ///< Cruise speed along paths [m/s].
  double arrive_time = 0.55;   ///< Extra time to slow down and settle at the path's end [s].
  double turn_rate = 3.0;      ///< Mean rate of a turn in place [rad/s].
  double turn_settle = 0.25;   ///< Extra time to settle each turn larger than `turn_free` [s].
  double turn_free = 0.1;      ///< Heading changes up to this are taken on the move [rad].
  double push_speed = 0.2;     ///< Speed while pushing [m/s].
  double relocate_stop = 0.4;  ///< Extra time to stop a relocated object on its target [s].
  double back_off_time = 0.6;  ///< Reversing after a push [s].
};

/// Time to turn in place through `angle` [rad] (either sense) [s].
double turn_time(const PushTimeModel& model, double angle);

/// Time to drive `path` [m] from `heading` [rad] and stand at its end facing
/// `final_heading` [rad] [s]: turns where it bends, cruise, arrival.
double drive_time(const PushTimeModel& model, double heading, std::span<const Vec2> path, double final_heading);

/// A lower bound-like estimate of drive_time() for the straight line from
/// `from` to `to` [s].
double straight_drive_time(const PushTimeModel& model, double heading, const Vec2& from, const Vec2& to,
                           double final_heading);

/// Time to push, from the start place to `push`'s end and back to robot_final [s].
double push_time(const PushTimeModel& model, const Push& push, double object_radius, double nose);

}  // namespace terraclean::planning
