#pragma once
/// The executive's Perception from camera frames: detect, track, and hand the
/// loop the robot's pose and the objects with stable ids. The same class
/// serves the synthetic camera in the simulator (terraclean/sim_loop/sim_camera.hpp) and any
/// cv::VideoCapture source on a real setup.

#include <cstdint>
#include <functional>
#include <optional>

#include "terraclean/behavior/perception.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/detector.hpp"
#include "terraclean/vision/frame_source.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::perception {

/// The detector's settings for `robot` (its marker size and body), a
/// boundary line `line_width` wide and a marker `marker_height` above the
/// floor [m].
vision::DetectorConfig detector_config(const scenario::Robot& robot, double line_width = 0.05,
                                       double marker_height = 0.0);
/// The radius of `scenario`'s cans when every object is a circle of one
/// radius (the detector then splits blobs of touching cans), else 0 [m].
double can_radius(const scenario::Scenario& scenario);
/// The tracker's settings for `robot`.
vision::TrackerConfig tracker_config(const scenario::Robot& robot);

/// Called with every frame and what was made of it, e.g. to record video.
using FrameObserver = std::function<void(const vision::Frame& frame, const vision::Detections& detections)>;

class VisionPerception final : public behavior::Perception {
 public:
  /// `scenario` gives the territory the loop plans in and the robot's shape;
  /// it and `camera` must outlive the perception.
  /// `marker_height` [m]: how far above the floor the robot's marker is
  /// (needs a calibration with a camera matrix when > 0).
  VisionPerception(const scenario::Scenario& scenario, vision::FrameSource& camera, vision::Calibration calibration,
                   FrameObserver observer = {}, double marker_height = 0.0);

  /// Takes the next frame; a frame of the same index as the last one (the
  /// camera took none since) changes nothing. Objects still on the territory are `objects`
  /// (circles of their detected circumscribed radius), those fully outside
  /// are `gone`; `settling` while a track on the territory is younger than
  /// 3 frames or was missed in the last one. Until the marker is first seen, after more than 3 frames
  /// without it, or once the camera is lost, `robot_lost` is set and `robot`
  /// is the last pose known (the scenario's at first).
  behavior::WorldView observe() override;

  /// The tracked detections of the last frame.
  const vision::Detections& detections() const { return tracker_.current(); }
  /// The raw detections of the last frame, with stage times.
  const vision::FrameDetections& frame() const { return frame_; }
  const vision::Calibration& calibration() const { return detector_.calibration(); }
  /// True once the camera delivered no frame.
  bool camera_lost() const { return camera_lost_; }

 private:
  const scenario::Scenario& scenario_;
  vision::FrameSource& camera_;
  vision::Detector detector_;
  vision::Tracker tracker_;
  vision::FrameDetections frame_;
  FrameObserver observer_;
  bool camera_lost_ = false;
  std::optional<std::uint64_t> last_index_;  ///< Of the last frame detected in.
  double last_time_ = 0.0;
  double outside_since_ = -1.0;
};

}  // namespace terraclean::perception
