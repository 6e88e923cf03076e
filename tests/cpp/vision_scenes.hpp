#pragma once
/// Scenes and error measures for the detector and tracker tests: the
/// Kegelring cameras, a frame drawn with plain OpenCV primitives (independent
/// of CameraRenderer), and detection errors against the ground truth.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/detector.hpp"

namespace terraclean::testing {

using geometry::Vec2;

inline double degrees(double d) { return d * std::numbers::pi / 180.0; }

/// The Kegelring example, from its file.
inline scenario::Scenario kegelring() {
  return scenario::load_scenario(std::string(TERRACLEAN_EXAMPLES_DIR) + "/kegelring.json");
}

/// The detector's settings for a scene's robot and line.
inline vision::DetectorConfig config_for(const scenario::Scenario& scene) {
  vision::DetectorConfig config;
  config.marker_size = scene.robot.marker_size;
  config.robot_footprint = scene.robot.footprint;
  config.line_width = scene.line_width;
  return config;
}

/// The camera of the accuracy bounds: 2 m away, 1.2 m across the image height.
inline vision::PinholeCamera straight_camera() { return vision::PinholeCamera::overhead(vision::OverheadView{}); }

/// The same, tilted 20 degrees, with barrel distortion.
inline vision::PinholeCamera tilted_camera() {
  vision::OverheadView view;
  view.tilt = degrees(20.0);
  view.distortion.k1 = -0.08;
  view.distortion.k2 = 0.02;
  return vision::PinholeCamera::overhead(view);
}

inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

inline double largest(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

/// Errors of the detected objects against the scenario's [m].
struct ObjectErrors {
  std::vector<double> center;
  std::vector<double> radius;
  int missed = 0;  ///< True objects with no detection within 3 cm.
  int extra = 0;   ///< Detections matching no true object.
};

inline ObjectErrors object_errors(const std::vector<scenario::Object>& truth,
                                  const std::vector<vision::ObjectBlob>& found) {
  ObjectErrors errors;
  std::vector<bool> used(found.size(), false);
  for (const scenario::Object& object : truth) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (used[i]) continue;
      if (!best || (found[i].position - object.position).norm() < (found[*best].position - object.position).norm()) {
        best = i;
      }
    }
    if (!best || (found[*best].position - object.position).norm() > 0.03) {
      ++errors.missed;
      continue;
    }
    used[*best] = true;
    errors.center.push_back((found[*best].position - object.position).norm());
    errors.radius.push_back(std::abs(found[*best].radius - object.radius));
  }
  errors.extra = static_cast<int>(std::count(used.begin(), used.end(), false));
  return errors;
}

/// The smallest angle between two headings [rad].
inline double heading_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

/// Corners of the robot's marker on the floor in OpenCV's order: corner 0 to
/// corner 1 along the heading, clockwise seen from above [m].
inline std::array<Vec2, 4> marker_corners(const scenario::Pose& pose, double size) {
  const Vec2 ahead = 0.5 * size * geometry::unit_vector(pose.heading);
  const Vec2 left = 0.5 * size * geometry::unit_vector(pose.heading + 0.5 * std::numbers::pi);
  return {pose.position - ahead + left, pose.position + ahead + left, pose.position + ahead - left,
          pose.position - ahead - left};
}

/// A frame drawn with OpenCV primitives through an undistorted camera: a
/// uniform floor, the line ring, discs for every object (in saturated
/// colours), the robot's grey body, white plate and warped ArUco marker,
/// the marker `marker_height` [m] above the floor (the rest on it).
inline cv::Mat draw_scene(const scenario::Scenario& scene, const vision::PinholeCamera& camera,
                          double marker_height = 0.0) {
  const vision::ImageSize size = camera.image();
  cv::Mat frame(size.height, size.width, CV_8UC3, cv::Scalar(200, 200, 200));
  constexpr int kShift = 4;  // Sub-pixel bits of cv::fillPoly.
  const auto pixel = [&](const Vec2& floor) {
    const Vec2 p = *camera.project(floor);
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  const auto fill = [&](const std::vector<Vec2>& outline, const cv::Scalar& colour) {
    std::vector<cv::Point> points;
    for (const Vec2& p : outline) points.push_back(pixel(p));
    cv::fillPoly(frame, std::vector<std::vector<cv::Point>>{points}, colour, cv::LINE_AA, kShift);
  };
  const auto circle = [](const Vec2& center, double radius) {
    std::vector<Vec2> outline;
    for (int i = 0; i < 360; ++i) outline.push_back(center + radius * geometry::unit_vector(degrees(i)));
    return outline;
  };
  const auto rectangle = [](const scenario::Pose& pose, double length, double width) {
    const Vec2 ahead = 0.5 * length * geometry::unit_vector(pose.heading);
    const Vec2 left = 0.5 * width * geometry::unit_vector(pose.heading + 0.5 * std::numbers::pi);
    return std::vector<Vec2>{pose.position + ahead + left, pose.position - ahead + left, pose.position - ahead - left,
                             pose.position + ahead - left};
  };
  const geometry::ConvexRegion& territory = scene.territory;
  fill(circle(territory.center(), territory.radius() + scene.line_width), cv::Scalar(25, 25, 25));
  fill(circle(territory.center(), territory.radius()), cv::Scalar(200, 200, 200));
  const std::array<cv::Scalar, 4> palette{cv::Scalar(35, 35, 215), cv::Scalar(45, 185, 30), cv::Scalar(215, 100, 25),
                                          cv::Scalar(185, 35, 150)};
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    fill(circle(scene.objects[i].position, scene.objects[i].radius), palette[i % palette.size()]);
  }
  const scenario::Robot& robot = scene.robot;
  fill(rectangle(robot.pose, robot.footprint.length, robot.footprint.width), cv::Scalar(140, 140, 140));
  fill(rectangle(robot.pose, 1.4 * robot.marker_size, 1.4 * robot.marker_size), cv::Scalar(240, 240, 240));

  constexpr int kMarkerPixels = 48;
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), 0, kMarkerPixels, marker, 1);
  cv::Mat marker_bgr;
  cv::cvtColor(marker, marker_bgr, cv::COLOR_GRAY2BGR);
  const std::array<Vec2, 4> corners = marker_corners(robot.pose, robot.marker_size);
  const float edge = static_cast<float>(kMarkerPixels) - 0.5F;
  const std::vector<cv::Point2f> source{{-0.5F, -0.5F}, {edge, -0.5F}, {edge, edge}, {-0.5F, edge}};
  std::vector<cv::Point2f> target;
  for (const Vec2& c : corners) {
    const Vec2 p = *camera.project_point(Eigen::Vector3d(c.x(), c.y(), marker_height));
    target.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  cv::warpPerspective(marker_bgr, frame, cv::getPerspectiveTransform(source, target), frame.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
  return frame;
}

}  // namespace terraclean::testing
