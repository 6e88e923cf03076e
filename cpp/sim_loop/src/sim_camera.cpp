#include "terraclean/sim_loop/sim_camera.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace terraclean::sim_loop {

using geometry::Vec2;

namespace {

/// Times within this of a frame's are that frame's [s].
constexpr double kTimeTolerance = 1e-9;

std::string number_text(double value) {
  std::string text = std::to_string(value);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

}  // namespace

void SimCameraOptions::validate() const {
  if (!(std::isfinite(frame_rate) && frame_rate > 0.0 && frame_rate <= 1000.0)) {
    throw std::invalid_argument("camera frame_rate must be in (0, 1000] frames per second, got " +
                                number_text(frame_rate));
  }
  if (latency < 0 || latency > 30) {
    throw std::invalid_argument("camera latency must be 0 to 30 frames, got " + std::to_string(latency));
  }
  if (jpeg_quality < 0 || jpeg_quality > 100) {
    throw std::invalid_argument("camera jpeg_quality must be 1 to 100, or 0 for none, got " +
                                std::to_string(jpeg_quality));
  }
  noise.validate();
}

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

void jpeg_round_trip(cv::Mat& frame, int quality) {
  if (quality < 1 || quality > 100) {
    throw std::invalid_argument("JPEG quality must be 1 to 100, got " + std::to_string(quality));
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", frame, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw std::runtime_error("cv::imencode cannot write JPEG here");
  }
  cv::imdecode(bytes, cv::IMREAD_COLOR, &frame);
}

SimCamera::SimCamera(const sim::Simulator& simulator, const vision::PinholeCamera& camera,
                     const vision::CameraNoise& noise, const SimCameraOptions& timing)
    : simulator_(simulator),
      renderer_(simulator.scenario(), camera, noise),
      frame_rate_(timing.frame_rate),
      latency_(timing.latency),
      jpeg_quality_(timing.jpeg_quality) {
  SimCameraOptions check = timing;
  check.noise = noise;
  check.validate();
}

SimCamera::Taken SimCamera::take(double time) {
  Taken taken{time, {}};
  vision::Frame& frame = taken.frame;
  renderer_.render(scene_of(simulator_), index_, frame.image);
  if (jpeg_quality_ > 0) {
    jpeg_round_trip(frame.image, jpeg_quality_);
  }
  // The simulation's clock starts at 0: frames from before are stamped 0.
  frame.time = std::max(time, 0.0);
  frame.index = index_++;
  return taken;
}

std::optional<vision::Frame> SimCamera::next() {
  const double now = simulator_.time();
  const double period = 1.0 / frame_rate_;
  if (!delivered_ && taken_.empty()) {
    // Before the start the scene stands still: the frames taken then, the
    // last `latency` of which are still on their way, show it as it starts.
    for (int k = latency_; k >= 1; --k) {
      taken_.push_back(take(-k * period));
    }
  }
  // Every frame time passed since the last: the simulator steps at least
  // as often as the camera takes frames, so at most one normally.
  while (now + kTimeTolerance >= static_cast<double>(index_ - static_cast<std::uint64_t>(latency_)) * period) {
    taken_.push_back(take(static_cast<double>(index_ - static_cast<std::uint64_t>(latency_)) * period));
  }
  while (!taken_.empty() && taken_.front().time + latency_ * period <= now + kTimeTolerance) {
    delivered_ = std::move(taken_.front().frame);
    taken_.pop_front();
  }
  return delivered_;
}

}  // namespace terraclean::sim_loop
