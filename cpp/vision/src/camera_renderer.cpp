// The synthetic overhead camera (camera_renderer.hpp).
//
// Construction: the floor point of every pixel (exact at every 8th pixel
// through the camera's lens model, bilinear in between where that is within
// 0.01 px, exact per pixel where it is not), then the static floor:
// texture, line and floor markers, times the brightness falloff, blurred by
// the lens. A frame: a copy of that floor, then each body evaluated in floor
// coordinates over its projected bounding box, then the sensor noise
// (camera_noise.cpp). With blur, the bodies are drawn on unblurred patches
// of the floor that are blurred and pasted back, which gives the same pixels
// as blurring the whole scene at a fraction of the cost.

#include "terraclean/vision/camera_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "brightness_falloff.hpp"
#include "floor_patterns.hpp"

namespace terraclean::vision {
namespace {

using namespace floor_patterns;
using Bgr = std::array<float, 3>;

// Colours, BGR grey levels at full brightness (the falloff multiplies them).
constexpr float kFloorGrey = 203.0f;     ///< Mean floor grey; texture adds +-kFloorTexture.
constexpr float kFloorTexture = 8.0f;
constexpr Bgr kFloorTint{-3.0f, 0.0f, 2.0f};  ///< Added to the floor grey: a faint warm cast.
constexpr float kLineGrey = 25.0f;       ///< The boundary line; texture adds +-kLineTexture.
constexpr float kLineTexture = 3.0f;
constexpr float kBeyondFloor = 60.0f;    ///< Pixels whose ray misses the floor.
constexpr float kRobotBodyGrey = 140.0f;
constexpr float kRobotSideGrey = 105.0f; ///< The robot's sides, seen when its top is above the floor.
constexpr float kPlateWhite = 240.0f;    ///< The robot's top plate and a floor marker's square.
constexpr float kMarkerBlack = 20.0f;
constexpr float kCanRimShade = 0.72f;    ///< Brightness at a can's rim relative to its centre.

/// Object colours by index (BGR): saturated, so that (max - min) >= 150 at
/// full brightness, far above the floor's, the line's and the robot's.
constexpr std::array<Bgr, 8> kObjectPalette{{
    {35.0f, 35.0f, 215.0f},    // red
    {20.0f, 125.0f, 240.0f},   // orange
    {45.0f, 185.0f, 30.0f},    // green
    {215.0f, 100.0f, 25.0f},   // blue
    {185.0f, 35.0f, 150.0f},   // purple
    {25.0f, 205.0f, 225.0f},   // yellow
    {190.0f, 170.0f, 20.0f},   // teal
    {140.0f, 30.0f, 225.0f},   // magenta
}};

constexpr int kMapStep = 8;  ///< Pixels between exactly computed floor points.

/// One body of a frame, ready to draw.
struct Body {
  enum class Kind { can, box, robot };
  Kind kind = Kind::can;
  OrientedFrame frame{{0.0, 0.0}, 0.0};  ///< Centre [m] and orientation (box angle, robot heading).
  double half_a = 0.0;                   ///< Half extent along the orientation [m]; a can's radius.
  double half_b = 0.0;                   ///< Half extent across it [m].
  Bgr colour{};
  double metres_per_pixel = 1e-3;        ///< Near the body's centre [m/px].
  cv::Rect pixels;                       ///< Projected bounding box, clipped to the image [px].
  /// A robot whose top is above the floor: the floor outline of what the
  /// camera sees of it (its footprint and its top, seen from the camera,
  /// and the sides between), counter-clockwise; empty for a flat robot.
  std::vector<Vec2> silhouette;
};

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && geometry::cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && geometry::cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

/// Signed distance [m] from `p` to the convex counter-clockwise polygon
/// `polygon`, as the largest distance beyond any of its edges' lines
/// (exact inside and along the edges, which is where coverage needs it).
double polygon_distance(const std::vector<Vec2>& polygon, const Vec2& p) {
  double distance = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2 edge = polygon[(i + 1) % polygon.size()] - a;
    distance = std::max(distance, geometry::cross(edge, p - a) / -edge.norm());
  }
  return distance;
}

/// What a body puts on one pixel: its coverage and its colour there.
struct Paint {
  double alpha = 0.0;
  Bgr colour{};
};

inline std::uint8_t to_grey_level(double value) {
  return static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0) + 0.5);
}

}  // namespace

