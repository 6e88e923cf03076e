/// Canvas: world-to-pixel mapping and anti-aliased drawing in metres.
///
/// Filled shapes are painted by area coverage: the shape is point-sampled at
/// kSupersample x kSupersample points per pixel into a mask of the affected
/// pixels only, averaged down (cv::INTER_AREA) and blended, so a disc or a band has
/// its true size to a fraction of a pixel even in a 96 x 96 picture. Curves
/// are polygons whose chords deviate from the true curve by at most
/// kMaxSagittaPx. Outlines, dashes and arrows use cv::LINE_AA with a
/// sub-pixel shift of kShift bits.

#include "terraclean/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "palette.hpp"

namespace terraclean::render {
namespace {

using Polygon = std::vector<cv::Point2d>;  // pixel coordinates, convex

constexpr int kShift = 4;                     // sub-pixel bits for OpenCV drawing
constexpr double kOne = 1 << kShift;          // one pixel in fixed point
constexpr int kSupersample = 4;               // coverage samples per pixel side
constexpr double kMaxSagittaPx = 0.1;         // largest chord-to-curve gap [px]
constexpr int kMaxCurveSegments = 4096;       // per full turn
constexpr int kMaxSide = 16384;               // largest image side [px]
constexpr double kMinTextPx = 6.0;            // smaller text is not drawn [px]
constexpr double kFarPx = 4.0e6;              // OpenCV coordinates are clamped to +-kFarPx [px]
constexpr auto kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

bool finite(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// OpenCV fixed-point position of a sub-pixel point whose pixel (i, j) covers
/// [i, i+1) x [j, j+1); OpenCV puts pixel centres at integers.
cv::Point to_fixed(const cv::Point2d& px) {
  const auto fix = [](double v) {
    const double clamped = std::isfinite(v) ? std::clamp(v, -kFarPx, kFarPx) : 0.0;
    return static_cast<int>(std::lround((clamped - 0.5) * kOne));
  };
  return {fix(px.x), fix(px.y)};
}

/// Segments for an arc of `angle` [rad] at `radius_px` with chords within
/// kMaxSagittaPx of the arc.
int arc_segments(double radius_px, double angle) {
  if (!(angle > 0.0)) return 0;
  double step = std::numbers::pi / 4.0;
  if (radius_px > kMaxSagittaPx) step = std::min(step, 2.0 * std::acos(1.0 - kMaxSagittaPx / radius_px));
  const double full = 2.0 * std::numbers::pi;
  const double segments = std::ceil(angle / step);
  const double cap = std::max(1.0, std::ceil(kMaxCurveSegments * angle / full));
  return static_cast<int>(std::clamp(segments, 1.0, cap));
}

/// Sets the pixels of `mask` whose centres lie in the convex `polygon` to
/// `value`; `polygon` is in the mask's pixel coordinates, pixel (i, j)
/// covering [i, i+1) x [j, j+1). Exact point sampling, unlike
/// cv::fillConvexPoly, which also sets the pixels that the edges touch.
void sample_convex(cv::Mat& mask, const Polygon& polygon, uchar value) {
  const int rows = mask.rows;
  std::vector<double> left(static_cast<std::size_t>(rows), std::numeric_limits<double>::infinity());
  std::vector<double> right(static_cast<std::size_t>(rows), -std::numeric_limits<double>::infinity());
  const auto row_index = [rows](double y) {  // first row whose centre is >= y
    return static_cast<int>(std::clamp(std::ceil(y - 0.5), 0.0, static_cast<double>(rows)));
  };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    cv::Point2d a = polygon[i];
    cv::Point2d b = polygon[(i + 1) % polygon.size()];
    if (a.y == b.y) continue;
    if (a.y > b.y) std::swap(a, b);
    const double slope = (b.x - a.x) / (b.y - a.y);
    for (int row = row_index(a.y), end = row_index(b.y); row < end; ++row) {
      const double x = a.x + slope * (row + 0.5 - a.y);
      left[row] = std::min(left[row], x);
      right[row] = std::max(right[row], x);
    }
  }
  const double cols = mask.cols;
  for (int row = 0; row < rows; ++row) {
    if (!(left[row] < right[row])) continue;
    const int first = static_cast<int>(std::clamp(std::ceil(left[row] - 0.5), 0.0, cols));
    const int last = static_cast<int>(std::clamp(std::ceil(right[row] - 0.5), 0.0, cols));
    if (first < last) std::fill(mask.ptr<uchar>(row) + first, mask.ptr<uchar>(row) + last, value);
  }
}

/// Blends `colour` into `image` with per-pixel opacity `alpha` (0..255).
void blend(cv::Mat image, const cv::Mat& alpha, const cv::Scalar& colour) {
  const int channels = image.channels();
  uchar c[4];
  for (int k = 0; k < 4; ++k) c[k] = cv::saturate_cast<uchar>(colour[k]);
  for (int row = 0; row < image.rows; ++row) {
    uchar* pixel = image.ptr<uchar>(row);
    const uchar* a = alpha.ptr<uchar>(row);
    for (int col = 0; col < image.cols; ++col, pixel += channels) {
      const int opacity = a[col];
      if (opacity == 0) continue;
      for (int k = 0; k < channels; ++k) {
        pixel[k] = static_cast<uchar>((pixel[k] * (255 - opacity) + c[k] * opacity + 127) / 255);
      }
    }
  }
}

/// Paints the convex `outer` polygon minus the convex `hole` (may be empty),
/// by exact area coverage, at `opacity` in [0, 1].
void paint_coverage(cv::Mat& image, const Polygon& outer, const Polygon& hole, const cv::Scalar& colour,
                    double opacity = 1.0) {
  if (outer.size() < 3 || !std::all_of(outer.begin(), outer.end(), finite) ||
      !std::all_of(hole.begin(), hole.end(), finite)) {
    return;
  }
  double min_x = outer[0].x, max_x = outer[0].x, min_y = outer[0].y, max_y = outer[0].y;
  for (const auto& p : outer) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const auto clamp_x = [&image](double v) { return std::clamp(v, -1.0, image.cols + 1.0); };
  const auto clamp_y = [&image](double v) { return std::clamp(v, -1.0, image.rows + 1.0); };
  const int x0 = std::max(0, static_cast<int>(std::floor(clamp_x(min_x))));
  const int y0 = std::max(0, static_cast<int>(std::floor(clamp_y(min_y))));
  const int x1 = std::min(image.cols, static_cast<int>(std::ceil(clamp_x(max_x))));
  const int y1 = std::min(image.rows, static_cast<int>(std::ceil(clamp_y(max_y))));
  if (x0 >= x1 || y0 >= y1) return;
  const cv::Rect roi(x0, y0, x1 - x0, y1 - y0);

  const auto in_fine_roi = [x0, y0](const Polygon& polygon) {
    Polygon fine;
    fine.reserve(polygon.size());
    for (const auto& p : polygon) fine.emplace_back((p.x - x0) * kSupersample, (p.y - y0) * kSupersample);
    return fine;
  };
  cv::Mat fine(roi.height * kSupersample, roi.width * kSupersample, CV_8UC1, cv::Scalar(0));
  sample_convex(fine, in_fine_roi(outer), 255);
  if (hole.size() >= 3) sample_convex(fine, in_fine_roi(hole), 0);
  cv::Mat alpha;
  cv::resize(fine, alpha, roi.size(), 0.0, 0.0, cv::INTER_AREA);
  if (opacity < 1.0) alpha.convertTo(alpha, -1, std::max(0.0, opacity));
  blend(image(roi), alpha, colour);
}

int thickness_at_least_one(int thickness_px) { return std::max(1, thickness_px); }

/// The font scale and stroke thickness that give text a cap height of
/// `height_px`.
struct TextStyle {
  double font_scale;
  int thickness;
};

TextStyle text_style(double height_px) {
  const double reference = cv::getTextSize("0", kFont, 1.0, 1, nullptr).height;
  return {std::min(height_px, 1000.0) / reference, std::max(1, static_cast<int>(std::lround(height_px / 12.0)))};
}

/// Draws text with its baseline's left end at `origin` [px], kept inside the
/// image where it fits; text under kMinTextPx is skipped.
void put_text(cv::Mat& image, cv::Point2d origin, std::string_view label, const cv::Scalar& colour,
              double height_px) {
  if (label.empty() || !(height_px >= kMinTextPx) || !finite(origin)) return;
  const auto [font_scale, thickness] = text_style(height_px);
  const std::string text(label);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, font_scale, thickness, &baseline);
  const double x_max = image.cols - size.width - 1.0;
  const double y_min = size.height + 1.0;
  const double y_max = image.rows - baseline - 1.0;
  double x = std::clamp(origin.x, -kFarPx, kFarPx);
  double y = std::clamp(origin.y, -kFarPx, kFarPx);
  if (x_max >= 1.0) x = std::clamp(x, 1.0, x_max);
  if (y_max >= y_min) y = std::clamp(y, y_min, y_max);
  cv::putText(image, text, cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))), kFont,
              font_scale, colour, thickness, cv::LINE_AA);
}

}  // namespace

