#pragma once
/// Positioning at the start place: turn in place to the push heading.

#include "terraclean/control/controller_config.hpp"
#include "terraclean/control/differential_drive.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::control {

class Positioner {
 public:
  Positioner(const ControllerConfig& config, const scenario::Robot& robot);

  /// Starts turning towards `heading` [rad].
  void start(double heading);
  /// Wheel speeds (equal and opposite) for the robot at `pose`; zero once done().
  WheelSpeeds update(const scenario::Pose& pose);
  /// True once the heading error is within heading_tolerance.
  bool done() const { return done_; }

 private:
  ControllerConfig config_;
  scenario::Robot robot_;
  double heading_ = 0.0;
  bool done_ = true;
};

}  // namespace terraclean::control