class CameraRenderer::Impl {
 public:
  Impl(const scenario::Scenario& scenario, const PinholeCamera& camera, const CameraNoise& noise,
       std::vector<FloorMarker> floor_markers)
      : camera_(camera),
        noise_(noise),
        width_(camera.image().width),
        height_(camera.image().height),
        territory_(scenario.territory),
        line_width_(scenario.line_width),
        footprint_(scenario.robot.footprint),
        robot_marker_(0, scenario.robot.marker_size),
        marker_height_(scenario.robot.marker_height),
        floor_markers_(std::move(floor_markers)),
        falloff_(noise, camera.image().width, camera.image().height) {
    noise_.validate();
    if (!(line_width_ >= 0.0)) {
      throw std::invalid_argument("CameraRenderer: line_width must be >= 0, got " + std::to_string(line_width_));
    }
    const double camera_height = camera.pose().position.z();
    if (!(std::isfinite(marker_height_) && marker_height_ >= 0.0 && marker_height_ < camera_height)) {
      throw std::invalid_argument("CameraRenderer: /robot/marker_height must be finite, >= 0 and below the camera's " +
                                  std::to_string(camera_height) + " m above the floor, got " +
                                  std::to_string(marker_height_));
    }
    // A point at the top's height seen at floor point F lies on the ray from
    // the camera's centre C through F: its (x, y) is C + (F - C) s.
    top_scale_ = 1.0 - marker_height_ / camera_height;
    camera_foot_ = camera.pose().position.head<2>();
    const double marker = scenario.robot.marker_size;
    // The top plate: the marker with a quiet zone of one to two cells, as
    // wide as the footprint allows with a 1 cm grey rim.
    plate_half_ = 0.5 * std::clamp(std::min(footprint_.length, footprint_.width) - 0.02, marker * 8.0 / 6.0,
                                   marker * 10.0 / 6.0);
    for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
      palette_index_.emplace(scenario.objects[i].id, i);
    }
    for (const FloorMarker& m : floor_markers_) {
      floor_patterns_.emplace_back(m.id, m.size);
    }
    blur_size_ = lens_blur_kernel(noise_);
    build_floor_map();
    render_floor();
  }

  void draw_scene(const SceneState& scene, cv::Mat& frame) const {
    if (frame.rows != height_ || frame.cols != width_ || frame.type() != CV_8UC3 || !frame.isContinuous()) {
      frame = cv::Mat(height_, width_, CV_8UC3);
    }
    background_.copyTo(frame);
    const std::vector<Body> bodies = bodies_of(scene);
    const cv::Rect image(0, 0, width_, height_);
    if (blur_size_ == 0) {
      for (const Body& body : bodies) {
        draw(body, frame, image);
      }
      return;
    }
    // Each body's patch reaches two blur radii beyond it: its inner part,
    // one radius in, is every pixel the body changes, and the pixels that
    // part's blur reads lie in the patch.
    const int radius = blur_size_ / 2;
    cv::Mat patch;
    cv::Mat blurred;
    for (const Body& body : bodies) {
      const cv::Rect reach(body.pixels.x - 2 * radius, body.pixels.y - 2 * radius,
                           body.pixels.width + 4 * radius, body.pixels.height + 4 * radius);
      const cv::Rect area = reach & image;
      if (area.empty()) {
        continue;
      }
      raw_floor_(area).copyTo(patch);
      for (const Body& other : bodies) {
        if (!(other.pixels & area).empty()) {
          draw(other, patch, area);
        }
      }
      cv::GaussianBlur(patch, blurred, cv::Size(blur_size_, blur_size_), noise_.blur, noise_.blur,
                       cv::BORDER_REFLECT_101);
      const int left = area.x == 0 ? 0 : radius;
      const int top = area.y == 0 ? 0 : radius;
      const int right = area.br().x == width_ ? 0 : radius;
      const int bottom = area.br().y == height_ ? 0 : radius;
      const cv::Rect inner(left, top, area.width - left - right, area.height - top - bottom);
      if (!inner.empty()) {
        blurred(inner).copyTo(frame(inner + area.tl()));
      }
    }
  }

  const PinholeCamera& camera() const { return camera_; }
  const CameraNoise& noise() const { return noise_; }
  const cv::Mat& background() const { return background_; }

 private:
  /// Brightness gain of pixel (u, v): the left-to-right gradient times the
  /// vignetting.
  double gain(int u, int v) const { return falloff_.gain(u, v); }

  std::optional<Vec2> exact_floor_point(double u, double v) const { return camera_.floor_point({u, v}); }

  void build_floor_map() {
    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    floor_map_.create(height_, width_, CV_32FC2);
    const int nodes_u = (width_ - 1 + kMapStep - 1) / kMapStep + 1;
    const int nodes_v = (height_ - 1 + kMapStep - 1) / kMapStep + 1;
    std::vector<std::optional<Vec2>> node(static_cast<std::size_t>(nodes_u * nodes_v));
    for (int j = 0; j < nodes_v; ++j) {
      for (int i = 0; i < nodes_u; ++i) {
        node[static_cast<std::size_t>(j * nodes_u + i)] = exact_floor_point(i * kMapStep, j * kMapStep);
      }
    }
    const auto at = [&](int i, int j) -> const std::optional<Vec2>& {
      return node[static_cast<std::size_t>(j * nodes_u + i)];
    };
    for (int j = 0; j + 1 < nodes_v || (j == 0 && nodes_v == 1); ++j) {
      for (int i = 0; i + 1 < nodes_u || (i == 0 && nodes_u == 1); ++i) {
        const int u0 = i * kMapStep;
        const int v0 = j * kMapStep;
        const int u1 = std::min(u0 + kMapStep, width_);
        const int v1 = std::min(v0 + kMapStep, height_);
        bool interpolate = nodes_u > 1 && nodes_v > 1 && at(i, j) && at(i + 1, j) && at(i, j + 1) && at(i + 1, j + 1);
        if (interpolate) {
          // Bilinear is good where it meets the exact point mid-cell to a
          // thousandth of the cell (about 0.01 px).
          const auto middle = exact_floor_point(u0 + 0.5 * kMapStep, v0 + 0.5 * kMapStep);
          const Vec2 mean = 0.25 * (*at(i, j) + *at(i + 1, j) + *at(i, j + 1) + *at(i + 1, j + 1));
          interpolate = middle && (*middle - mean).norm() <= 1e-3 * (*at(i + 1, j + 1) - *at(i, j)).norm();
        }
        for (int v = v0; v < v1; ++v) {
          auto* row = floor_map_.ptr<cv::Vec2f>(v);
          const double ty = static_cast<double>(v - v0) / kMapStep;
          for (int u = u0; u < u1; ++u) {
            std::optional<Vec2> p;
            if (interpolate) {
              const double tx = static_cast<double>(u - u0) / kMapStep;
              const Vec2 bottom = *at(i, j) + tx * (*at(i + 1, j) - *at(i, j));
              const Vec2 top = *at(i, j + 1) + tx * (*at(i + 1, j + 1) - *at(i, j + 1));
              p = bottom + ty * (top - bottom);
            } else {
              p = exact_floor_point(u, v);
            }
            row[u] = p ? cv::Vec2f(static_cast<float>(p->x()), static_cast<float>(p->y())) : cv::Vec2f(kNone, kNone);
          }
        }
      }
    }
  }

  /// The floor seen by the camera [m], but no farther than 50 m from its foot.
  geometry::Bounds map_bounds() const {
    constexpr double kReach = 50.0;
    const Vec2 foot = camera_.pose().position.head<2>();
    geometry::Bounds bounds{foot, foot};
    for (int v = 0; v < height_; ++v) {
      const auto* row = floor_map_.ptr<cv::Vec2f>(v);
      for (int u = 0; u < width_; ++u) {
        if (std::isfinite(row[u][0])) {
          const Vec2 p = (Vec2(row[u][0], row[u][1]) - foot).cwiseMax(-kReach).cwiseMin(kReach) + foot;
          bounds.min = bounds.min.cwiseMin(p);
          bounds.max = bounds.max.cwiseMax(p);
        }
      }
    }
    return bounds;
  }

  std::optional<Vec2> mapped(int u, int v) const {
    const cv::Vec2f f = floor_map_.at<cv::Vec2f>(v, u);
    if (!std::isfinite(f[0])) {
      return std::nullopt;
    }
    return Vec2{f[0], f[1]};
  }

  /// Side of pixel (u, v) on the floor [m], from its neighbours in the map.
  double map_metres_per_pixel(int u, int v, const Vec2& p) const {
    const int un = u + 1 < width_ ? u + 1 : u - 1;
    const int vn = v + 1 < height_ ? v + 1 : v - 1;
    const auto pu = un >= 0 ? mapped(un, v) : std::nullopt;
    const auto pv = vn >= 0 ? mapped(u, vn) : std::nullopt;
    if (!pu || !pv) {
      return 1e-3;
    }
    const double area = std::abs(geometry::cross(*pu - p, *pv - p));
    return area > 0.0 ? std::sqrt(area) : 1e-3;
  }

  void render_floor() {
    raw_floor_.create(height_, width_, CV_8UC3);
    const FloorTexture texture_of(noise_.seed, map_bounds());
    std::vector<OrientedFrame> marker_frames;
    for (const FloorMarker& m : floor_markers_) {
      marker_frames.emplace_back(m.center, m.angle);
    }
    for (int v = 0; v < height_; ++v) {
      auto* out = raw_floor_.ptr<std::uint8_t>(v);
      for (int u = 0; u < width_; ++u) {
        const auto p = mapped(u, v);
        Bgr colour{kBeyondFloor, kBeyondFloor, kBeyondFloor};
        if (p) {
          // The pixel's size matters only at an edge (a pixel is under 5 cm
          // wherever the floor is worth seeing).
          constexpr double kNearEdge = 0.05;
          double mpp = 0.0;
          const auto pixel_size = [&] { return mpp > 0.0 ? mpp : (mpp = map_metres_per_pixel(u, v, *p)); };
          const double texture = texture_of.at(*p);
          const double d = territory_.signed_distance(*p);
          double line = d > 0.0 && d <= line_width_ ? 1.0 : 0.0;  // 0 < d <= line_width
          if (std::abs(d) < kNearEdge || std::abs(d - line_width_) < kNearEdge) {
            line = coverage(-d, pixel_size()) - coverage(line_width_ - d, pixel_size());
          }
          const double grey =
              (kFloorGrey + kFloorTexture * texture) * (1.0 - line) + (kLineGrey + kLineTexture * texture) * line;
          for (std::size_t c = 0; c < 3; ++c) {
            colour[c] = static_cast<float>(grey + kFloorTint[c] * (1.0 - line));
          }
          for (std::size_t k = 0; k < floor_markers_.size(); ++k) {
            if ((*p - floor_markers_[k].center).cwiseAbs().maxCoeff() < floor_markers_[k].size + kNearEdge) {
              paint_floor_marker(k, marker_frames[k], *p, pixel_size(), colour);
            }
          }
        }
        const double g = gain(u, v);
        for (std::size_t c = 0; c < 3; ++c) {
          out[3 * u + static_cast<int>(c)] = to_grey_level(colour[c] * g);
        }
      }
    }
    if (blur_size_ > 0) {
      cv::GaussianBlur(raw_floor_, background_, cv::Size(blur_size_, blur_size_), noise_.blur, noise_.blur,
                       cv::BORDER_REFLECT_101);
    } else {
      background_ = raw_floor_;
    }
  }

  void paint_floor_marker(std::size_t k, const OrientedFrame& frame, const Vec2& p, double mpp, Bgr& colour) const {
    const MarkerPattern& pattern = floor_patterns_[k];
    const double half = 4.0 * pattern.cell();  // one cell of quiet zone
    const double a = frame.a(p);
    const double b = frame.b(p);
    const double alpha = coverage(box_distance(a, b, half, half), mpp);
    if (alpha <= 0.0) {
      return;
    }
    const double top = kMarkerBlack + (kPlateWhite - kMarkerBlack) * pattern.white(a, b, mpp);
    for (float& channel : colour) {
      channel = static_cast<float>(channel + (top - channel) * alpha);
    }
  }

  /// Pixels that may show the disc of `radius` [m] around `center` [m], with
  /// a 2 px margin for anti-aliasing; the whole image if part of it cannot
  /// be projected.
  cv::Rect projected_bounds(const Vec2& center, double radius) const {
    constexpr int kSamples = 16;
    const double reach = radius / std::cos(std::numbers::pi / kSamples);
    double u_min = std::numeric_limits<double>::infinity();
    double v_min = u_min;
    double u_max = -u_min;
    double v_max = -u_min;
    for (int k = 0; k < kSamples; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kSamples;
      const auto pixel = camera_.project(center + reach * Vec2(std::cos(angle), std::sin(angle)));
      if (!pixel) {
        return {0, 0, width_, height_};
      }
      u_min = std::min(u_min, pixel->x());
      u_max = std::max(u_max, pixel->x());
      v_min = std::min(v_min, pixel->y());
      v_max = std::max(v_max, pixel->y());
    }
    const double left = std::clamp(std::floor(u_min) - 2.0, -1.0, static_cast<double>(width_));
    const double top = std::clamp(std::floor(v_min) - 2.0, -1.0, static_cast<double>(height_));
    const double right = std::clamp(std::ceil(u_max) + 3.0, -1.0, static_cast<double>(width_));
    const double bottom = std::clamp(std::ceil(v_max) + 3.0, -1.0, static_cast<double>(height_));
    const cv::Rect box(static_cast<int>(left), static_cast<int>(top), static_cast<int>(right - left),
                       static_cast<int>(bottom - top));
    return box & cv::Rect(0, 0, width_, height_);
  }

  /// Side of a pixel on the floor near floor point `p` [m/px].
  double metres_per_pixel_at(const Vec2& p) const {
    constexpr double kStep = 1e-3;
    const auto o = camera_.project(p);
    const auto x = camera_.project(p + Vec2(kStep, 0.0));
    const auto y = camera_.project(p + Vec2(0.0, kStep));
    if (!o || !x || !y) {
      return 1e-3;
    }
    const double pixels2 = std::abs(geometry::cross(*x - *o, *y - *o));  // px^2 per kStep^2
    return pixels2 > 0.0 ? kStep / std::sqrt(pixels2) : 1e-3;
  }

  std::vector<Body> bodies_of(const SceneState& scene) const {
    std::vector<Body> bodies;
    bodies.reserve(scene.objects.size() + 1);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const scenario::Object& object = scene.objects[i];
      const auto known = palette_index_.find(object.id);
      const std::size_t index = known != palette_index_.end() ? known->second : i;
      Body body;
      body.colour = kObjectPalette[index % kObjectPalette.size()];
      double reach = object.radius;
      if (object.shape == scenario::ObjectShape::box) {
        body.kind = Body::Kind::box;
        body.frame = OrientedFrame(object.position, object.angle);
        body.half_a = 0.5 * object.size.x();
        body.half_b = 0.5 * object.size.y();
        reach = std::max(reach, std::hypot(body.half_a, body.half_b));
      } else {
        body.kind = Body::Kind::can;
        body.frame = OrientedFrame(object.position, 0.0);
        body.half_a = object.radius;
      }
      body.metres_per_pixel = metres_per_pixel_at(object.position);
      body.pixels = projected_bounds(object.position, reach);
      if (!body.pixels.empty()) {
        bodies.push_back(body);
      }
    }
    if (scene.robot) {
      Body body;
      body.kind = Body::Kind::robot;
      body.frame = OrientedFrame(scene.robot->position, scene.robot->heading);
      body.half_a = 0.5 * footprint_.length;
      body.half_b = 0.5 * footprint_.width;
      body.metres_per_pixel = metres_per_pixel_at(scene.robot->position);
      body.pixels = projected_bounds(scene.robot->position, std::hypot(body.half_a, body.half_b));
      if (marker_height_ > 0.0) {
        // Its footprint on the floor, and its top where the camera sees it
        // in the floor plane; the sides join them.
        std::vector<Vec2> corners;
        for (const double a : {-body.half_a, body.half_a}) {
          for (const double b : {-body.half_b, body.half_b}) {
            const Vec2 corner = scene.robot->position + a * Vec2(body.frame.cos_h, body.frame.sin_h) +
                                b * Vec2(body.frame.sin_h, -body.frame.cos_h);
            corners.push_back(corner);
            corners.push_back(camera_foot_ + (corner - camera_foot_) / top_scale_);
          }
        }
        body.silhouette = convex_hull(corners);
        Vec2 centre = Vec2::Zero();
        for (const Vec2& v : body.silhouette) centre += v;
        centre /= static_cast<double>(body.silhouette.size());
        double reach = 0.0;
        for (const Vec2& v : body.silhouette) reach = std::max(reach, (v - centre).norm());
        body.pixels = projected_bounds(centre, reach);
      }
      if (!body.pixels.empty()) {
        bodies.push_back(body);
      }
    }
    return bodies;
  }

  Paint paint(const Body& body, const Vec2& p) const {
    const double mpp = body.metres_per_pixel;
    Paint result;
    switch (body.kind) {
      case Body::Kind::can: {
        const double r = (p - body.frame.center).norm();
        result.alpha = coverage(r - body.half_a, mpp);
        // Radial shading: full brightness in the middle, darker to the rim.
        const double rho = std::min(r / body.half_a, 1.0);
        const double shade = 1.0 - (1.0 - kCanRimShade) * rho * rho * rho * rho;
        for (std::size_t c = 0; c < 3; ++c) {
          result.colour[c] = static_cast<float>(body.colour[c] * shade);
        }
        break;
      }
      case Body::Kind::box: {
        result.alpha = coverage(box_distance(body.frame.a(p), body.frame.b(p), body.half_a, body.half_b), mpp);
        result.colour = body.colour;
        break;
      }
      case Body::Kind::robot: {
        if (!body.silhouette.empty()) {
          return paint_raised_robot(body, p);
        }
        const double a = body.frame.a(p);
        const double b = body.frame.b(p);
        result.alpha = coverage(box_distance(a, b, body.half_a, body.half_b), mpp);
        double grey = kRobotBodyGrey;
        const double plate = coverage(box_distance(a, b, plate_half_, plate_half_), mpp);
        if (plate > 0.0) {
          const double top = kMarkerBlack + (kPlateWhite - kMarkerBlack) * robot_marker_.white(a, b, mpp);
          grey += (top - grey) * plate;
          result.alpha = std::max(result.alpha, plate);  // the whole plate, even on a tiny footprint
        }
        result.colour = {static_cast<float>(grey), static_cast<float>(grey), static_cast<float>(grey)};
        break;
      }
    }
    return result;
  }

  /// A robot whose top, with its plate and marker, is `marker_height_` above
  /// the floor, at the floor point `p` the pixel sees: its top where the ray
  /// meets the top's plane inside the footprint, else its side where the ray
  /// passes through the body.
  Paint paint_raised_robot(const Body& body, const Vec2& p) const {
    const double mpp = body.metres_per_pixel;
    Paint result;
    result.alpha = coverage(polygon_distance(body.silhouette, p), mpp);
    if (result.alpha <= 0.0) {
      return result;
    }
    const Vec2 top_point = camera_foot_ + (p - camera_foot_) * top_scale_;
    const double top_mpp = mpp * top_scale_;  // a pixel is smaller up there
    const double a = body.frame.a(top_point);
    const double b = body.frame.b(top_point);
    double grey = kRobotBodyGrey;
    const double plate = coverage(box_distance(a, b, plate_half_, plate_half_), top_mpp);
    if (plate > 0.0) {
      const double top = kMarkerBlack + (kPlateWhite - kMarkerBlack) * robot_marker_.white(a, b, top_mpp);
      grey += (top - grey) * plate;
    }
    const double on_top = coverage(box_distance(a, b, body.half_a, body.half_b), top_mpp);
    grey = kRobotSideGrey + (grey - kRobotSideGrey) * on_top;
    result.alpha = std::max(result.alpha, on_top);
    result.colour = {static_cast<float>(grey), static_cast<float>(grey), static_cast<float>(grey)};
    return result;
  }

  /// Composites `body` over `target`, which holds the image pixels `area`.
  void draw(const Body& body, cv::Mat& target, const cv::Rect& area) const {
    const cv::Rect pixels = body.pixels & area;
    for (int v = pixels.y; v < pixels.br().y; ++v) {
      const auto* map = floor_map_.ptr<cv::Vec2f>(v);
      auto* out = target.ptr<std::uint8_t>(v - area.y);
      for (int u = pixels.x; u < pixels.br().x; ++u) {
        const cv::Vec2f f = map[u];
        if (!std::isfinite(f[0])) {
          continue;
        }
        const Paint paint_here = paint(body, Vec2(f[0], f[1]));
        if (paint_here.alpha <= 0.0) {
          continue;
        }
        const double g = gain(u, v) * paint_here.alpha;
        std::uint8_t* px = out + 3 * (u - area.x);
        for (std::size_t c = 0; c < 3; ++c) {
          const int k = static_cast<int>(c);
          px[k] = to_grey_level(px[k] * (1.0 - paint_here.alpha) + paint_here.colour[c] * g);
        }
      }
    }
  }

  PinholeCamera camera_;
  CameraNoise noise_;
  int width_;
  int height_;
  geometry::ConvexRegion territory_;
  double line_width_;
  scenario::Footprint footprint_;
  MarkerPattern robot_marker_;
  double marker_height_ = 0.0;  ///< The robot's top above the floor [m].
  double top_scale_ = 1.0;      ///< (camera height - marker_height_) / camera height.
  Vec2 camera_foot_{0.0, 0.0};  ///< The floor point below the camera's centre [m].
  double plate_half_ = 0.0;
  std::vector<FloorMarker> floor_markers_;
  std::vector<MarkerPattern> floor_patterns_;
  std::unordered_map<std::string, std::size_t> palette_index_;
  BrightnessFalloff falloff_;
  int blur_size_ = 0;   ///< Gaussian kernel side [px]; 0 without blur.
  cv::Mat floor_map_;   ///< CV_32FC2: the floor point of each pixel [m]; NaN where the ray misses the floor.
  cv::Mat raw_floor_;   ///< CV_8UC3: the static floor with falloff, before the lens blur.
  cv::Mat background_;  ///< raw_floor_ blurred (the same Mat without blur).
};

