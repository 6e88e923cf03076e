#pragma once
/// Making wheel commands safe to apply: reject non-finite speeds, scale
/// down over-fast ones, and bound how fast the wheel speeds change.

#include "terraclean/firmware/wheel_speeds.hpp"

namespace terraclean::firmware {

/// Verdict on a commanded pair of wheel speeds.
enum class CommandCheck : unsigned char {
  kAccepted,
  /// Scaled down to the speed limit.
  kClamped,
  /// NaN or infinite: not to be applied.
  kRejected,
};

/// Checks `command` against `max_wheel_speed` [m/s, > 0]. A NaN or infinite
/// speed rejects the command (left unchanged). If a wheel is faster than the
/// limit, both speeds are scaled by the same factor, so the faster wheel
/// runs at the limit and the curvature of the path is kept.
CommandCheck sanitize_wheel_speeds(WheelSpeeds& command, float max_wheel_speed);

/// The wheel speeds one step of `dt` [s] after `current` on the way to
/// `target`, when neither wheel may change by more than
/// `max_acceleration` [m/s^2] * dt. The change of both wheels is scaled by
/// one factor, so the ratio of the two changes is kept while ramping.
WheelSpeeds limit_acceleration(WheelSpeeds current, WheelSpeeds target, float max_acceleration, float dt);

}  // namespace terraclean::firmware
