// Differential-drive odometry: each step is an arc of constant curvature
// given by the two wheels' travel; the robot moves along its chord, at the
// heading halfway through the turn.

#include "terraclean/firmware/odometry.hpp"

#include <cmath>

namespace terraclean::firmware {
namespace {

constexpr float kPi = 3.14159265358979323846f;

std::int32_t ticks_between(std::int32_t before, std::int32_t after) {
  // Modular difference, so a counter wrapping from INT32_MAX to INT32_MIN
  // reads as a small step.
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(after) - static_cast<std::uint32_t>(before));
}

}  // namespace

float wrap_angle(float angle) {
  float wrapped = std::fmod(angle + kPi, 2.0f * kPi);
  if (wrapped < 0.0f) {
    wrapped += 2.0f * kPi;
  }
  wrapped -= kPi;
  return wrapped >= kPi ? -kPi : wrapped;
}

WheelOdometry::WheelOdometry(float ticks_per_metre, float wheel_base)
    : metres_per_tick_(1.0f / ticks_per_metre), wheel_base_(wheel_base) {}

void WheelOdometry::update(std::int32_t left_ticks, std::int32_t right_ticks) {
  if (!started_) {
    started_ = true;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    return;
  }
  const float left = static_cast<float>(ticks_between(last_left_, left_ticks)) * metres_per_tick_;
  const float right = static_cast<float>(ticks_between(last_right_, right_ticks)) * metres_per_tick_;
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  left_distance_ += left;
  right_distance_ += right;

  const float forward = 0.5f * (left + right);
  const float turn = (right - left) / wheel_base_;
  const float heading = pose_.theta + 0.5f * turn;
  // Chord of the arc: 2 R sin(turn / 2) = forward * sinc(turn / 2).
  const float half = 0.5f * turn;
  const float chord = std::fabs(half) < 1e-4f ? forward * (1.0f - half * half / 6.0f) : forward * std::sin(half) / half;
  pose_.x += chord * std::cos(heading);
  pose_.y += chord * std::sin(heading);
  pose_.theta = wrap_angle(pose_.theta + turn);
}

}  // namespace terraclean::firmware