Canvas::Canvas(const geometry::Bounds& world, double margin, int width_px, const cv::Scalar& background) {
  if (width_px < 16 || width_px > kMaxSide) {
    throw std::invalid_argument("Canvas: width_px must be in [16, " + std::to_string(kMaxSide) + "], got " +
                                std::to_string(width_px));
  }
  const auto bounds_text = [&world] {
    return "[" + format_number(world.min.x()) + ", " + format_number(world.min.y()) + "] to [" +
           format_number(world.max.x()) + ", " + format_number(world.max.y()) + "]";
  };
  if (!world.min.allFinite() || !world.max.allFinite()) {
    throw std::invalid_argument("Canvas: world bounds must be finite, got " + bounds_text());
  }
  if (!(world.max.x() > world.min.x()) || !(world.max.y() > world.min.y())) {
    throw std::invalid_argument("Canvas: world bounds must have a positive width and height, got " + bounds_text());
  }
  if (!std::isfinite(margin) || margin < 0.0) {
    throw std::invalid_argument("Canvas: margin must be finite and >= 0, got " + format_number(margin));
  }
  const double world_w = world.max.x() - world.min.x() + 2.0 * margin;
  const double world_h = world.max.y() - world.min.y() + 2.0 * margin;
  scale_ = width_px / world_w;
  const double height = std::round(width_px * world_h / world_w);
  if (!std::isfinite(world_w) || !std::isfinite(world_h) || !std::isfinite(scale_) || !(scale_ > 0.0)) {
    throw std::invalid_argument("Canvas: world bounds " + bounds_text() + " with margin " + format_number(margin) +
                                " give no usable scale");
  }
  if (!(height <= kMaxSide)) {
    throw std::invalid_argument("Canvas: world bounds " + bounds_text() + " at width_px " +
                                std::to_string(width_px) + " give a height of " + format_number(height) +
                                " px, more than " + std::to_string(kMaxSide));
  }
  image_ = cv::Mat(std::max(1, static_cast<int>(height)), width_px, CV_8UC3, background);
  origin_ = Vec2(world.min.x() - margin, world.max.y() + margin);
}

