#pragma once
/// The executive on the simulator: Perception from its ground truth, a
/// RobotDriver that steps it, and simulate(), a whole run.

#include <cstdint>
#include <functional>
#include <string>

#include "terraclean/behavior/executive.hpp"
#include "terraclean/behavior/sim_camera.hpp"
#include "terraclean/behavior/vision_perception.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::behavior {

/// Ground truth of a simulator, as the executive would see it from a perfect camera.
class SimPerception final : public Perception {
 public:
  explicit SimPerception(const sim::Simulator& simulator) : simulator_(simulator) {}
  WorldView observe() override;

 private:
  const sim::Simulator& simulator_;
  double outside_since_ = -1.0;
};

/// Called after every simulator step, e.g. to record video frames.
using StepObserver = std::function<void(const sim::Simulator& simulator)>;

/// Called after every step with the executive driving the run, e.g. to show
/// its state and current push to an operator.
using ExecutiveObserver = std::function<void(const Executive& executive, const sim::Simulator& simulator)>;

/// Steps the simulator once per control period.
class SimDriver final : public RobotDriver {
 public:
  explicit SimDriver(sim::Simulator& simulator, StepObserver observer = {})
      : simulator_(simulator), observer_(std::move(observer)) {}
  void drive(const control::WheelSpeeds& wheels) override {
    simulator_.step({wheels.left, wheels.right});
    if (observer_) {
      observer_(simulator_);
    }
  }
  double period() const override { return simulator_.time_step(); }

 private:
  sim::Simulator& simulator_;
  StepObserver observer_;
};

/// What the executive sees the simulated world through.
enum class PerceptionKind {
  truth,   ///< The simulator's ground truth (SimPerception).
  vision,  ///< The synthetic camera's frames, through the detector and tracker (VisionPerception).
};

struct SimulateOptions {
  std::uint64_t seed = 0;          ///< Seeds the simulator's noise, and the camera's.
  double odometry_noise = 0.0;     ///< See sim::SimOptions.
  std::string policy = "primitive";  ///< The run's policy name (RunResult::policy); policy_config() gives `executive`.
  ExecutiveConfig executive;
  PerceptionKind perception = PerceptionKind::truth;
  SimCameraOptions camera;         ///< The camera, for PerceptionKind::vision (its noise seed is `seed`).
  FrameObserver frame_observer;    ///< Optional, called with every camera frame (PerceptionKind::vision).
  RunProgress progress;            ///< Optional progress callback.
  StepObserver observer;           ///< Optional, called after every step.
  ExecutiveObserver executive_observer;  ///< Optional, called after every step, after `observer`.
};

/// Runs the closed-loop executive on a fresh simulator of `scenario`: the
/// whole terraclean-run result, objects, time outside and collisions included.
/// With PerceptionKind::vision, the camera takes frames at its frame rate
/// (SimCameraOptions), each delivered its latency later, and the executive
/// sees only what the detector finds in them, the marker placed at the
/// scenario's marker_height. Throws std::invalid_argument for bad camera
/// options or a marker_height not below the camera.
RunResult simulate(const scenario::Scenario& scenario, const SimulateOptions& options = {});

}  // namespace terraclean::behavior
