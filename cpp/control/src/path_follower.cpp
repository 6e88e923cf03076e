#include "terraclean/control/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace terraclean::control {

namespace {

constexpr double kEpsilon = 1e-9;

// Closest point parameter t in [0, 1] of `p` on segment a-b.
double project(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (length_squared < kEpsilon * kEpsilon) return 1.0;
  return std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double t = project(p, a, b);
  return (p - (a + t * (b - a))).norm();
}

}  // namespace

PathFollower::PathFollower(const ControllerConfig& config, const scenario::Robot& robot)
    : config_(config), robot_(robot) {}

void PathFollower::start(std::vector<Vec2> path) {
  // Drop repeated points; they make zero-length segments.
  path_.clear();
  for (const Vec2& point : path) {
    if (path_.empty() || (point - path_.back()).norm() > kEpsilon) path_.push_back(point);
  }
  segment_ = 0;
  turning_ = false;
  done_ = path_.empty();
}

WheelSpeeds PathFollower::update(const scenario::Pose& pose) {
  if (done_) return {};
  const Vec2& p = pose.position;
  const Vec2& goal = path_.back();
  const double goal_distance = (goal - p).norm();
  if (goal_distance < config_.goal_tolerance) {
    done_ = true;
    return {};
  }

  // Advance along the path, never back: move on to the next segment once the
  // robot has passed the end of the current one or is closer to the next.
  while (segment_ + 2 < path_.size()) {
    const Vec2& a = path_[segment_];
    const Vec2& b = path_[segment_ + 1];
    const Vec2& c = path_[segment_ + 2];
    const bool passed = project(p, a, b) >= 1.0;
    const bool nearer_next = distance_to_segment(p, b, c) < distance_to_segment(p, a, b);
    if (!passed && !nearer_next) break;
    ++segment_;
  }

  // The look-ahead point: `lookahead` along the path from the robot's
  // projection on its segment; the goal itself once it is that close.
  Vec2 target = goal;
  if (goal_distance >= config_.lookahead && segment_ + 1 < path_.size()) {
    const Vec2& a = path_[segment_];
    const Vec2& b = path_[segment_ + 1];
    Vec2 from = a + project(p, a, b) * (b - a);
    double remaining = config_.lookahead;
    for (std::size_t i = segment_ + 1; i < path_.size(); ++i) {
      const double length = (path_[i] - from).norm();
      if (remaining <= length) {
        target = from + (remaining / length) * (path_[i] - from);
        break;
      }
      remaining -= length;
      from = path_[i];
    }
  }

  const Vec2 to_target = target - p;
  const double target_distance = to_target.norm();
  if (target_distance < kEpsilon) return {};  // only if the look-ahead point is on the robot
  const double alpha = wrap_angle(std::atan2(to_target.y(), to_target.x()) - pose.heading);

  // Turn in place when the target is far off the heading (with hysteresis).
  const double exit_angle = 0.25 * config_.turn_in_place_angle;
  if (std::abs(alpha) > config_.turn_in_place_angle) turning_ = true;
  if (turning_ && std::abs(alpha) < exit_angle) turning_ = false;
  if (turning_) {
    const double max_rate = robot_.max_angular_speed;
    const double omega = std::clamp(config_.heading_gain * alpha, -max_rate, max_rate);
    return wheel_speeds(0.0, omega, robot_);
  }

  double v = std::min(config_.cruise_speed, robot_.max_speed);
  if (goal_distance < config_.slow_down_distance && config_.slow_down_distance > 0.0) {
    const double approach = std::min(config_.approach_speed, v);
    v = approach + (v - approach) * goal_distance / config_.slow_down_distance;
  }
  const double omega = 2.0 * v * std::sin(alpha) / target_distance;
  return wheel_speeds(v, omega, robot_);
}

}  // namespace terraclean::control