cv::Point2d Canvas::to_pixel(const Vec2& p) const {
  return {(p.x() - origin_.x()) * scale_, (origin_.y() - p.y()) * scale_};
}

Vec2 Canvas::to_world(const cv::Point2d& px) const {
  return {origin_.x() + px.x / scale_, origin_.y() - px.y / scale_};
}

void Canvas::extend_to_include(const geometry::Bounds& world, const cv::Scalar& background) {
  if (!world.min.allFinite() || !world.max.allFinite()) return;
  const cv::Point2d top_left = to_pixel({world.min.x(), world.max.y()});
  const cv::Point2d bottom_right = to_pixel({world.max.x(), world.min.y()});
  // Pixels to add on one side, at most `room`; rounding noise of a
  // millionth of a pixel adds none.
  const auto grow = [](double overflow_px, int& room) {
    const int pixels =
        static_cast<int>(std::clamp(std::ceil(overflow_px - 1e-6), 0.0, static_cast<double>(room)));
    room -= pixels;
    return pixels;
  };
  int width_room = kMaxSide - image_.cols;
  int height_room = kMaxSide - image_.rows;
  const int left = grow(-top_left.x, width_room);
  const int right = grow(bottom_right.x - image_.cols, width_room);
  const int top = grow(-top_left.y, height_room);
  const int bottom = grow(bottom_right.y - image_.rows, height_room);
  if (left + right + top + bottom == 0) return;
  cv::Mat grown;
  cv::copyMakeBorder(image_, grown, top, bottom, left, right, cv::BORDER_CONSTANT, background);
  image_ = grown;
  origin_ = Vec2(origin_.x() - left / scale_, origin_.y() + top / scale_);
}

