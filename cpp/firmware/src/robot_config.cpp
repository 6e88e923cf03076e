// Range checks of the robot configuration.

#include "terraclean/firmware/robot_config.hpp"

#include <cmath>

namespace terraclean::firmware {
namespace {

bool positive(float value) { return std::isfinite(value) && value > 0.0f; }

}  // namespace

bool is_valid(const RobotConfig& config) {
  return positive(config.ticks_per_metre) && positive(config.wheel_base) && positive(config.max_wheel_speed) &&
         positive(config.max_acceleration) && config.watchdog_timeout_ms >= kMinWatchdogTimeoutMs &&
         config.watchdog_timeout_ms <= kMaxWatchdogTimeoutMs;
}

}  // namespace terraclean::firmware
