// The detector: territory, objects and robot marker in one frame, in floor
// coordinates through the calibration (docs/architecture.md, "The robot
// marker", and docs/formats.md, "Detections").
//
// Per frame it reads the pixels once, inside the territory's bounding box
// grown by the line and a margin, marking the chromatic pixels against a
// threshold map derived from the floor's brightness; the blobs' contours, not
// the image, are undistorted and mapped onto the floor. The marker is sought
// in a small window around its last position before the whole frame.

#include "terraclean/vision/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "floor_contour.hpp"
#include "frame_pixels.hpp"
#include "territory_outline.hpp"

namespace terraclean::vision {
namespace {

using Clock = std::chrono::steady_clock;

/// Larger blobs than this many cans are not split (not cans, or a pile).
constexpr int kMostCansInABlob = 12;
/// Rounds of k-means when a blob is split into cans.
constexpr int kClusterRounds = 8;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The median of a CV_8U image [grey levels].
double median_level(const cv::Mat& image) {
  std::array<int, 256> histogram{};
  for (int row = 0; row < image.rows; ++row) {
    const uchar* p = image.ptr<uchar>(row);
    for (int col = 0; col < image.cols; ++col) ++histogram[p[col]];
  }
  const long half = static_cast<long>(image.total()) / 2;
  long seen = 0;
  for (int level = 0; level < 256; ++level) {
    seen += histogram[static_cast<std::size_t>(level)];
    if (seen > half) return level;
  }
  return 255.0;
}

/// Points around the territory grown by `margin` [m], dense enough that
/// their image bounding box is the region's even through lens distortion.
std::vector<Vec2> grown_outline(const geometry::ConvexRegion& territory, double margin) {
  std::vector<Vec2> outline;
  if (territory.is_circle()) {
    for (int i = 0; i < 96; ++i) {
      outline.push_back(territory.center() + (territory.radius() + margin) * geometry::unit_vector(i * std::numbers::pi / 48.0));
    }
    return outline;
  }
  const std::vector<Vec2>& vertices = territory.vertices();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % vertices.size()];
    const Vec2 normal = Vec2(b.y() - a.y(), a.x() - b.x()).normalized();  // Outward, counter-clockwise vertices.
    for (int k = 0; k <= 16; ++k) outline.push_back(a + (b - a) * (k / 16.0) + margin * normal);
    for (int k = 0; k < 8; ++k) outline.push_back(b + margin * geometry::unit_vector(k * std::numbers::pi / 4.0));
  }
  return outline;
}

/// Corners of the robot's footprint at `pose`, grown by `margin` (shrunk if negative) [m].
std::array<Vec2, 4> footprint_corners(const scenario::Pose& pose, const scenario::Footprint& footprint, double margin) {
  const Vec2 ahead = geometry::unit_vector(pose.heading) * (0.5 * footprint.length + margin);
  const Vec2 left = geometry::unit_vector(pose.heading + 0.5 * std::numbers::pi) * (0.5 * footprint.width + margin);
  return {pose.position + ahead + left, pose.position - ahead + left, pose.position - ahead - left,
          pose.position + ahead - left};
}

bool in_footprint(const scenario::Pose& pose, const scenario::Footprint& footprint, double margin, const Vec2& p) {
  const Vec2 d = p - pose.position;
  const Vec2 ahead = geometry::unit_vector(pose.heading);
  const Vec2 left(-ahead.y(), ahead.x());
  return std::abs(d.dot(ahead)) <= 0.5 * footprint.length + margin &&
         std::abs(d.dot(left)) <= 0.5 * footprint.width + margin;
}

/// The pose of a marker `height` [m] above the floor from its four raw-pixel
/// corners in OpenCV's order: centre where the floor-mapped diagonals cross, heading along the mean of
/// the edges corner 0 -> 1 and corner 3 -> 2.
scenario::Pose marker_pose(const Calibration& calibration, const std::array<Vec2, 4>& corners, double height) {
  std::array<Vec2, 4> floor;
  for (std::size_t i = 0; i < 4; ++i) floor[i] = calibration.to_floor_at_height(corners[i], height);
  const Vec2 diagonal_a = floor[2] - floor[0];
  const Vec2 diagonal_b = floor[3] - floor[1];
  const double denominator = geometry::cross(diagonal_a, diagonal_b);
  Vec2 center = 0.25 * (floor[0] + floor[1] + floor[2] + floor[3]);
  if (std::abs(denominator) > 1e-12) {
    center = floor[0] + diagonal_a * (geometry::cross(floor[1] - floor[0], diagonal_b) / denominator);
  }
  const Vec2 direction = (floor[1] - floor[0]).normalized() + (floor[2] - floor[3]).normalized();
  return {center, std::atan2(direction.y(), direction.x())};
}

}  // namespace