namespace {

/// The outline of `region` pushed outwards by `offset` [m] >= 0 (the
/// Minkowski sum with a disc), in pixels.
Polygon region_outline(const Canvas& canvas, const geometry::ConvexRegion& region, double offset) {
  Polygon outline;
  const double full = 2.0 * std::numbers::pi;
  if (region.is_circle()) {
    const double radius = region.radius() + offset;
    const int n = std::max(12, arc_segments(radius * canvas.scale(), full));
    for (int k = 0; k < n; ++k) {
      const double a = full * k / n;
      outline.push_back(canvas.to_pixel(region.center() + radius * Vec2(std::cos(a), std::sin(a))));
    }
    return outline;
  }
  std::vector<Vec2> vertices = region.vertices();
  double twice_area = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    twice_area += geometry::cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  }
  if (twice_area < 0.0) std::reverse(vertices.begin(), vertices.end());
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = vertices[i];
    if (!(offset > 0.0)) {
      outline.push_back(canvas.to_pixel(v));
      continue;
    }
    const Vec2 in = v - vertices[(i + n - 1) % n];
    const Vec2 out = vertices[(i + 1) % n] - v;
    const double a0 = std::atan2(-in.x(), in.y());  // outward normal of a CCW edge: (dy, -dx)
    double turn = std::atan2(-out.x(), out.y()) - a0;
    while (turn < 0.0) turn += full;
    while (turn >= full) turn -= full;
    const int segments = arc_segments(offset * canvas.scale(), turn);
    for (int k = 0; k <= segments; ++k) {
      const double a = a0 + (segments == 0 ? 0.0 : turn * k / segments);
      outline.push_back(canvas.to_pixel(v + offset * Vec2(std::cos(a), std::sin(a))));
    }
  }
  return outline;
}

Polygon disc_outline(const Canvas& canvas, const geometry::Disc& disc) {
  Polygon outline;
  const double full = 2.0 * std::numbers::pi;
  const int n = std::max(12, arc_segments(disc.radius * canvas.scale(), full));
  for (int k = 0; k < n; ++k) {
    const double a = full * k / n;
    outline.push_back(canvas.to_pixel(disc.center + disc.radius * Vec2(std::cos(a), std::sin(a))));
  }
  return outline;
}

}  // namespace

void Canvas::fill_region(const geometry::ConvexRegion& region, const cv::Scalar& colour) {
  paint_coverage(image_, region_outline(*this, region, 0.0), {}, colour);
}

void Canvas::stroke_region_outside(const geometry::ConvexRegion& region, double width, const cv::Scalar& colour) {
  if (!(width > 0.0) || !std::isfinite(width)) return;
  paint_coverage(image_, region_outline(*this, region, width), region_outline(*this, region, 0.0), colour);
}

void Canvas::fill_disc(const geometry::Disc& disc, const cv::Scalar& colour) {
  if (!(disc.radius > 0.0)) return;
  paint_coverage(image_, disc_outline(*this, disc), {}, colour);
}

void Canvas::stroke_disc(const geometry::Disc& disc, const cv::Scalar& colour, int thickness_px, bool dashed) {
  const double radius_px = disc.radius * scale_;
  if (!(radius_px > 0.0) || !std::isfinite(radius_px)) return;
  const int thickness = thickness_at_least_one(thickness_px);
  const cv::Point2d c = to_pixel(disc.center);
  const double full = 2.0 * std::numbers::pi;
  const int dashes = palette::dash_count(radius_px, thickness);
  if (!dashed || dashes < 3) {
    cv::circle(image_, to_fixed(c), static_cast<int>(std::lround(std::min(radius_px, kFarPx) * kOne)), colour,
               thickness, cv::LINE_AA, kShift);
    return;
  }
  const double period = full / dashes;
  const int segments = arc_segments(radius_px, 0.5 * period);
  std::vector<std::vector<cv::Point>> arcs(static_cast<std::size_t>(dashes));
  for (int d = 0; d < dashes; ++d) {
    for (int k = 0; k <= segments; ++k) {
      const double a = period * (d + 0.5 * k / segments);
      arcs[d].push_back(to_fixed({c.x + radius_px * std::cos(a), c.y - radius_px * std::sin(a)}));
    }
  }
  cv::polylines(image_, arcs, false, colour, thickness, cv::LINE_AA, kShift);
}

void Canvas::fill_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour) {
  Polygon corners;
  for (const Vec2& corner : rect.corners()) corners.push_back(to_pixel(corner));
  paint_coverage(image_, corners, {}, colour);
}

void Canvas::fill_rect_translucent(const geometry::OrientedRect& rect, const cv::Scalar& colour, double opacity) {
  if (!(opacity > 0.0)) return;
  Polygon corners;
  for (const Vec2& corner : rect.corners()) corners.push_back(to_pixel(corner));
  paint_coverage(image_, corners, {}, colour, std::min(1.0, opacity));
}

