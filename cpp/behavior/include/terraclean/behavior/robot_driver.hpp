#pragma once
/// How the executive moves the robot: the robot interface of the
/// sense-plan-act loop. The simulated robot now (sim_link.hpp), a radio link
/// to the real robot later.

#include "terraclean/control/differential_drive.hpp"

namespace terraclean::behavior {

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;
  /// Sends wheel speeds [m/s] and lets one control period pass.
  virtual void drive(const control::WheelSpeeds& wheels) = 0;
  /// Length of one control period [s].
  virtual double period() const = 0;
};

}  // namespace terraclean::behavior
