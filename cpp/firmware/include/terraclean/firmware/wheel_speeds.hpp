#pragma once
/// Wheel speeds of a differential drive on the robot side (float: the
/// microcontroller's FPU is single precision).

namespace terraclean::firmware {

/// Wheel speeds [m/s], positive forwards.
struct WheelSpeeds {
  float left = 0.0f;
  float right = 0.0f;
};

}  // namespace terraclean::firmware