void Canvas::stroke_rect(const geometry::OrientedRect& rect, const cv::Scalar& colour, int thickness_px) {
  std::vector<cv::Point> corners;
  for (const Vec2& corner : rect.corners()) corners.push_back(to_fixed(to_pixel(corner)));
  cv::polylines(image_, corners, true, colour, thickness_at_least_one(thickness_px), cv::LINE_AA, kShift);
}

void Canvas::line(const Vec2& a, const Vec2& b, const cv::Scalar& colour, int thickness_px) {
  cv::line(image_, to_fixed(to_pixel(a)), to_fixed(to_pixel(b)), colour, thickness_at_least_one(thickness_px),
           cv::LINE_AA, kShift);
}

void Canvas::polyline(const std::vector<Vec2>& points, const cv::Scalar& colour, int thickness_px) {
  if (points.size() < 2) return;
  std::vector<cv::Point> fixed;
  fixed.reserve(points.size());
  for (const Vec2& p : points) fixed.push_back(to_fixed(to_pixel(p)));
  cv::polylines(image_, fixed, false, colour, thickness_at_least_one(thickness_px), cv::LINE_AA, kShift);
}

void Canvas::arrow(const Vec2& from, const Vec2& to, const cv::Scalar& colour, int thickness_px) {
  const int thickness = thickness_at_least_one(thickness_px);
  const cv::Point2d a = to_pixel(from);
  const cv::Point2d b = to_pixel(to);
  const cv::Point2d d = b - a;
  const double length = std::hypot(d.x, d.y);
  if (!(length > 0.0) || !std::isfinite(length)) return;
  const cv::Point2d u = d / length;
  const cv::Point2d n(-u.y, u.x);
  const double head = palette::arrow_head_px(thickness, length);
  const cv::Point2d base = b - head * u;
  cv::line(image_, to_fixed(a), to_fixed(b - 0.5 * head * u), colour, thickness, cv::LINE_AA, kShift);
  const double half_width = 0.6 * head;
  paint_coverage(image_, {b, base + half_width * n, base - half_width * n}, {}, colour);
}

void Canvas::text(const Vec2& anchor, std::string_view label, const cv::Scalar& colour, double height_px) {
  put_text(image_, to_pixel(anchor), label, colour, height_px);
}

void Canvas::text_px(const cv::Point& origin, std::string_view label, const cv::Scalar& colour, double height_px) {
  put_text(image_, cv::Point2d(origin.x, origin.y), label, colour, height_px);
}

cv::Size Canvas::text_size(std::string_view label, double height_px, int* baseline) const {
  int depth = 0;
  cv::Size size(0, 0);
  if (!label.empty() && height_px > 0.0 && std::isfinite(height_px)) {
    const auto [font_scale, thickness] = text_style(height_px);
    size = cv::getTextSize(std::string(label), kFont, font_scale, thickness, &depth);
  }
  if (baseline != nullptr) *baseline = depth;
  return size;
}

void Canvas::scale_bar(const cv::Scalar& colour) {
  const double target_m = 0.2 * image_.cols / scale_;
  const double decade = std::pow(10.0, std::floor(std::log10(target_m)));
  double length_m = decade;
  for (const double factor : {2.0, 5.0, 10.0}) {
    if (std::abs(std::log(factor * decade / target_m)) < std::abs(std::log(length_m / target_m))) {
      length_m = factor * decade;
    }
  }
  std::string label;
  if (length_m >= 1.0) {
    label = format_number(length_m) + " m";
  } else if (length_m >= 0.01) {
    label = format_number(length_m * 100.0) + " cm";
  } else {
    label = format_number(length_m * 1000.0) + " mm";
  }

  const double unit = std::sqrt(static_cast<double>(image_.cols) * image_.rows);
  const double pad = std::max(3.0, std::round(0.03 * unit));
  const int thickness = std::max(1, static_cast<int>(std::lround(unit / 300.0)));
  const double tick = std::max(2.0, 2.0 * thickness);
  const double y = image_.rows - pad;
  const cv::Point2d left(pad, y);
  const cv::Point2d right(pad + length_m * scale_, y);
  const auto draw = [&](const cv::Point2d& a, const cv::Point2d& b) {
    cv::line(image_, to_fixed(a), to_fixed(b), colour, thickness, cv::LINE_AA, kShift);
  };
  draw(left, right);
  draw(left, left - cv::Point2d(0.0, tick));
  draw(right, right - cv::Point2d(0.0, tick));
  put_text(image_, left + cv::Point2d(0.0, -tick - std::max(2.0, 0.01 * unit)), label, colour, 0.022 * unit);
}

}  // namespace terraclean::render
