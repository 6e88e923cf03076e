#pragma once
/// How the executive moves the robot: the robot interface of the
/// sense-plan-act loop: the simulated robot (terraclean/sim_loop/sim_driver.hpp)
/// or the real one over the radio link (terraclean/link/link_robot_driver.hpp).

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
