#include "terraclean/sim_loop/simulate.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>

#include "terraclean/sim_loop/run_conditions.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"

namespace terraclean::sim_loop {

std::string_view to_string(PerceptionKind kind) { return kind == PerceptionKind::vision ? "vision" : "truth"; }

std::optional<PerceptionKind> perception_kind_from_string(std::string_view name) {
  if (name == "truth") return PerceptionKind::truth;
  if (name == "vision") return PerceptionKind::vision;
  return std::nullopt;
}

behavior::RunResult simulate(const scenario::Scenario& scenario, const SimulateOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  if (options.perception == PerceptionKind::vision) {
    options.camera.validate();
    const double camera_height = framing_camera(scenario, options.camera).pose().position.z();
    if (!(scenario.robot.marker_height < camera_height)) {
      std::ostringstream message;
      message << "/robot/marker_height: must be below the camera's height above the floor (" << camera_height
              << " m), got " << scenario.robot.marker_height;
      throw std::invalid_argument(message.str());
    }
  }
  sim::SimOptions sim_options;
  sim_options.seed = options.seed;
  sim_options.odometry_noise = options.odometry_noise;
  sim::Simulator simulator(scenario, sim_options);
  behavior::Executive executive(scenario, options.executive);
  StepObserver step_observer = options.observer;
  if (options.executive_observer) {
    step_observer = [&](const sim::Simulator& stepped) {
      if (options.observer) {
        options.observer(stepped);
      }
      options.executive_observer(executive, stepped);
    };
  }
  SimDriver driver(simulator, step_observer);
  behavior::RunResult result;
  if (options.perception == PerceptionKind::vision) {
    const vision::PinholeCamera camera = framing_camera(scenario, options.camera);
    vision::CameraNoise noise = options.camera.noise;
    noise.seed = options.seed;
    SimCamera frames(simulator, camera, noise, options.camera);
    // The detector places the marker at the height the camera sees it at.
    perception::VisionPerception perception(scenario, frames, vision::Calibration::of(camera), options.frame_observer,
                                scenario.robot.marker_height);
    result = executive.run(perception, driver, options.progress);
    // The executive's clock is the last frame's; the run ends now.
    result.sim_time = simulator.time();
  } else {
    SimPerception perception(simulator);
    result = executive.run(perception, driver, options.progress);
  }
  for (const auto& state : simulator.objects()) {
    result.objects.push_back({state.id, state.position, state.removed, state.removed_at});
  }
  result.policy = options.policy;
  result.conditions = conditions_to_json(options);
  result.time_outside = simulator.time_outside();
  result.collisions = simulator.collisions();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace terraclean::sim_loop
