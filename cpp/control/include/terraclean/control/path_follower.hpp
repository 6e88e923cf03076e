#pragma once
/// Pure-pursuit path following for a differential drive, with a slow-down
/// before the goal.
///
/// The robot only drives forwards. When the look-ahead point (or the goal, once
/// the robot is within `lookahead` of it) is more than turn_in_place_angle off
/// the heading, the robot first turns in place towards it, and keeps turning
/// until it is within a quarter of that angle (hysteresis), then drives on. A
/// goal just behind the robot is therefore reached by turning round and
/// driving forwards, never by reversing. Once done(), the follower stays done
/// (zero speeds) until the next start().

#include <vector>

#include "terraclean/control/controller_config.hpp"
#include "terraclean/control/differential_drive.hpp"
#include "terraclean/geometry/types.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::control {

using geometry::Vec2;

class PathFollower {
 public:
  PathFollower(const ControllerConfig& config, const scenario::Robot& robot);

  /// Starts following `path` [m] (at least one point; its last point is the goal).
  void start(std::vector<Vec2> path);
  /// Wheel speeds for the robot at `pose`. Zero once done().
  WheelSpeeds update(const scenario::Pose& pose);
  /// True once the robot is within goal_tolerance of the goal.
  bool done() const { return done_; }

 private:
  ControllerConfig config_;
  scenario::Robot robot_;
  std::vector<Vec2> path_;
  std::size_t segment_ = 0;  // index of the segment the robot is on
  bool turning_ = false;     // turning in place towards the look-ahead point
  bool done_ = true;
};

}  // namespace terraclean::control
