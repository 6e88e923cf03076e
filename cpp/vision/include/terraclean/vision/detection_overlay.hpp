#pragma once
/// Draws what the detector found onto the camera frame it found it in: the
/// territory's outline, each object's circle and id, and the robot's pose
/// (green when seen in this frame, orange when stale, red when lost).

#include <opencv2/core.hpp>

#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::vision {

/// Draws `detections` onto `frame` (CV_8UC3) in raw pixels through `calibration`.
void draw_detections(cv::Mat& frame, const Detections& detections, const Calibration& calibration);

}  // namespace terraclean::vision
