#include "terraclean/vision/detection_overlay.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace terraclean::vision {

namespace {

const cv::Scalar kOutline(255, 200, 0);     // cyan-blue
const cv::Scalar kInside(0, 220, 255);      // yellow
const cv::Scalar kOutside(160, 160, 160);   // grey
const cv::Scalar kSeen(0, 200, 0);          // green
const cv::Scalar kStale(0, 140, 255);       // orange
const cv::Scalar kLost(0, 0, 230);          // red

cv::Point to_point(const Vec2& pixel) {
  return {static_cast<int>(std::lround(pixel.x())), static_cast<int>(std::lround(pixel.y()))};
}

/// The floor circle as a closed polyline of raw pixels.
std::vector<cv::Point> circle_pixels(const Calibration& calibration, const Vec2& center, double radius, int steps) {
  std::vector<cv::Point> points;
  for (int i = 0; i < steps; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / steps;
    points.push_back(to_point(calibration.to_image(center + radius * geometry::unit_vector(angle))));
  }
  return points;
}

/// A floor segment as a polyline of raw pixels, bent as the lens bends it.
std::vector<cv::Point> segment_pixels(const Calibration& calibration, const Vec2& a, const Vec2& b) {
  std::vector<cv::Point> points;
  constexpr int kSteps = 16;
  for (int i = 0; i <= kSteps; ++i) {
    points.push_back(to_point(calibration.to_image(a + (b - a) * (static_cast<double>(i) / kSteps))));
  }
  return points;
}

}  // namespace

void draw_detections(cv::Mat& frame, const Detections& detections, const Calibration& calibration) {
  const int thickness = std::max(1, frame.rows / 360);
  if (detections.territory) {
    const geometry::ConvexRegion& territory = *detections.territory;
    if (territory.is_circle()) {
      cv::polylines(frame, circle_pixels(calibration, territory.center(), territory.radius(), 96), true, kOutline,
                    thickness, cv::LINE_AA);
    } else {
      const auto& vertices = territory.vertices();
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        cv::polylines(frame, segment_pixels(calibration, vertices[i], vertices[(i + 1) % vertices.size()]), false,
                      kOutline, thickness, cv::LINE_AA);
      }
    }
  }
  for (const TrackedObject& object : detections.objects) {
    const cv::Scalar colour = object.inside ? kInside : kOutside;
    cv::polylines(frame, circle_pixels(calibration, object.position, object.radius, 32), true, colour, thickness,
                  object.hidden ? cv::LINE_4 : cv::LINE_AA);
    const Vec2 label = calibration.to_image(object.position + Vec2{object.radius, object.radius});
    cv::putText(frame, object.id + (object.hidden ? "?" : ""), to_point(label), cv::FONT_HERSHEY_SIMPLEX,
                0.45 * thickness, colour, thickness, cv::LINE_AA);
  }
  if (detections.robot) {
    const TrackedRobot& robot = *detections.robot;
    const cv::Scalar colour = detections.robot_lost ? kLost : robot.stale ? kStale : kSeen;
    const Vec2 centre = robot.pose.position;
    const Vec2 nose = centre + 0.08 * geometry::unit_vector(robot.pose.heading);
    cv::circle(frame, to_point(calibration.to_image(centre)), 3 * thickness, colour, cv::FILLED, cv::LINE_AA);
    cv::arrowedLine(frame, to_point(calibration.to_image(centre)), to_point(calibration.to_image(nose)), colour,
                    thickness + 1, cv::LINE_AA, 0, 0.25);
  }
}

}  // namespace terraclean::vision
