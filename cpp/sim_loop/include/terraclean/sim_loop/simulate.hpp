#pragma once
/// simulate(): a whole closed-loop run of the executive on a fresh
/// simulator, seen through ground truth or the synthetic camera.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "terraclean/behavior/executive.hpp"
#include "terraclean/behavior/run.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/sim/simulator.hpp"
#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/sim_loop/sim_driver.hpp"

namespace terraclean::sim_loop {

/// Called after every step with the executive driving the run, e.g. to show
/// its state and current push to an operator.
using ExecutiveObserver = std::function<void(const behavior::Executive& executive, const sim::Simulator& simulator)>;

/// What the executive sees the simulated world through.
enum class PerceptionKind {
  truth,   ///< The simulator's ground truth (SimPerception).
  vision,  ///< The synthetic camera's frames, through the detector and tracker (VisionPerception).
};

/// "truth" or "vision", as the command line and run files name them.
std::string_view to_string(PerceptionKind kind);
/// The kind `name` names ("truth" or "vision"); nullopt for any other.
std::optional<PerceptionKind> perception_kind_from_string(std::string_view name);

/// How simulate() runs: the world's seed, the executive, and what it sees through.
struct SimulateOptions {
  std::uint64_t seed = 0;               ///< Seeds the simulator's noise, and the camera's.
  double odometry_noise = 0.0;          ///< See sim::SimOptions.
  std::string policy = "primitive";     ///< The run's policy name (RunResult::policy); policy_config() gives `executive`.
  behavior::ExecutiveConfig executive;
  PerceptionKind perception = PerceptionKind::truth;
  SimCameraOptions camera;              ///< The camera, for PerceptionKind::vision (its noise seed is `seed`).
  perception::FrameObserver frame_observer;  ///< Optional, called with every camera frame (PerceptionKind::vision).
  behavior::RunProgress progress;       ///< Optional progress callback.
  StepObserver observer;                ///< Optional, called after every step.
  ExecutiveObserver executive_observer;  ///< Optional, called after every step, after `observer`.
};

/// Runs the closed-loop executive on a fresh simulator of `scenario`: the
/// whole terraclean-run result, objects, time outside and collisions included.
/// With PerceptionKind::vision, the camera takes frames at its frame rate
/// (SimCameraOptions), each delivered its latency later, and the executive
/// sees only what the detector finds in them, the marker placed at the
/// scenario's marker_height. Throws std::invalid_argument for bad camera
/// options or a marker_height not below the camera.
behavior::RunResult simulate(const scenario::Scenario& scenario, const SimulateOptions& options = {});

}  // namespace terraclean::sim_loop
