#pragma once
/// The executive's RobotDriver on a simulator: each command is one physics step.

#include <functional>
#include <utility>

#include "terraclean/behavior/robot_driver.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::sim_loop {

/// Called after every simulator step, e.g. to record video frames.
using StepObserver = std::function<void(const sim::Simulator& simulator)>;

/// Steps the simulator once per control period.
class SimDriver final : public behavior::RobotDriver {
 public:
  /// `simulator` must outlive the driver.
  explicit SimDriver(sim::Simulator& simulator, StepObserver observer = {})
      : simulator_(simulator), observer_(std::move(observer)) {}
  /// Sets the wheel speeds [m/s] and steps the simulator once.
  void drive(const control::WheelSpeeds& wheels) override {
    simulator_.step({wheels.left, wheels.right});
    if (observer_) {
      observer_(simulator_);
    }
  }
  /// The simulator's time step [s].
  double period() const override { return simulator_.time_step(); }

 private:
  sim::Simulator& simulator_;
  StepObserver observer_;
};

}  // namespace terraclean::sim_loop
