#include "terraclean/behavior/sim_link.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>

namespace terraclean::behavior {

WorldView SimPerception::observe() {
  WorldView view;
  view.time = simulator_.time();
  view.robot = simulator_.robot().pose;
  const auto& objects = simulator_.scenario().objects;
  const auto& states = simulator_.objects();
  for (std::size_t i = 0; i < states.size(); ++i) {
    scenario::Object seen = objects[i];
    seen.position = states[i].position;
    seen.angle = states[i].angle;
    (states[i].removed ? view.gone : view.objects).push_back(seen);
  }
  if (simulator_.robot_outside()) {
    if (outside_since_ < 0.0) {
      outside_since_ = view.time;
    }
    view.outside_for = view.time - outside_since_;
  } else {
    outside_since_ = -1.0;
  }
  return view;
}

RunResult simulate(const scenario::Scenario& scenario, const SimulateOptions& options) {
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
  Executive executive(scenario, options.executive);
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
  RunResult result;
  if (options.perception == PerceptionKind::vision) {
    const vision::PinholeCamera camera = framing_camera(scenario, options.camera);
    vision::CameraNoise noise = options.camera.noise;
    noise.seed = options.seed;
    SimCamera frames(simulator, camera, noise, options.camera);
    // The detector places the marker at the height the camera sees it at.
    VisionPerception perception(scenario, frames, vision::Calibration::of(camera), options.frame_observer,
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
  result.time_outside = simulator.time_outside();
  result.collisions = simulator.collisions();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace terraclean::behavior
