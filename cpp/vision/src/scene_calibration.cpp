#include "terraclean/vision/scene_calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <limits>
#include <string>

#include "frame_pixels.hpp"
#include "territory_outline.hpp"

namespace terraclean::vision {

namespace {

Calibration with_lens(const cv::Mat& frame, const Eigen::Matrix3d& image_to_floor, const std::optional<Lens>& lens) {
  const ImageSize size{frame.cols, frame.rows};
  if (!lens) {
    return Calibration(size, image_to_floor);
  }
  return Calibration(size, image_to_floor, lens->intrinsics, lens->distortion);
}

Eigen::Matrix3d homography(const std::vector<cv::Point2d>& pixels, const std::vector<cv::Point2d>& floor) {
  const cv::Mat h = cv::findHomography(pixels, floor, 0);
  if (h.empty()) {
    throw CalibrationError("the marker or corner positions give no homography (are they on one line?)");
  }
  Eigen::Matrix3d result;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result(r, c) = h.at<double>(r, c);
  }
  return result;
}

/// Centre of a marker in the image: where its diagonals cross, which
/// perspective maps to the true centre.
Vec2 diagonal_crossing(const std::vector<Vec2>& c) {
  const Vec2 d1 = c[2] - c[0];
  const Vec2 d2 = c[3] - c[1];
  const double denominator = geometry::cross(d1, d2);
  const double t = geometry::cross(c[1] - c[0], d2) / denominator;
  return c[0] + t * d1;
}

cv::Mat grey_of(const cv::Mat& frame) {
  if (frame.empty() || (frame.type() != CV_8UC3 && frame.type() != CV_8UC1)) {
    throw CalibrationError("the calibration image must be an 8-bit colour or grey image");
  }
  if (frame.channels() == 1) {
    return frame;
  }
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace

Calibration calibrate_from_markers(const cv::Mat& frame, const std::vector<MarkerPlacement>& markers,
                                   const std::optional<Lens>& lens) {
  if (markers.size() < 4) {
    throw CalibrationError("calibration needs at least 4 floor markers, got " + std::to_string(markers.size()));
  }
  std::map<int, Vec2> wanted;
  for (const MarkerPlacement& marker : markers) {
    if (!wanted.emplace(marker.id, marker.center).second) {
      throw CalibrationError("floor marker " + std::to_string(marker.id) + " is placed twice");
    }
  }
  const cv::Mat grey = grey_of(frame);
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionary, corners, ids, parameters);

  // Undistorts through `lens`, if any; raw pixels stay as they are without.
  const Calibration lens_only = with_lens(frame, Eigen::Matrix3d::Identity(), lens);
  std::map<int, Vec2> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::vector<Vec2> points;
    for (const cv::Point2f& corner : corners[i]) {
      points.push_back(lens_only.undistort({corner.x, corner.y}));
    }
    seen[ids[i]] = diagonal_crossing(points);
  }
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point2d> floor;
  for (const auto& [id, center] : wanted) {
    const auto found = seen.find(id);
    if (found == seen.end()) {
      std::string list;
      for (const auto& [other, unused] : seen) list += (list.empty() ? "" : ", ") + std::to_string(other);
      throw CalibrationError("floor marker " + std::to_string(id) + " is not seen in the image (seen: " +
                             (list.empty() ? "none" : list) + ")");
    }
    pixels.emplace_back(found->second.x(), found->second.y());
    floor.emplace_back(center.x(), center.y());
  }
  return with_lens(frame, homography(pixels, floor), lens);
}

namespace {

/// The territory's inner edge in undistorted pixels: the detector's search,
/// run through a calibration whose "floor" is the undistorted image itself.
std::optional<geometry::ConvexRegion> outline_in_pixels(const cv::Mat& frame, const std::optional<Lens>& lens,
                                                        double circle_tolerance) {
  if (frame.empty() || frame.type() != CV_8UC3) {
    throw CalibrationError("the calibration image must be an 8-bit colour image");
  }
  FramePlanes planes;
  pixels::value_and_chroma(frame, planes.value, planes.chroma);
  planes.brightness = pixels::floor_brightness(planes.value, planes.chroma);
  return find_territory(planes, with_lens(frame, Eigen::Matrix3d::Identity(), lens), circle_tolerance);
}

Vec2 apply(const Eigen::Matrix3d& h, const Vec2& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

}  // namespace

Calibration calibrate_from_territory(const cv::Mat& frame, const geometry::ConvexRegion& territory,
                                     const std::optional<Lens>& lens) {
  if (territory.is_circle()) {
    // Any circle fits: its centre and radius in pixels fix place and scale.
    const auto seen = outline_in_pixels(frame, lens, std::numeric_limits<double>::infinity());
    if (!seen || !seen->is_circle()) {
      throw CalibrationError("no territory outline (the inner edge of a dark boundary line) is seen in the image");
    }
    const double scale = territory.radius() / seen->radius();
    Eigen::Matrix3d h;
    h << scale, 0.0, territory.center().x() - scale * seen->center().x(),  //
        0.0, -scale, territory.center().y() + scale * seen->center().y(),  //
        0.0, 0.0, 1.0;
    return with_lens(frame, h, lens);
  }
  const auto seen = outline_in_pixels(frame, lens, 0.0);
  if (!seen || seen->is_circle()) {
    throw CalibrationError("no territory outline (the inner edge of a dark boundary line) is seen in the image");
  }
  const std::vector<Vec2>& floor = territory.vertices();
  // Counter-clockwise in (u, v) is clockwise on the floor, whose y points the
  // other way: reversed, the orders agree up to a shift.
  std::vector<Vec2> pixels(seen->vertices().rbegin(), seen->vertices().rend());
  if (pixels.size() != floor.size()) {
    throw CalibrationError("the territory has " + std::to_string(floor.size()) + " corners but " +
                           std::to_string(pixels.size()) + " are seen in the image");
  }
  const std::size_t n = floor.size();
  const Vec2 middle{0.5 * (frame.cols - 1), 0.5 * (frame.rows - 1)};
  Eigen::Matrix3d best;
  double best_alignment = -2.0;
  for (std::size_t shift = 0; shift < n; ++shift) {
    std::vector<cv::Point2d> from;
    std::vector<cv::Point2d> to;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = pixels[(i + shift) % n];
      from.emplace_back(p.x(), p.y());
      to.emplace_back(floor[i].x(), floor[i].y());
    }
    const Eigen::Matrix3d h = homography(from, to);
    // Of the n rotations, the one that keeps floor +x along the image's +u.
    const Vec2 step = apply(h, middle + Vec2{1.0, 0.0}) - apply(h, middle);
    const double alignment = step.x() / step.norm();
    if (alignment > best_alignment) {
      best_alignment = alignment;
      best = h;
    }
  }
  return with_lens(frame, best, lens);
}

}  // namespace terraclean::vision
