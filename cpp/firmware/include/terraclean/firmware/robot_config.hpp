#pragma once
/// Configuration of the robot-side command handling, with its defaults.

#include <cstdint>

namespace terraclean::firmware {

/// Shortest watchdog timeout PARAM_SET may set [ms].
inline constexpr std::uint16_t kMinWatchdogTimeoutMs = 20;
/// Longest watchdog timeout PARAM_SET may set [ms].
inline constexpr std::uint16_t kMaxWatchdogTimeoutMs = 2000;
/// Lowest acceleration limit PARAM_SET may set [m/s^2]: keeps the ramp to
/// a watchdog stop short (0.35 m/s stops within 3.5 s at worst).
inline constexpr float kMinAcceleration = 0.1f;
/// A heartbeat older than this no longer sets status::kHostAlive [ms].
inline constexpr std::uint32_t kHostAliveWindowMs = 1000;

struct RobotConfig {
  /// Encoder counts per metre of wheel travel. > 0.
  float ticks_per_metre = 4000.0f;
  /// Distance between the wheels' contact points [m]. > 0.
  float wheel_base = 0.12f;
  /// Wheel speed limit at start, and the ceiling for PARAM_SET [m/s]. > 0.
  float max_wheel_speed = 0.35f;
  /// Wheel acceleration limit at start, and the ceiling for PARAM_SET
  /// [m/s^2]. > 0. Applies to every change, stops included.
  float max_acceleration = 1.5f;
  /// Time without a valid WHEEL_SPEED after which the wheels are commanded
  /// to zero [ms]. In [kMinWatchdogTimeoutMs, kMaxWatchdogTimeoutMs].
  std::uint16_t watchdog_timeout_ms = 200;
  /// Telemetry period [ms]; 0 sends no telemetry.
  std::uint16_t telemetry_period_ms = 50;
  /// The robot's system id in the frames it sends.
  std::uint8_t system_id = 1;
};

/// True when every field is in its documented range (finite, positive).
bool is_valid(const RobotConfig& config);

}  // namespace terraclean::firmware
