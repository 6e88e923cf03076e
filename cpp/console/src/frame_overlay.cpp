// The push under way drawn over the camera frame.

#include "terraclean/console/frame_overlay.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "terraclean/vision/detection_overlay.hpp"

namespace terraclean::console {

namespace {

const cv::Scalar kCorridor(255, 160, 0);   // BGR: blue
const cv::Scalar kPath(255, 0, 255);       // magenta
const cv::Scalar kStart(0, 220, 255);      // yellow
const cv::Scalar kTarget(0, 140, 255);     // orange

cv::Point pixel(const vision::Calibration& calibration, const geometry::Vec2& floor) {
  const geometry::Vec2 image = calibration.to_image(floor);
  return {static_cast<int>(std::lround(image.x())), static_cast<int>(std::lround(image.y()))};
}

/// A floor polyline through the image, finely sampled so that a lens's
/// distortion bends it as it bends the floor.
std::vector<cv::Point> projected(const vision::Calibration& calibration, const std::vector<geometry::Vec2>& points,
                                 bool closed) {
  std::vector<cv::Point> pixels;
  const std::size_t count = points.size();
  const std::size_t segments = closed ? count : (count == 0 ? 0 : count - 1);
  for (std::size_t i = 0; i < segments; ++i) {
    const geometry::Vec2& from = points[i];
    const geometry::Vec2& to = points[(i + 1) % count];
    constexpr int kSteps = 8;
    for (int step = 0; step < kSteps; ++step) {
      pixels.push_back(pixel(calibration, from + (to - from) * (static_cast<double>(step) / kSteps)));
    }
  }
  if (!closed && count > 0) pixels.push_back(pixel(calibration, points.back()));
  return pixels;
}

void circle_on_floor(cv::Mat& frame, const vision::Calibration& calibration, const geometry::Vec2& center,
                     double radius, const cv::Scalar& colour) {
  std::vector<geometry::Vec2> ring;
  constexpr int kSides = 32;
  for (int i = 0; i < kSides; ++i) {
    const double angle = 2.0 * M_PI * i / kSides;
    ring.push_back(center + radius * geometry::Vec2(std::cos(angle), std::sin(angle)));
  }
  const std::vector<cv::Point> pixels = projected(calibration, ring, true);
  cv::polylines(frame, std::vector<std::vector<cv::Point>>{pixels}, true, colour, 2, cv::LINE_AA);
}

}  // namespace

void draw_frame_overlay(cv::Mat& frame, const vision::Detections& detections, const std::optional<PushOverlay>& push,
                        const vision::Calibration& calibration) {
  vision::draw_detections(frame, detections, calibration);
  if (!push) {
    return;
  }
  const planning::Push& planned = push->push;
  const geometry::Vec2 along(std::cos(planned.direction), std::sin(planned.direction));
  const geometry::Vec2 across(-along.y(), along.x());
  const geometry::Vec2& center = push->object_center;
  const double half = planned.corridor_width / 2.0;
  const geometry::Vec2 end = center + planned.corridor_length * along;
  const std::vector<geometry::Vec2> corridor = {center + half * across, end + half * across, end - half * across,
                                                center - half * across};
  cv::polylines(frame, std::vector<std::vector<cv::Point>>{projected(calibration, corridor, true)}, true, kCorridor, 2,
                cv::LINE_AA);
  if (planned.path.size() >= 2) {
    cv::polylines(frame, std::vector<std::vector<cv::Point>>{projected(calibration, planned.path, false)}, false,
                  kPath, 2, cv::LINE_AA);
  }
  circle_on_floor(frame, calibration, planned.start, push->maneuver_radius, kStart);
  if (planned.kind == planning::PushKind::relocate) {
    circle_on_floor(frame, calibration, planned.object_final, 0.02, kTarget);
    cv::drawMarker(frame, pixel(calibration, planned.object_final), kTarget, cv::MARKER_CROSS, 14, 2);
  }
  cv::arrowedLine(frame, pixel(calibration, center), pixel(calibration, planned.object_final), kCorridor, 2,
                  cv::LINE_AA, 0, 0.05);
}

}  // namespace terraclean::console
