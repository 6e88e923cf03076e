#pragma once
/// Dead reckoning of a differential drive from its wheel encoder counts.

#include <cstdint>

namespace terraclean::firmware {

/// Odometry pose: position [m] and heading [rad, in [-pi, pi)] relative to
/// where odometry started (x along the starting heading).
struct OdometryPose {
  float x = 0.0f;
  float y = 0.0f;
  float theta = 0.0f;
};

class WheelOdometry {
 public:
  /// `ticks_per_metre`: encoder counts per metre of wheel travel (> 0);
  /// `wheel_base`: distance between the wheel contact points [m] (> 0).
  WheelOdometry(float ticks_per_metre, float wheel_base);

  /// Integrates the motion since the previous counts. The first call only
  /// records the counts. Counters may wrap around (int32 arithmetic).
  /// Each step moves along the arc's chord at the mid-step heading, exact
  /// for constant wheel speeds over the step.
  void update(std::int32_t left_ticks, std::int32_t right_ticks);

  const OdometryPose& pose() const { return pose_; }
  /// Distance travelled by each wheel since start [m], signed.
  float left_distance() const { return left_distance_; }
  float right_distance() const { return right_distance_; }

  /// Sets the pose, keeping the tick reference.
  void reset(const OdometryPose& pose) { pose_ = pose; }

 private:
  float metres_per_tick_;
  float wheel_base_;
  bool started_ = false;
  std::int32_t last_left_ = 0;
  std::int32_t last_right_ = 0;
  float left_distance_ = 0.0f;
  float right_distance_ = 0.0f;
  OdometryPose pose_;
};

/// `angle` [rad] wrapped into [-pi, pi).
float wrap_angle(float angle);

}  // namespace terraclean::firmware