CameraRenderer::CameraRenderer(const scenario::Scenario& scenario, const PinholeCamera& camera,
                               const CameraNoise& noise, std::vector<FloorMarker> floor_markers)
    : impl_(std::make_unique<Impl>(scenario, camera, noise, std::move(floor_markers))) {}

CameraRenderer::~CameraRenderer() = default;
CameraRenderer::CameraRenderer(CameraRenderer&&) noexcept = default;
CameraRenderer& CameraRenderer::operator=(CameraRenderer&&) noexcept = default;

void CameraRenderer::render(const SceneState& scene, std::uint64_t frame_index, cv::Mat& frame) const {
  impl_->draw_scene(scene, frame);
  add_sensor_noise(frame, impl_->noise(), frame_index);
}

cv::Mat CameraRenderer::render(const SceneState& scene, std::uint64_t frame_index) const {
  cv::Mat frame;
  render(scene, frame_index, frame);
  return frame;
}

void CameraRenderer::draw_scene(const SceneState& scene, cv::Mat& frame) const { impl_->draw_scene(scene, frame); }

const cv::Mat& CameraRenderer::background() const { return impl_->background(); }
const PinholeCamera& CameraRenderer::camera() const { return impl_->camera(); }
const CameraNoise& CameraRenderer::noise() const { return impl_->noise(); }

SceneState initial_scene(const scenario::Scenario& scenario) {
  SceneState scene;
  scene.objects = scenario.objects;
  scene.robot = scenario.robot.pose;
  return scene;
}

}  // namespace terraclean::vision
