#pragma once
/// Pushing an object along a corridor: drive along the axis, steering to keep
/// the object centred on the bumper and on the axis, until the object is out;
/// detect a lost or slipping object; then back off.

#include "terraclean/control/controller_config.hpp"
#include "terraclean/control/differential_drive.hpp"
#include "terraclean/geometry/types.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::control {

using geometry::Vec2;

/// What the push controller is doing.
enum class PushPhase {
  pushing,      ///< Driving the object along the axis.
  backing_off,  ///< Reversing after the push (or after losing the object).
  done,         ///< Finished: the object was carried to the push's end.
  lost,         ///< Finished: the object was lost or slipped; re-plan.
};

/// One push to make.
struct PushTask {
  Vec2 axis_origin{0.0, 0.0};  ///< A point on the corridor axis, e.g. the object's initial centre [m].
  Vec2 direction{1.0, 0.0};    ///< Unit push direction.
  double object_radius = 0.0;  ///< [m].
  double push_until = 0.0;     ///< Stop pushing once the robot's centre is this far along the axis from axis_origin [m].
  /// Come to rest at push_until rather than drive through it: a relocation,
  /// which leaves its object there. The speed then falls so that the robot
  /// could stop within the distance left at `stop_deceleration`.
  bool stop_at_end = false;
};

/// Steering while pushing aims the object at the axis: with e the object's
/// lateral offset from the axis (the robot's offset from the axis plus the
/// object's offset on the bumper, across the axis), the desired heading is the
/// axis direction turned by -atan(push_axis_gain * e), clamped to +-0.2 rad,
/// and omega = push_heading_gain * (desired heading - heading). The clamp is
/// small because turning the robot shifts the object along the bumper by
/// about (length/2 + r) per radian. Once the object is back on the axis the
/// robot drives straight, even if the object then sits off the bumper's
/// centre (beyond lateral_limit it is reported lost).
///
/// Lost detection: the object is lost when, for more than a grace distance of
/// 0.02 m of the robot's progress along the axis, either its centre is more
/// than lateral_limit from the robot's centre line, or the gap between the
/// bumper's front face and the object's near edge exceeds the gap expected
/// by more than contact_limit. The expected gap is the gap seen at the first
/// update (the robot starts behind the object), less the progress made since,
/// and never below zero; so contact is only required once the robot has
/// closed the initial gap. The initial gap counted is at most the gap at the
/// start place (R_MR - length/2) plus contact_limit: an object much further
/// away than that is treated as not where it should be.
///
/// Backing off reverses straight, along the heading held when it began, until
/// the robot has gone back_off_distance back along that heading.
///
/// A task that stops at its end (a relocation) slows down over its last
/// part, to min(push_speed, sqrt(2 stop_deceleration d)) with d the distance
/// left, but never below approach_speed. The floor stops a pushed object faster
/// than that, so the bumper stays on it.
class PushController {
 public:
  PushController(const ControllerConfig& config, const scenario::Robot& robot);

  void start(const PushTask& task);
  /// Wheel speeds for the robot at `pose` with the object seen at
  /// `object_position` [m].
  WheelSpeeds update(const scenario::Pose& pose, const Vec2& object_position);
  PushPhase phase() const { return phase_; }
  bool finished() const { return phase_ == PushPhase::done || phase_ == PushPhase::lost; }

 private:
  ControllerConfig config_;
  scenario::Robot robot_;
  PushTask task_;
  PushPhase phase_ = PushPhase::done;
  bool lost_ = false;
  Vec2 back_off_from_{0.0, 0.0};
  Vec2 back_off_heading_{1.0, 0.0};  // unit heading when backing off began
  bool first_update_ = true;
  double start_progress_ = 0.0;      // progress along the axis at the first update [m]
  double start_gap_ = 0.0;           // bumper-to-object gap at the first update [m]
  bool suspect_ = false;             // a lost condition holds
  double suspect_since_ = 0.0;       // progress when it began to hold [m]

  void begin_back_off(const scenario::Pose& pose, bool lost);
};

}  // namespace terraclean::control
