#pragma once
/// Test-only kinematic model of a differential-drive robot: the wheels follow
/// their commanded speeds within the robot's acceleration limit, and the body
/// moves as a unicycle. Closes the loop around the motion controllers.

#include <algorithm>
#include <cmath>

#include "terraclean/control/differential_drive.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::test {

class Unicycle {
 public:
  static constexpr double dt = 1.0 / 60.0;  ///< Step [s].

  explicit Unicycle(const scenario::Robot& robot) : robot_(robot), pose_(robot.pose) {}

  /// Advances one step with the wheels commanded to `command` [m/s].
  void step(const control::WheelSpeeds& command) {
    const double max_change = robot_.max_acceleration * dt;
    left_ += std::clamp(command.left - left_, -max_change, max_change);
    right_ += std::clamp(command.right - right_, -max_change, max_change);
    const double v = 0.5 * (left_ + right_);
    const double omega = (right_ - left_) / robot_.wheel_base;
    const double mid_heading = pose_.heading + 0.5 * omega * dt;
    pose_.position.x() += v * dt * std::cos(mid_heading);
    pose_.position.y() += v * dt * std::sin(mid_heading);
    pose_.heading = control::wrap_angle(pose_.heading + omega * dt);
  }

  const scenario::Pose& pose() const { return pose_; }
  double left() const { return left_; }
  double right() const { return right_; }
  /// Forward speed of the body [m/s].
  double speed() const { return 0.5 * (left_ + right_); }

 private:
  scenario::Robot robot_;
  scenario::Pose pose_;
  double left_ = 0.0;
  double right_ = 0.0;
};

}  // namespace terraclean::test
