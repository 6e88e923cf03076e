#pragma once
/// The camera frame as the console shows it: the detector's findings
/// (vision::draw_detections: territory, objects with their ids, the robot's
/// footprint, coloured by how fresh they are), and over them the push under
/// way: its corridor, the robot's path, the start place, and a relocation's
/// target. Drawn on the console's own thread, never the control loop's.

#include <optional>
#include <opencv2/core.hpp>

#include "terraclean/planning/plan.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::console {

/// The push under way, with where its object was when it was drawn.
struct PushOverlay {
  planning::Push push;
  geometry::Vec2 object_center{0.0, 0.0};  ///< [m]
  double maneuver_radius = 0.0;            ///< R_MR, the start place's radius [m].
};

/// Draws `detections` and `push` onto `frame` (CV_8UC3), mapping the floor
/// into the image through `calibration`.
void draw_frame_overlay(cv::Mat& frame, const vision::Detections& detections, const std::optional<PushOverlay>& push,
                        const vision::Calibration& calibration);

}  // namespace terraclean::console
