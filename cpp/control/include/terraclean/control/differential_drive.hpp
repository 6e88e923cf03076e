#pragma once
/// Turning a body velocity into wheel speeds for a differential drive.

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::control {

/// Wheel speeds [m/s], positive forwards.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// Wheel speeds for forward speed `v` [m/s] and turn rate `omega` [rad/s],
/// scaled down together (keeping the curvature) to respect the robot's
/// max_speed and max_angular_speed.
WheelSpeeds wheel_speeds(double v, double omega, const scenario::Robot& robot);

/// `angle` [rad] wrapped into [-pi, pi).
double wrap_angle(double angle);

}  // namespace terraclean::control
