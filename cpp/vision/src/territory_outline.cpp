// The territory outline from one frame (see territory_outline.hpp).

#include "territory_outline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "floor_contour.hpp"
#include "terraclean/geometry/polygon.hpp"

namespace terraclean::vision {
namespace {

using geometry::Vec2;

// Floor pixels: at least this bright relative to the local floor brightness,
// and less chromatic. The robot's grey body (~0.7 of the floor) falls below.
constexpr double kFloorBrightness = 0.8;
constexpr double kFloorChroma = 0.2;
// Pixels below this relative brightness are line when estimating its level.
constexpr double kDarkBrightness = 0.45;
// An edge point lies this close to the hull [px on the floor].
constexpr double kEdgeBand = 2.0;

/// The floor pixels of `planes` (255), others 0.
cv::Mat floor_mask(const FramePlanes& planes) {
  cv::Mat mask(planes.value.size(), CV_8U);
  for (int row = 0; row < mask.rows; ++row) {
    const uchar* value = planes.value.ptr<uchar>(row);
    const uchar* chroma = planes.chroma.ptr<uchar>(row);
    const float* brightness = planes.brightness.ptr<float>(row);
    uchar* out = mask.ptr<uchar>(row);
    for (int col = 0; col < mask.cols; ++col) {
      out[col] = value[col] > kFloorBrightness * brightness[col] && chroma[col] < kFloorChroma * brightness[col]
                     ? 255
                     : 0;
    }
  }
  return mask;
}

/// The relative brightness half-way between floor (1) and the line, the
/// median relative brightness of the dark pixels in `roi`.
double mid_level(const FramePlanes& planes, const cv::Rect& roi) {
  std::vector<float> dark;
  for (int row = roi.y; row < roi.y + roi.height; ++row) {
    const uchar* value = planes.value.ptr<uchar>(row);
    const float* brightness = planes.brightness.ptr<float>(row);
    for (int col = roi.x; col < roi.x + roi.width; ++col) {
      const float ratio = value[col] / brightness[col];
      if (ratio < kDarkBrightness) dark.push_back(ratio);
    }
  }
  double line = 0.12;
  if (!dark.empty()) {
    std::nth_element(dark.begin(), dark.begin() + static_cast<long>(dark.size() / 2), dark.end());
    line = dark[dark.size() / 2];
  }
  return 0.5 * (1.0 + line);
}

/// The simplified hull with each side refitted to the edge points along its
/// middle, and the corners where neighbouring sides meet.
std::vector<Vec2> fitted_polygon(const std::vector<Vec2>& hull, const std::vector<Vec2>& edge_points, double pixel) {
  const Vec2 origin = contour::centroid(hull);
  std::vector<cv::Point2f> hull_points;
  for (const Vec2& p : hull) {
    hull_points.emplace_back(static_cast<float>(p.x() - origin.x()), static_cast<float>(p.y() - origin.y()));
  }
  double extent = 0.0;
  for (const Vec2& p : hull) extent = std::max(extent, (p - origin).norm());
  std::vector<cv::Point2f> corners;
  cv::approxPolyDP(hull_points, corners, std::max(4.0 * pixel, 0.01 * extent), true);
  std::vector<Vec2> simple;
  for (const cv::Point2f& c : corners) simple.push_back(origin + Vec2(c.x, c.y));
  const std::size_t n = simple.size();
  if (n < 3) return simple;

  // Each side's line through the middle of its edge points (principal axis).
  struct Line {
    Vec2 point;
    Vec2 direction;
  };
  std::vector<std::vector<Vec2>> members(n);
  for (const Vec2& p : edge_points) {
    std::size_t nearest = 0;
    double nearest_distance = 1e300;
    double along = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 edge = simple[(i + 1) % n] - simple[i];
      const double t = std::clamp((p - simple[i]).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
      const double distance = (simple[i] + t * edge - p).norm();
      if (distance < nearest_distance) {
        nearest_distance = distance;
        nearest = i;
        along = t;
      }
    }
    const double length = (simple[(nearest + 1) % n] - simple[nearest]).norm();
    const double margin = std::min(0.25, std::max(0.1, 5.0 * pixel / length));
    if (along > margin && along < 1.0 - margin) members[nearest].push_back(p);
  }
  std::vector<Line> lines(n);
  for (std::size_t i = 0; i < n; ++i) {
    lines[i] = {simple[i], (simple[(i + 1) % n] - simple[i]).normalized()};
    if (members[i].size() < 5) continue;
    Vec2 mean(0.0, 0.0);
    for (const Vec2& p : members[i]) mean += p;
    mean /= static_cast<double>(members[i].size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const Vec2& p : members[i]) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    Vec2 direction = solver.eigenvectors().col(1);
    if (direction.dot(lines[i].direction) < 0.0) direction = -direction;
    lines[i] = {mean, direction};
  }
  std::vector<Vec2> fitted(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Line& before = lines[(i + n - 1) % n];
    const Line& after = lines[i];
    const double denominator = geometry::cross(before.direction, after.direction);
    fitted[i] = simple[i];
    if (std::abs(denominator) < 1e-6) continue;
    const double s = geometry::cross(after.point - before.point, after.direction) / denominator;
    const Vec2 corner = before.point + s * before.direction;
    if ((corner - simple[i]).norm() < 10.0 * pixel) fitted[i] = corner;
  }
  if (geometry::check_convex_polygon(fitted) != geometry::PolygonDefect::none) return simple;
  return fitted;
}

}  // namespace

std::optional<geometry::ConvexRegion> find_territory(const FramePlanes& planes, const Calibration& calibration,
                                                     double circle_tolerance) {
  const cv::Mat floor = floor_mask(planes);
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(floor, labels, stats, centroids, 4, CV_32S);
  int best = -1;
  int best_area = floor.rows * floor.cols / 200;
  for (int label = 1; label < count; ++label) {
    const int left = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int top = stats.at<int>(label, cv::CC_STAT_TOP);
    const int width = stats.at<int>(label, cv::CC_STAT_WIDTH);
    const int height = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    const bool touches_border = left == 0 || top == 0 || left + width == floor.cols || top + height == floor.rows;
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (!touches_border && area > best_area) {
      best = label;
      best_area = area;
    }
  }
  if (best < 0) return std::nullopt;

  const cv::Rect image(0, 0, floor.cols, floor.rows);
  const cv::Rect component(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                           stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  const int pad = 4 + std::max(component.width, component.height) / 10;
  const cv::Rect roi = cv::Rect(component.x - pad, component.y - pad, component.width + 2 * pad,
                                component.height + 2 * pad) & image;

  // Grow the territory's floor into the pixels brighter than the mid level,
  // so that its edge lies where the line's edge does.
  const double mid = mid_level(planes, roi);
  cv::Mat region = labels(roi) == best;
  cv::Mat not_dark(roi.size(), CV_8U);
  for (int row = 0; row < roi.height; ++row) {
    const uchar* value = planes.value.ptr<uchar>(roi.y + row) + roi.x;
    const float* brightness = planes.brightness.ptr<float>(roi.y + row) + roi.x;
    uchar* out = not_dark.ptr<uchar>(row);
    for (int col = 0; col < roi.width; ++col) out[col] = value[col] > mid * brightness[col] ? 255 : 0;
  }
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  for (int step = 0; step < 2; ++step) {
    cv::Mat grown;
    cv::dilate(region, grown, square);
    region = region | (grown & not_dark);
  }
  cv::morphologyEx(region, region, cv::MORPH_OPEN, square);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return std::nullopt;
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return std::abs(cv::contourArea(a)) < std::abs(cv::contourArea(b));
  });
  const std::vector<Vec2> points = contour::to_floor(calibration, *largest, roi.tl(), contour::kEdgeOffset);
  const std::vector<Vec2> hull = contour::convex_hull(points);
  if (hull.size() < 3) return std::nullopt;

  const double pixel = calibration.metres_per_pixel(contour::centroid(hull));
  std::vector<Vec2> edge_points;
  for (const Vec2& p : points) {
    if (contour::distance_to_boundary(hull, p) <= kEdgeBand * pixel) edge_points.push_back(p);
  }
  const contour::CircleFit circle = contour::fit_circle(edge_points);
  if (circle.radius > 0.0 && circle.max_residual <= circle_tolerance) {
    return geometry::ConvexRegion::circle(circle.center, circle.radius);
  }
  try {
    return geometry::ConvexRegion::polygon(fitted_polygon(hull, edge_points, pixel));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

}  // namespace terraclean::vision