struct Detector::Workspace {
  cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = [] {
    cv::Ptr<cv::aruco::DetectorParameters> p = cv::aruco::DetectorParameters::create();
    p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    // Read each cell's bits from its middle 30 %: robust to blur and noise
    // at 6 px per cell (the default 13 % margin fails from twice moderate noise).
    p->perspectiveRemoveIgnoredMarginPerCell = 0.35;
    return p;
  }();
  cv::Rect search;             ///< Where objects are sought [px].
  cv::Mat chroma_threshold;    ///< Per pixel of `search` [grey levels].
  double largest_pixel = 0.0;  ///< Largest floor size of one pixel in `search` [m].
  cv::Mat gray;
  cv::Mat small;
  cv::Mat mask;
  cv::Mat blob;  ///< One blob filled, when split into cans.
  std::vector<std::vector<cv::Point>> contours;
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
};

Detector::Detector(Calibration calibration, DetectorConfig config)
    : calibration_(std::move(calibration)), config_(config), workspace_(std::make_unique<Workspace>()) {
  if (!(config_.marker_height >= 0.0) || (config_.marker_height > 0.0 && !calibration_.camera_position())) {
    throw CalibrationError("a marker " + std::to_string(config_.marker_height) +
                           " m above the floor needs a calibration with a camera_matrix (and a height >= 0)");
  }
}
Detector::~Detector() = default;
Detector::Detector(Detector&&) noexcept = default;
Detector& Detector::operator=(Detector&&) noexcept = default;

void Detector::refind_territory() { territory_.reset(); }

FrameDetections Detector::detect(const cv::Mat& frame) {
  CV_Assert(frame.type() == CV_8UC3);
  CV_Assert(frame.cols == calibration_.image().width && frame.rows == calibration_.image().height);
  const Clock::time_point start = Clock::now();
  FrameDetections detections;
  if (!territory_) find_territory(frame);
  detections.territory = territory_;
  detections.times.territory = milliseconds_since(start);

  const Clock::time_point marker_start = Clock::now();
  if (const std::optional<std::array<Vec2, 4>> corners = find_marker(frame)) {
    detections.marker_corners = *corners;
    detections.robot = marker_pose(calibration_, *corners, config_.marker_height);
  }
  detections.times.marker = milliseconds_since(marker_start);

  const Clock::time_point objects_start = Clock::now();
  detections.objects = find_objects(frame, detections.robot);
  detections.times.objects = milliseconds_since(objects_start);
  detections.times.total = milliseconds_since(start);
  return detections;
}

void Detector::find_territory(const cv::Mat& frame) {
  Workspace& w = *workspace_;
  // A 5 x 5 mean keeps the edges where they are but divides pixel noise by
  // five, which would otherwise make the grey floor look chromatic. Runs once,
  // not per frame.
  cv::Mat smooth;
  cv::blur(frame, smooth, cv::Size(5, 5));
  FramePlanes planes;
  pixels::value_and_chroma(smooth, planes.value, planes.chroma);
  planes.brightness = pixels::floor_brightness(planes.value, planes.chroma);
  territory_ = vision::find_territory(planes, calibration_, config_.circle_tolerance);

  const cv::Rect image(0, 0, frame.cols, frame.rows);
  w.search = image;
  if (territory_) {
    std::vector<cv::Point2f> outline;
    for (const Vec2& p : grown_outline(*territory_, config_.line_width + config_.outside_margin)) {
      const Vec2 pixel = calibration_.to_image(p);
      outline.emplace_back(static_cast<float>(pixel.x()), static_cast<float>(pixel.y()));
    }
    const cv::Rect box = cv::boundingRect(outline);
    w.search = cv::Rect(box.x - 4, box.y - 4, box.width + 8, box.height + 8) & image;
  }
  // Object colour stands out against the floor's brightness, and against
  // the sensor's own chroma noise: three times the median raw chroma, which
  // the grey floor and line dominate.
  cv::Mat raw_value;
  cv::Mat raw_chroma;
  pixels::value_and_chroma(frame(w.search), raw_value, raw_chroma);
  const double noise_floor = 3.0 * median_level(raw_chroma);
  cv::Mat threshold;
  planes.brightness(w.search).convertTo(threshold, CV_32F, config_.object_chroma);
  threshold = cv::max(threshold, noise_floor);
  threshold.convertTo(w.chroma_threshold, CV_8U);
  w.largest_pixel = 0.0;
  for (const cv::Point& corner : {w.search.tl(), w.search.br(), cv::Point(w.search.x, w.search.br().y),
                                  cv::Point(w.search.br().x, w.search.y)}) {
    w.largest_pixel = std::max(w.largest_pixel, calibration_.metres_per_pixel(calibration_.to_floor(
                                                    Vec2(corner.x, corner.y))));
  }
}

