#pragma once
/// The synthetic overhead camera on a simulator: a FrameSource that renders
/// the simulator's current state, and the camera that frames a scenario.

#include <cstdint>

#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"
#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace terraclean::behavior {

/// How the simulated camera looks at the territory.
struct SimCameraOptions {
  double tilt = 0.0;            ///< Optical axis from vertical [rad].
  double distance = 2.0;        ///< From the camera to the territory's centre [m].
  vision::ImageSize image;      ///< [px].
  vision::Distortion distortion;
  vision::CameraNoise noise = vision::CameraNoise::moderate();
};

/// A camera whose image shows the whole territory and its line, with a
/// margin: the Kegelring's 1.1 m across 1.2 m of the image height.
vision::PinholeCamera framing_camera(const scenario::Scenario& scenario, const SimCameraOptions& options = {});

/// What the camera sees of `simulator` now: objects where they are (removed
/// ones too, beyond the line) and the robot.
vision::SceneState scene_of(const sim::Simulator& simulator);

class SimCamera final : public vision::FrameSource {
 public:
  /// `simulator` must outlive the camera.
  SimCamera(const sim::Simulator& simulator, const vision::PinholeCamera& camera,
            const vision::CameraNoise& noise = vision::CameraNoise::moderate());
  /// Renders the simulator's current state, stamped with its time.
  std::optional<vision::Frame> next() override;
  const vision::CameraRenderer& renderer() const { return renderer_; }

 private:
  const sim::Simulator& simulator_;
  vision::CameraRenderer renderer_;
  std::uint64_t index_ = 0;
};

}  // namespace terraclean::behavior
