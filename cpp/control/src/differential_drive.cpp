#include "terraclean/control/differential_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terraclean::control {

WheelSpeeds wheel_speeds(double v, double omega, const scenario::Robot& robot) {
  const double half_difference = 0.5 * omega * robot.wheel_base;
  const double left = v - half_difference;
  const double right = v + half_difference;
  // One common factor for both wheels keeps the curvature omega / v.
  double scale = 1.0;
  const double fastest = std::max(std::abs(left), std::abs(right));
  if (fastest > robot.max_speed) scale = std::min(scale, std::max(robot.max_speed, 0.0) / fastest);
  if (std::abs(omega) > robot.max_angular_speed)
    scale = std::min(scale, std::max(robot.max_angular_speed, 0.0) / std::abs(omega));
  return {left * scale, right * scale};
}

double wrap_angle(double angle) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  return wrapped - std::numbers::pi;
}

}  // namespace terraclean::control
