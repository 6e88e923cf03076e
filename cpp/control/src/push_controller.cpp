#include "terraclean/control/push_controller.hpp"

#include <algorithm>
#include <cmath>

namespace terraclean::control {

namespace {

// A lost condition must hold over this much progress along the axis [m].
constexpr double kGraceDistance = 0.02;
// The steering correction away from the axis direction is clamped to this [rad].
constexpr double kMaxCorrection = 0.2;

Vec2 left_normal(const Vec2& u) { return {-u.y(), u.x()}; }

}  // namespace

PushController::PushController(const ControllerConfig& config, const scenario::Robot& robot)
    : config_(config), robot_(robot) {}

void PushController::start(const PushTask& task) {
  task_ = task;
  const double norm = task_.direction.norm();
  task_.direction = norm > 0.0 ? Vec2(task_.direction / norm) : Vec2(1.0, 0.0);
  phase_ = PushPhase::pushing;
  lost_ = false;
  first_update_ = true;
  suspect_ = false;
}

void PushController::begin_back_off(const scenario::Pose& pose, bool lost) {
  phase_ = PushPhase::backing_off;
  lost_ = lost;
  back_off_from_ = pose.position;
  back_off_heading_ = geometry::unit_vector(pose.heading);
}

WheelSpeeds PushController::update(const scenario::Pose& pose, const Vec2& object_position) {
  if (phase_ == PushPhase::pushing) {
    const Vec2& u = task_.direction;
    const Vec2 n = left_normal(u);
    const Vec2 heading = geometry::unit_vector(pose.heading);
    const Vec2 heading_normal = left_normal(heading);
    const Vec2 from_origin = pose.position - task_.axis_origin;
    const double progress = from_origin.dot(u);

    const Vec2 to_object = object_position - pose.position;
    const double object_lateral = to_object.dot(heading_normal);
    const double front = 0.5 * robot_.footprint.length;
    const double gap = to_object.dot(heading) - front - task_.object_radius;
    if (first_update_) {
      first_update_ = false;
      start_progress_ = progress;
      // The robot should start at the start place, where the bumper is
      // R_MR - length/2 short of the object; allow contact_limit more.
      const double nominal_gap = robot_.maneuver_radius - front + config_.contact_limit;
      start_gap_ = std::clamp(gap, 0.0, std::max(nominal_gap, 0.0));
    }

    if (progress >= task_.push_until) {
      begin_back_off(pose, false);
    } else {
      const double expected_gap = std::max(start_gap_ - (progress - start_progress_), 0.0);
      const bool off_side = std::abs(object_lateral) > config_.lateral_limit;
      const bool too_far = gap - expected_gap > config_.contact_limit;
      if (off_side || too_far) {
        if (!suspect_) {
          suspect_ = true;
          suspect_since_ = progress;
        }
        if (progress - suspect_since_ > kGraceDistance) begin_back_off(pose, true);
      } else {
        suspect_ = false;
      }
    }

    if (phase_ == PushPhase::pushing) {
      // The object's lateral offset from the axis is the robot's offset from
      // the axis plus the object's offset on the bumper (across the axis);
      // steering on it makes the robot push the object back onto the axis.
      const double robot_lateral = from_origin.dot(n);
      const double object_axis_offset = robot_lateral + to_object.dot(n);
      const double correction = std::clamp(-std::atan(config_.push_axis_gain * object_axis_offset),
                                           -kMaxCorrection, kMaxCorrection);
      const double axis_heading = std::atan2(u.y(), u.x());
      const double error = wrap_angle(axis_heading + correction - pose.heading);
      double speed = config_.push_speed;
      if (task_.stop_at_end) {
        const double left = std::max(0.0, task_.push_until - progress);
        speed = std::clamp(std::sqrt(2.0 * config_.stop_deceleration * left), config_.approach_speed, speed);
      }
      return wheel_speeds(speed, config_.push_heading_gain * error, robot_);
    }
  }

  if (phase_ == PushPhase::backing_off) {
    const double reversed = (back_off_from_ - pose.position).dot(back_off_heading_);
    if (reversed >= config_.back_off_distance) {
      phase_ = lost_ ? PushPhase::lost : PushPhase::done;
      return {};
    }
    return wheel_speeds(-config_.back_off_speed, 0.0, robot_);
  }
  return {};
}

}  // namespace terraclean::control
