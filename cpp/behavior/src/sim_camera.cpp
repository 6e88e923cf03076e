#include "terraclean/behavior/sim_camera.hpp"

#include <algorithm>

namespace terraclean::behavior {

using geometry::Vec2;

vision::PinholeCamera framing_camera(const scenario::Scenario& scenario, const SimCameraOptions& options) {
  const geometry::Bounds bounds = scenario.territory.bounds();
  const Vec2 size = bounds.max - bounds.min;
  const double aspect = static_cast<double>(options.image.width) / options.image.height;
  // The territory and its line, and 5 cm of floor beyond, fit both ways.
  const double margin = 2.0 * (scenario.line_width + 0.05);
  vision::OverheadView view;
  view.center = 0.5 * (bounds.min + bounds.max);
  view.view_height = std::max(size.y() + margin, (size.x() + margin) / aspect);
  view.distance = options.distance;
  view.tilt = options.tilt;
  view.image = options.image;
  view.distortion = options.distortion;
  return vision::PinholeCamera::overhead(view);
}

vision::SceneState scene_of(const sim::Simulator& simulator) {
  vision::SceneState scene;
  const auto& objects = simulator.scenario().objects;
  const auto& states = simulator.objects();
  scene.objects.reserve(objects.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    scenario::Object object = objects[i];
    object.position = states[i].position;
    object.angle = states[i].angle;
    scene.objects.push_back(object);
  }
  scene.robot = simulator.robot().pose;
  return scene;
}

SimCamera::SimCamera(const sim::Simulator& simulator, const vision::PinholeCamera& camera,
                     const vision::CameraNoise& noise)
    : simulator_(simulator), renderer_(simulator.scenario(), camera, noise) {}

std::optional<vision::Frame> SimCamera::next() {
  vision::Frame frame;
  renderer_.render(scene_of(simulator_), index_, frame.image);
  frame.time = simulator_.time();
  frame.index = index_++;
  return frame;
}

}  // namespace terraclean::behavior
