#include "terraclean/control/positioner.hpp"

#include <algorithm>
#include <cmath>

namespace terraclean::control {

namespace {
// Below this turn rate the wheels of a small robot barely move [rad/s].
constexpr double kMinTurnRate = 0.3;
}  // namespace

Positioner::Positioner(const ControllerConfig& config, const scenario::Robot& robot)
    : config_(config), robot_(robot) {}

void Positioner::start(double heading) {
  heading_ = heading;
  done_ = false;
}

WheelSpeeds Positioner::update(const scenario::Pose& pose) {
  if (done_) return {};
  const double error = wrap_angle(heading_ - pose.heading);
  if (std::abs(error) < config_.heading_tolerance) {
    done_ = true;
    return {};
  }
  const double max_rate = robot_.max_angular_speed;
  double omega = std::clamp(config_.heading_gain * error, -max_rate, max_rate);
  const double min_rate = std::min(kMinTurnRate, max_rate);
  if (std::abs(omega) < min_rate) omega = std::copysign(min_rate, error);
  return wheel_speeds(0.0, omega, robot_);
}

}  // namespace terraclean::control
