#pragma once
/// The executive's Perception from a simulator's ground truth.

#include "terraclean/behavior/perception.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::sim_loop {

/// Ground truth of a simulator, as the executive would see it from a perfect camera.
class SimPerception final : public behavior::Perception {
 public:
  /// `simulator` must outlive the perception.
  explicit SimPerception(const sim::Simulator& simulator) : simulator_(simulator) {}
  /// The objects where the simulator has them (removed ones as `gone`), the
  /// robot's pose, and how long the robot has been fully outside [s].
  behavior::WorldView observe() override;

 private:
  const sim::Simulator& simulator_;
  double outside_since_ = -1.0;  ///< Simulated time the robot left the territory [s], or −1.
};

}  // namespace terraclean::sim_loop