std::optional<std::array<Vec2, 4>> Detector::find_marker(const cv::Mat& frame) {
  Workspace& w = *workspace_;
  const cv::Rect image(0, 0, frame.cols, frame.rows);
  // Detects in `area` of `source` (scaled by `scale`) and returns the robot's
  // marker corners in full-frame pixels.
  const auto detect_in = [&](const cv::Mat& source, const cv::Rect& area, double scale) {
    std::optional<std::array<Vec2, 4>> found;
    w.marker_corners.clear();
    w.marker_ids.clear();
    cv::aruco::detectMarkers(source(area), w.dictionary, w.marker_corners, w.marker_ids, w.parameters);
    for (std::size_t i = 0; i < w.marker_ids.size(); ++i) {
      if (w.marker_ids[i] != config_.robot_marker_id || w.marker_corners[i].size() != 4) continue;
      std::array<Vec2, 4> corners;
      for (std::size_t k = 0; k < 4; ++k) {
        const cv::Point2f& c = w.marker_corners[i][k];
        // Pixel centres: (0, 0) is the centre of the top-left pixel at every scale.
        corners[k] = Vec2((double{c.x} + area.x + 0.5) / scale - 0.5, (double{c.y} + area.y + 0.5) / scale - 0.5);
      }
      found = corners;
      break;
    }
    return found;
  };
  const auto window_around = [&](const Vec2& center) {
    const double pixels = std::max(marker_pixels_, 8.0);
    const double reach = 0.75 * pixels + config_.marker_search_radius / config_.marker_size * pixels;
    const int half = static_cast<int>(std::ceil(reach));
    return cv::Rect(static_cast<int>(std::lround(center.x())) - half, static_cast<int>(std::lround(center.y())) - half,
                    2 * half + 1, 2 * half + 1) &
           image;
  };
  const auto in_window = [&](const Vec2& center) -> std::optional<std::array<Vec2, 4>> {
    const cv::Rect window = window_around(center);
    if (window.width < 16 || window.height < 16) return std::nullopt;
    cv::cvtColor(frame(window), w.gray, cv::COLOR_BGR2GRAY);
    std::optional<std::array<Vec2, 4>> found = detect_in(w.gray, cv::Rect(0, 0, window.width, window.height), 1.0);
    if (found) {
      for (Vec2& corner : *found) corner += Vec2(window.x, window.y);
    }
    return found;
  };

  std::optional<std::array<Vec2, 4>> corners;
  if (last_marker_pixel_) corners = in_window(*last_marker_pixel_);
  if (!corners) {
    cv::cvtColor(frame, w.gray, cv::COLOR_BGR2GRAY);
    const double scale = std::clamp(config_.full_frame_scale, 0.1, 1.0);
    if (scale < 1.0) {
      cv::resize(w.gray, w.small, cv::Size(), scale, scale, cv::INTER_AREA);
      corners = detect_in(w.small, cv::Rect(0, 0, w.small.cols, w.small.rows), scale);
      if (corners) {
        // Measure the corners again at full resolution.
        Vec2 center = 0.25 * ((*corners)[0] + (*corners)[1] + (*corners)[2] + (*corners)[3]);
        marker_pixels_ = 0.25 * (((*corners)[1] - (*corners)[0]).norm() + ((*corners)[2] - (*corners)[1]).norm() +
                                 ((*corners)[3] - (*corners)[2]).norm() + ((*corners)[0] - (*corners)[3]).norm());
        if (std::optional<std::array<Vec2, 4>> sharp = in_window(center)) corners = sharp;
      }
    } else {
      corners = detect_in(w.gray, image, 1.0);
    }
  }
  if (corners) {
    const std::array<Vec2, 4>& c = *corners;
    last_marker_pixel_ = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    marker_pixels_ = 0.25 * ((c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[3] - c[2]).norm() + (c[0] - c[3]).norm());
  }
  return corners;
}

