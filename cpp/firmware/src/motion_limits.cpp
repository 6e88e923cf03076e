// Sanitising wheel commands and the acceleration limit.

#include "terraclean/firmware/motion_limits.hpp"

#include <cmath>

namespace terraclean::firmware {

CommandCheck sanitize_wheel_speeds(WheelSpeeds& command, float max_wheel_speed) {
  if (!std::isfinite(command.left) || !std::isfinite(command.right)) {
    return CommandCheck::kRejected;
  }
  const float fastest = std::fmax(std::fabs(command.left), std::fabs(command.right));
  if (fastest <= max_wheel_speed) {
    return CommandCheck::kAccepted;
  }
  const float scale = max_wheel_speed / fastest;
  command.left *= scale;
  command.right *= scale;
  // Rounding must not leave a wheel a hair above the limit.
  command.left = std::fmax(-max_wheel_speed, std::fmin(max_wheel_speed, command.left));
  command.right = std::fmax(-max_wheel_speed, std::fmin(max_wheel_speed, command.right));
  return CommandCheck::kClamped;
}

WheelSpeeds limit_acceleration(WheelSpeeds current, WheelSpeeds target, float max_acceleration, float dt) {
  const float max_step = max_acceleration * dt;
  const float left_change = target.left - current.left;
  const float right_change = target.right - current.right;
  const float largest = std::fmax(std::fabs(left_change), std::fabs(right_change));
  if (largest <= max_step) {
    return target;
  }
  const float scale = max_step / largest;
  return WheelSpeeds{current.left + left_change * scale, current.right + right_change * scale};
}

}  // namespace terraclean::firmware
