#pragma once
/// The synthetic overhead camera on a simulator: a FrameSource that renders
/// the simulator's state at the camera's own frame rate, delivers each frame
/// a fixed latency later, optionally through JPEG as an MJPEG stream would,
/// and the camera that frames a scenario.

#include <cstdint>
#include <deque>

#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"
#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace terraclean::sim_loop {

/// How the simulated camera looks at the territory, and what its frames go
/// through before the executive sees them. The defaults are the realistic
/// camera: 30 frames a second, one frame of latency, moderate noise, JPEG
/// at quality 80.
struct SimCameraOptions {
  double tilt = 0.0;            ///< Optical axis from vertical [rad].
  double distance = 2.0;        ///< From the camera to the territory's centre [m].
  vision::ImageSize image;      ///< [px].
  vision::Distortion distortion;
  vision::CameraNoise noise = vision::CameraNoise::moderate();
  double frame_rate = 30.0;     ///< Frames taken per second of simulated time [1/s], in (0, 1000].
  int latency = 1;              ///< Frame periods from taking a frame to delivering it, in [0, 30].
  /// Each frame is JPEG-encoded and decoded at this quality, 1 to 100, as
  /// an MJPEG stream's are; 0 (the default): not, since at 1280x720 it costs
  /// about 9 ms a frame, more than rendering and detection together.
  int jpeg_quality = 0;

  /// Throws std::invalid_argument naming the field and the value if one is
  /// out of range (the noise included).
  void validate() const;
};

/// A camera whose image shows the whole territory and its line, with a
/// margin: the Kegelring's 1.1 m across 1.2 m of the image height.
vision::PinholeCamera framing_camera(const scenario::Scenario& scenario, const SimCameraOptions& options = {});

/// What the camera sees of `simulator` now: objects where they are (removed
/// ones too, beyond the line) and the robot.
vision::SceneState scene_of(const sim::Simulator& simulator);

/// `frame` through JPEG at `quality` (1 to 100), in place: cv::imencode and
/// cv::imdecode, as an MJPEG stream delivers it.
void jpeg_round_trip(cv::Mat& frame, int quality);

class SimCamera final : public vision::FrameSource {
 public:
  /// `simulator` must outlive the camera. Only `frame_rate`, `latency` and
  /// `jpeg_quality` of `timing` are used (the view is `camera`'s, the noise
  /// `noise`). The camera runs before the simulation starts: the frames
  /// taken before time 0 show the scene as it starts.
  SimCamera(const sim::Simulator& simulator, const vision::PinholeCamera& camera,
            const vision::CameraNoise& noise = vision::CameraNoise::moderate(),
            const SimCameraOptions& timing = {});
  /// The newest frame delivered by the simulator's current time: the one
  /// taken `latency` frame periods ago, stamped with the time it was taken
  /// (0 for those taken before the start).
  /// Between frames it is the same frame again (the same `index`).
  std::optional<vision::Frame> next() override;
  const vision::CameraRenderer& renderer() const { return renderer_; }

 private:
  /// A frame and when it was taken [s] (before 0 for those taken before the start).
  struct Taken {
    double time = 0.0;
    vision::Frame frame;
  };
  /// Renders the simulator's state now as frame `index_`, taken at `time`.
  Taken take(double time);

  const sim::Simulator& simulator_;
  vision::CameraRenderer renderer_;
  double frame_rate_;
  int latency_;
  int jpeg_quality_;
  std::uint64_t index_ = 0;          ///< Of the next frame taken.
  std::deque<Taken> taken_;          ///< Taken, not yet delivered, oldest first.
  std::optional<vision::Frame> delivered_;
};

}  // namespace terraclean::sim_loop