std::vector<ObjectBlob> Detector::find_objects(const cv::Mat& frame, const std::optional<scenario::Pose>& robot) {
  Workspace& w = *workspace_;
  pixels::chroma_mask(frame(w.search), w.chroma_threshold, w.mask);
  if (robot) {
    // The robot's own colours (lights, wires) are no objects; objects pushed
    // against its body keep the pixels along its edge.
    std::vector<cv::Point> body;
    for (const Vec2& corner : footprint_corners(*robot, config_.robot_footprint, -config_.robot_margin)) {
      const Vec2 pixel = calibration_.to_image(corner);
      body.emplace_back(static_cast<int>(std::lround(pixel.x())) - w.search.x,
                        static_cast<int>(std::lround(pixel.y())) - w.search.y);
    }
    cv::fillConvexPoly(w.mask, body, cv::Scalar(0));
  }
  w.contours.clear();
  cv::findContours(w.mask, w.contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);

  const double smallest_area = 0.5 * std::numbers::pi * std::pow(config_.min_object_radius / w.largest_pixel, 2.0);
  std::vector<ObjectBlob> objects;
  for (const std::vector<cv::Point>& pixels : w.contours) {
    if (pixels.size() < 6 || std::abs(cv::contourArea(pixels)) < smallest_area) continue;
    const std::vector<Vec2> outline = contour::to_floor(calibration_, pixels, w.search.tl(), contour::kEdgeOffset);
    const double area = std::abs(contour::area(outline));
    ObjectBlob blob;
    blob.position = contour::centroid(outline);
    // Round blobs: the radius of the disc of equal area, which averages the
    // edge noise; others: the enclosing circle, as for a box's corners.
    const double round_radius = std::sqrt(area / std::numbers::pi);
    const double enclosing = contour::enclosing_radius(outline);
    blob.radius = enclosing <= 1.1 * round_radius ? round_radius : enclosing;
    std::vector<ObjectBlob> found{blob};
    if (config_.can_radius > 0.0) {
      // Cans that touch make one blob: as many cans as its area holds.
      const double cans = area / (std::numbers::pi * config_.can_radius * config_.can_radius);
      const int count = static_cast<int>(std::lround(cans));
      if (cans >= 1.5 && count <= kMostCansInABlob) {
        found = split_cans(pixels, count);
      }
    }
    for (ObjectBlob& one : found) {
      if (one.radius < config_.min_object_radius || one.radius > config_.max_object_radius) continue;
      if (robot && in_footprint(*robot, config_.robot_footprint, config_.robot_margin, one.position)) continue;
      if (territory_) {
        const double distance = territory_->signed_distance(one.position);
        if (distance > config_.line_width + config_.outside_margin) continue;
        one.inside = distance < one.radius;
      }
      objects.push_back(one);
    }
  }
  return objects;
}

std::vector<ObjectBlob> Detector::split_cans(const std::vector<cv::Point>& pixels, int count) {
  Workspace& w = *workspace_;
  // The blob's pixels, filled from its contour, on the floor.
  const cv::Rect box = cv::boundingRect(pixels);
  w.blob.create(box.height, box.width, CV_8U);
  w.blob.setTo(0);
  const std::vector<std::vector<cv::Point>> outline{pixels};
  cv::drawContours(w.blob, outline, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                   -box.tl());
  std::vector<Vec2> points;
  for (int y = 0; y < box.height; ++y) {
    const std::uint8_t* row = w.blob.ptr<std::uint8_t>(y);
    for (int x = 0; x < box.width; ++x) {
      if (row[x] != 0) {
        points.push_back(calibration_.to_floor(
            Vec2(x + box.x + w.search.x, y + box.y + w.search.y)));
      }
    }
  }
  // k-means from the points farthest apart (deterministic), a few rounds:
  // for cans that touch, each cluster is one can, its mean the can's centre.
  std::vector<Vec2> centres{points.front()};
  while (static_cast<int>(centres.size()) < count) {
    std::size_t farthest = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& c : centres) nearest = std::min(nearest, (points[i] - c).squaredNorm());
      if (nearest > best) {
        best = nearest;
        farthest = i;
      }
    }
    centres.push_back(points[farthest]);
  }
  std::vector<Vec2> sums(centres.size());
  std::vector<std::size_t> sizes(centres.size());
  for (int round = 0; round < kClusterRounds; ++round) {
    std::fill(sums.begin(), sums.end(), Vec2(0.0, 0.0));
    std::fill(sizes.begin(), sizes.end(), 0);
    for (const Vec2& p : points) {
      std::size_t nearest = 0;
      for (std::size_t c = 1; c < centres.size(); ++c) {
        if ((p - centres[c]).squaredNorm() < (p - centres[nearest]).squaredNorm()) nearest = c;
      }
      sums[nearest] += p;
      ++sizes[nearest];
    }
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (sizes[c] > 0) centres[c] = sums[c] / static_cast<double>(sizes[c]);
    }
  }
  std::vector<ObjectBlob> cans;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (sizes[c] == 0) continue;
    ObjectBlob can;
    can.position = centres[c];
    can.radius = config_.can_radius;
    cans.push_back(can);
  }
  return cans;
}

}  // namespace terraclean::vision
